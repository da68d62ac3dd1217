experiment: settle
scene:
  objects:
    - type: mug
      pose:
        position: [0.45, 0.0, -0.25]
    - type: mug
      colour: red
      pose:
        position: [0.5, 0.1, -0.25]
