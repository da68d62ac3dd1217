# [D] §II, Fig. 3 and its footnote: the calibration press of calibration.yaml
# with a tangential component. The tool moves sideways toward E at 0.002 mm/s
# while it presses at 0.02 mm/s, a press 5.7 degrees off the plate's normal.
# MuJoCo's noslip iterations hold the stuck tip on the plate, so the plate
# pushes the tip toward W in proportion to the press; the push's moment about
# the sensing plane (the footnote's "torque applied to the sensing area")
# loads W and unloads E, and W's line grows faster than the other three.
# docs/tactile.md: without noslip the stuck tip creeps, and the push is set by
# the sideways speed, which shifts W's line rather than steepening it.
experiment: tactile_calibration
description: The calibration press with a sideways drag; W's line grows faster than the others through the tip's torque ([D] §II footnote).
robot: tactile_probe
scene:
  floor: hard
  storage_box: false
trials: 10
quick_trials: 2
seed: 11
params:
  tip_drag_mm_s: 0.002
  noslip_iterations: 20
expect:
  tangential_ratio: {min: 0.05, stat: mean}
  we_imbalance: {min: 0.05, stat: mean}
  w_slope_ratio: {min: 1.1, stat: mean}
  break_force_n: {min: 0.1, max: 0.3, stat: mean}
