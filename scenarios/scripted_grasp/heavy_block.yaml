# Thesis object 11: good grasp hypotheses, but the grip cannot lift it. The same
# vertical grasp as on the box must never end as a success.
experiment: scripted_grasp
description: Vertical closing grasp across the heavy block (object 11); unstable or unsuccessful, never success.
scene:
  floor: foam
  objects:
    - {type: heavy_block, name: heavy, pose: {position: [0.42, 0.02, -0.25], rpy_deg: [0, 0, 0]}}
params:
  object: heavy
  x: 0.0
  y: 0.0
  z: 0.032
  roll_deg: 180
  yaw_deg: 90
  grasp_type: closing
  opening: 0.068
trials: 3
quick_trials: 1
seed: 23
expect:
  successful: {max: 0.0, stat: max}
  object_lifted_truth: {max: 0.0, stat: max}
