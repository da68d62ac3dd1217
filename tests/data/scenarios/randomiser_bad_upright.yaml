experiment: settle
scene:
  randomiser:
    count: 5
    pool: [mug]
    upright_probability: 1.5
