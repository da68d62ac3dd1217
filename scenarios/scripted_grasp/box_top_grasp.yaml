# A hand-made vertical grasp across the 50 mm width of a box on the foam floor:
# it must succeed in physics (issue 3 acceptance).
experiment: scripted_grasp
description: Vertical closing grasp across a tea box's 50 mm width, TCP 40 mm above the floor.
scene:
  floor: foam
  objects:
    - {type: box, name: tea_box, pose: {position: [0.42, 0.02, -0.25], rpy_deg: [0, 0, 0]}}
params:
  object: tea_box
  x: 0.0
  y: 0.0
  z: 0.040
  roll_deg: 180
  yaw_deg: 90
  grasp_type: closing
  opening: 0.068
trials: 3
quick_trials: 1
seed: 21
save_images: true
expect:
  successful: {min: 1.0, stat: min}
  object_lifted_truth: {min: 1.0, stat: min}
  collisions: {max: 0.0, stat: max}
