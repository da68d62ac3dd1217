# The same grasp 3 cm too low: the fingertips end 8 mm below the floor, which
# the planner's floor (lowered by 1 cm, thesis §7) allows; the F/T detector
# must stop the arm and it must back off home (issue 3 acceptance).
experiment: scripted_grasp
description: The box grasp 3 cm too low; ends as an F/T collision and the arm backs off.
scene:
  floor: foam
  objects:
    - {type: box, name: tea_box, pose: {position: [0.42, 0.02, -0.25], rpy_deg: [0, 0, 0]}}
params:
  object: tea_box
  x: 0.0
  y: 0.0
  z: 0.010
  roll_deg: 180
  yaw_deg: 90
  grasp_type: closing
  opening: 0.068
trials: 3
quick_trials: 1
seed: 22
expect:
  collisions: {min: 1.0, stat: min}
  successful: {max: 0.0, stat: max}
  final_tcp_height_m: {min: 0.5, stat: min}
