# A brim grasp ([B] eq. 6, h = 2 cm) on the closed drink can, whose lid sits
# 4 mm under its rim: the same grasp at the fixed h = 2 cm of [B] runs the inner finger into the lid: the F/T stop (R_fe).
experiment: scripted_grasp
description: "Brim grasp on the closed can at h = 2 cm, approach_until_touch false."
scene:
  floor: foam
  objects:
    - {type: can, name: can, pose: {position: [0.45, 0.0, -0.25], rpy_deg: [0, 0, 0]}}
params:
  object: can
  # TCP on the wall (R - wall/2), 18 mm above the finger ends, which are h = 20 mm under the 120 mm rim.
  x: 0.032
  y: 0.0
  z: 0.118
  roll_deg: 180
  yaw_deg: 0
  grasp_type: closing
  opening: 0.066
  approach_until_touch: false
trials: 3
quick_trials: 1
seed: 21
expect:
  collisions: {min: 1.0, stat: min}
  successful: {max: 0.0, stat: max}
