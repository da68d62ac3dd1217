# [A]'s protocol: every hypothesis on the scene as it was; three attempts in one cycle.
experiment: grasp_reflex
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    - {type: box, name: box, pose: {position: [0.45, 0.0, -0.25], rpy_deg: [0, 0, 25]}}
params:
  reset_scene_after_attempt: true
  attempts: 3
  per_cycle: 3
  ft_calibration_samples: 20
trials: 1
seed: 1
