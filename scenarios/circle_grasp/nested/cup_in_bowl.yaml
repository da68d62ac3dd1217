# [B] Fig. 9, second column: objects inside each other, a small cup in a bowl.
experiment: circle_grasp
description: "[B] Fig. 9, second column: objects inside each other, a small cup in a bowl."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    - {type: large_bowl, name: bowl, size: {radius: 0.09, base_radius: 0.06}, pose: {position: [0.44, -0.02, -0.25]}}
    - {type: cup, name: cup, size: {radius: 0.035, base_radius: 0.025, height: 0.08}, pose: {position: [0.44, -0.02, -0.243], rpy_deg: [0, 0, 120]}}
params:
  attempts: 5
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
