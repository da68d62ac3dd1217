experiment: settle
scene:
  objects:
    - type: mug
      pose:
        position: [0.45, .nan, -0.25]
