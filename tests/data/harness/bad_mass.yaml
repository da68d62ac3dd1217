experiment: settle
scene:
  objects:
    - type: box
      mass: -1
      pose: {position: [0.45, 0.0, -0.25]}
trials: 1
