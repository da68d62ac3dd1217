experiment: settle
scene:
  objects:
    - type: mug
      mass: -0.3
      pose:
        position: [0.45, 0.0, -0.25]
