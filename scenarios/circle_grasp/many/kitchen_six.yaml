# [B] Fig. 9, third column: many objects, four vessels among a box and a carton.
experiment: circle_grasp
description: "[B] Fig. 9, third column: many objects, four vessels among a box and a carton."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    - {type: mug, name: mug, pose: {position: [0.36, 0.08, -0.25], rpy_deg: [0, 0, 150]}}
    - {type: can, name: can, pose: {position: [0.50, 0.12, -0.25]}}
    - {type: tin, name: tin, pose: {position: [0.55, -0.06, -0.25]}}
    - {type: bowl, name: bowl, pose: {position: [0.40, -0.14, -0.25]}}
    - {type: box, name: box, pose: {position: [0.44, -0.01, -0.25], rpy_deg: [0, 0, 30]}}
    - {type: carton, name: carton, pose: {position: [0.30, -0.05, -0.25], rpy_deg: [0, 0, 10]}}
params:
  attempts: 8
quick_params:
  attempts: 1
trials: 1
seed: 1
save_images: true
expect:
  true_brims: {min: 1}
  attempts: {min: 1}
quick_expect:
  true_brims: {min: 1}
  attempts: {min: 1}
