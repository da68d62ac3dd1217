experiment: settle
scene:
  objects:
    - type: mug
      color: mauve
      pose: {position: [0.45, 0.0, -0.25]}
