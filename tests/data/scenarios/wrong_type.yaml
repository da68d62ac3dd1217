experiment: settle
scene:
  objects:
    - type: mug
      friction: "0.8"
      pose: {position: [0.45, 0.0, -0.25]}
