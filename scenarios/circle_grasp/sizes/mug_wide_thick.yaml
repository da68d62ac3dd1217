# [B] §3.3 with other radii and walls: a wide mug (r 55 mm) with a 7 mm wall.
experiment: circle_grasp
description: "[B] §3.3 with other radii and walls: a wide mug (r 55 mm) with a 7 mm wall."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    - {type: mug, name: mug, size: {radius: 0.055, wall: 0.007, height: 0.09}, pose: {position: [0.45, 0.02, -0.25], rpy_deg: [0, 0, 200]}}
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
