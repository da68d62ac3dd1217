# Three random grasps on a small scene, for the determinism test.
experiment: random_grasp
scene:
  floor: foam
  objects:
    - {type: box, name: box, pose: {position: [0.40, 0.05, -0.25], rpy_deg: [0, 0, 30]}}
    - {type: can, name: can, pose: {position: [0.45, -0.12, -0.25]}}
params:
  attempts: 3
  batch_size: 50
  ft_calibration_samples: 50
trials: 2
seed: 8
