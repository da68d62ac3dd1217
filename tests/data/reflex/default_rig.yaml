# The scene of no_attempt_wide_rig.yaml with no `cameras:` key: the grasping
# experiments' own rig (43 deg lens, about 1 m) sees it, and the reflex attempts.
experiment: grasp_reflex
scene_from: no_attempt_wide_rig.yaml
params:
  attempts: 2
  ft_calibration_samples: 50
trials: 2
seed: 1
