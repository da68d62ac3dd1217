# [D] §III-A, Figs. 4-5: touches of a table at 7 tilts x 4 rolls, six each.
experiment: surface_normals
description: One element touches a table at tilts 0..6pi/32 and rolls 0..pi/2, six times each; tilt and roll from P.
robot: tactile_probe
scene:
  floor: hard
  storage_box: false
trials: 3
quick_trials: 1
seed: 13
quick_params:
  repeats: 2
expect:
  tilt_unambiguous_rad: {min: 0.29, max: 0.50, stat: mean}
  tilt_error_deg: {max: 3.0, stat: mean}
  roll_error_deg: {max: 10.0, stat: mean}
  failed_touches: {max: 0, stat: max}
