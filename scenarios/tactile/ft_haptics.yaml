# Deliverable §2: the wrist F/T sensor of the SDU cell weighs grasped objects
# and tells open containers from closed ones by touching down on their tops.
experiment: ft_haptics
description: Four boxes of 100-900 g weighed by F_d = F_m - F_g; a can, a box, a tin, a mug and a glass touched on rim and centre.
robot: rx60_pg70
scene:
  floor: hard
  storage_box: false
  objects:
    - {type: box, name: box_100g, mass: 0.10, pose: {position: [0.38, -0.20, -0.25]}}
    - {type: box, name: box_250g, mass: 0.25, pose: {position: [0.38, -0.07, -0.25]}}
    - {type: box, name: box_500g, mass: 0.50, pose: {position: [0.38, 0.07, -0.25]}}
    - {type: box, name: box_900g, mass: 0.90, pose: {position: [0.38, 0.20, -0.25]}}
    - {type: can, name: can, pose: {position: [0.50, -0.17, -0.25]}}
    - {type: tin, name: tin, pose: {position: [0.50, -0.06, -0.25]}}
    - {type: mug, name: mug, pose: {position: [0.50, 0.06, -0.25]}}
    # A straight tumbler: a flared wall would tip over when its rim is probed.
    - {type: glass, name: glass, size: {base_radius: 0.035}, pose: {position: [0.50, 0.17, -0.25]}}
params:
  weigh_objects: box_100g, box_250g, box_500g, box_900g
  probe_objects: can, box_250g, tin, mug, glass
trials: 2
quick_trials: 1
seed: 16
quick_params:
  weigh_objects: box_100g, box_900g
  probe_objects: can, tin
expect:
  weight_error_g: {max: 5.0, stat: max}
  not_weighed: {max: 0, stat: max}
  open_closed_accuracy: {min: 1.0, stat: min}
