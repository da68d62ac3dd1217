# Three objects seen through the general default rig (65 deg lens from 1.4 m,
# written out): the reflex's hypotheses are all unreachable or in collision,
# so the run makes no grasp attempt and must say why (a new user's first scene
# before grasping experiments defaulted to the 43 deg rig).
experiment: grasp_reflex
cameras:
  stereo: {lens: 65deg, position: [1.30, -0.45, 0.85], look_at: [0.32, 0.0, -0.08]}
scene:
  floor: foam
  objects:
    - {type: box, name: box, pose: {position: [0.42, 0.02, -0.25], rpy_deg: [0, 0, 20]}}
    - {type: can, name: can, pose: {position: [0.50, -0.12, -0.25]}}
    - {type: cup, name: cup, pose: {position: [0.38, 0.15, -0.25]}}
params:
  attempts: 2
  ft_calibration_samples: 50
trials: 1
seed: 1
