# [D] §II, Fig. 3 and its footnote: the calibration press of calibration.yaml
# with a tangential component. The tool moves sideways toward E at 0.02 mm/s
# while it presses, so the plate's friction pushes the tip toward W; the
# push's moment about the sensing plane (the footnote's "torque applied to the
# sensing area") loads W and unloads E. docs/tactile.md: why in MuJoCo the
# push is set by the sideways speed and so shifts W's line rather than
# steepening it.
experiment: tactile_calibration
description: The calibration press with a sideways drag; W parts from E through the tip's torque ([D] §II footnote).
robot: tactile_probe
scene:
  floor: hard
  storage_box: false
trials: 10
quick_trials: 2
seed: 11
params:
  tip_drag_mm_s: 0.02
expect:
  tangential_ratio: {min: 0.05, stat: mean}
  we_imbalance: {min: 0.05, stat: mean}
  break_force_n: {min: 0.1, max: 0.3, stat: mean}
