# [B] §3.3 with other radii and walls: a large flared cup (r 52 mm) with a 2 mm wall.
experiment: circle_grasp
description: "[B] §3.3 with other radii and walls: a large flared cup (r 52 mm) with a 2 mm wall."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    - {type: cup, name: cup, size: {radius: 0.052, base_radius: 0.038, wall: 0.002, height: 0.09}, pose: {position: [0.44, 0.04, -0.25], rpy_deg: [0, 0, 160]}}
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
