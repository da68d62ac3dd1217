# [D] §II, Fig. 3: one MicroNav element pressed perpendicular onto a force
# plate; the line of conductance over force below 4 N, per sub-sensor. Every
# trial is another element (its own part-to-part spread).
experiment: tactile_calibration
description: One element pressed onto a force plate up to 6 N; least-squares line below 4 N per quadrant.
robot: tactile_probe
scene:
  floor: hard
  storage_box: false
trials: 10
quick_trials: 2
seed: 11
expect:
  residual: {max: 3.0, stat: max}
  break_force_n: {min: 0.1, max: 0.3, stat: mean}
  bend_at_max_force: {max: 0.97, stat: max}
