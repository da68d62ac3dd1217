experiment: settle
scene:
  objects:
    - type: mug
      pose:
        position: [0.45, 0.0, -0.25]
        rpy_deg: [0, 0, 30]
        quat: [1, 0, 0, 0]
