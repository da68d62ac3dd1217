# [A] §5: an opening grasp that expects contact on the fingers' sides (EGA4's
# test, R_fc) on the five-sided tactile fingers. Inside the mug the side arrays
# touch the wall; the twin opening_in_air_tactile.yaml opens in free air and
# must read nothing (R_fc).
experiment: scripted_grasp
description: Opening grasp inside a mug on the tactile fingers; the side arrays touch the wall, so no R_fc.
robot: rx60_pg70_tactile
scene:
  floor: foam
  objects:
    - {type: mug, name: mug, pose: {position: [0.42, 0.02, -0.25], rpy_deg: [0, 0, 0]}}
params:
  object: mug
  x: 0.0
  y: 0.0
  z: 0.060
  roll_deg: 180
  yaw_deg: 0
  grasp_type: opening
  opening: 0.0
  side_contact_expected: true
trials: 2
quick_trials: 1
seed: 21
expect:
  side_contact: {min: 1.0, stat: min}
  early_failure_R_fc: {max: 0.0, stat: max}
  successful: {min: 1.0, stat: min}
