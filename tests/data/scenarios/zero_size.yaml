experiment: settle
scene:
  objects:
    - type: mug
      size:
        height: 0.1
        radius: 0
      pose:
        position: [0.45, 0.0, -0.25]
