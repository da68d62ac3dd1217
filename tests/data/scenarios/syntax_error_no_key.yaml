experiment: settle
scene:
  objects:
    - type: mug
      pose:
        position: [0.45, 0.0, -0.25]
        - 0.3
