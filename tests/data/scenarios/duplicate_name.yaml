experiment: settle
scene:
  objects:
    - type: mug
      pose: {position: [0.45, 0.0, -0.25]}
    - type: mug
      name: mug0
      pose: {position: [0.55, 0.1, -0.25]}
