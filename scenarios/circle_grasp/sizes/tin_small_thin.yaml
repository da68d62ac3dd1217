# [B] §3.3 with other radii and walls: a small tin (r 27 mm) with a 1.5 mm wall.
experiment: circle_grasp
description: "[B] §3.3 with other radii and walls: a small tin (r 27 mm) with a 1.5 mm wall."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    - {type: tin, name: tin, size: {radius: 0.027, wall: 0.0015, height: 0.07}, pose: {position: [0.46, -0.03, -0.25]}}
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
