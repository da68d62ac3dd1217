# [A] §5 R_fc: the same opening grasp as opening_inside_mug_tactile.yaml, but
# 12 cm beside the mug: the fingers open in free air, the side arrays read
# nothing, and the attempt reports R_fc (the plain fingers could only say R_fh).
experiment: scripted_grasp
description: Opening grasp in free air beside a mug on the tactile fingers; no side contact, so R_fc.
robot: rx60_pg70_tactile
scene:
  floor: foam
  objects:
    - {type: mug, name: mug, pose: {position: [0.42, 0.02, -0.25], rpy_deg: [0, 0, 0]}}
params:
  object: mug
  x: -0.12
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
  side_contact: {max: 0.0, stat: max}
  early_failure_R_fc: {min: 1.0, stat: min}
  successful: {max: 0.0, stat: max}
