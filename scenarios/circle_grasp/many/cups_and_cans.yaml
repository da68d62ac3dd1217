# [B] Fig. 9, third column: many objects, five cylinders close together.
experiment: circle_grasp
description: "[B] Fig. 9, third column: many objects, five cylinders close together."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    - {type: cup, name: cup, pose: {position: [0.38, 0.05, -0.25], rpy_deg: [0, 0, 100]}}
    - {type: can, name: can, pose: {position: [0.46, 0.10, -0.25]}}
    - {type: glass, name: glass, pose: {position: [0.52, 0.00, -0.25]}}
    - {type: tin, name: tin, pose: {position: [0.44, -0.08, -0.25]}}
    - {type: mug, name: mug, pose: {position: [0.36, -0.12, -0.25], rpy_deg: [0, 0, 210]}}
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
