# no_attempt_wide_rig.yaml with the expectation that it attempts a grasp: the
# failure must name the cause.
experiment: grasp_reflex
cameras:
  stereo: {lens: 65deg, position: [1.30, -0.45, 0.85], look_at: [0.32, 0.0, -0.08]}
scene_from: no_attempt_wide_rig.yaml
params:
  attempts: 2
  ft_calibration_samples: 50
trials: 1
seed: 1
expect:
  attempts: {min: 1}
