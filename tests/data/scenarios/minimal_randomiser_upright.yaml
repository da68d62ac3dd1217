experiment: settle
scene:
  randomiser:
    count: 6
    pool: [mug, cup, can]
    upright_probability: 1.0
