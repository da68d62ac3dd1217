experiment: settle
scene:
  randomiser:
    count: 5
    pool: [mug]
    region: {min: [0.3, 0.3], max: [0.65, -0.3]}
