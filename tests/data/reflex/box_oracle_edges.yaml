# The reflex on the true edges of one box (perception: oracle_edges), one attempt.
experiment: grasp_reflex
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    - {type: box, name: box, pose: {position: [0.45, 0.0, -0.25], rpy_deg: [0, 0, 25]}}
params:
  perception: oracle_edges
  attempts: 1
  ft_calibration_samples: 20
trials: 1
seed: 1
