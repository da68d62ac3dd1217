# [B] Fig. 9, second column: objects inside each other, a tin standing in a large bowl.
experiment: circle_grasp
description: "[B] Fig. 9, second column: objects inside each other, a tin standing in a large bowl."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    - {type: large_bowl, name: bowl, pose: {position: [0.46, 0.0, -0.25]}}
    - {type: tin, name: tin, size: {radius: 0.03, height: 0.09}, pose: {position: [0.46, 0.0, -0.243]}}
params:
  attempts: 5
quick_params:
  attempts: 1
trials: 1
seed: 1
save_images: true
expect:
  true_brims: {min: 1}
quick_expect:
  true_brims: {min: 1}
