experiment: settle
params:
  max_settle: 2.0
trails: 3
scene:
  objects:
    - {type: mug, mass: -0.3, pose: {position: [0.45, 0.0, -0.25]}}
