# A brim grasp ([B] eq. 6, h = 2 cm) on the closed drink can, whose lid sits
# 4 mm under its rim: approaching until the wrist F/T sensor feels the lid, the fingers stop 4 mm under the rim and grasp there: it must succeed.
experiment: scripted_grasp
description: "Brim grasp on the closed can at h = 2 cm, approach_until_touch true."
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
  approach_until_touch: true
trials: 3
quick_trials: 1
seed: 21
expect:
  successful: {min: 1.0, stat: min}
  stopped_at_touch: {min: 1.0, stat: min}
  object_lifted_truth: {min: 1.0, stat: min}
  collisions: {max: 0.0, stat: max}
