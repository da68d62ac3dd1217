# Thesis section 6.2: dead-load weight and centre of mass of the empty gripper.
experiment: ft_calibration
description: Empty PG70 gripper in three orientations; weight (eq. 6.9) and centre of mass (eq. 6.10) from the FTACL 50-80.
scene:
  floor: hard
trials: 5
quick_trials: 2
seed: 3
expect:
  weight_error_n: {max: 0.05, stat: max}
  com_error_mm: {max: 2.0, stat: max}
  residual_force_n: {max: 0.2, stat: max}
