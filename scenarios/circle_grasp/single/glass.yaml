# [B] Fig. 9 and §3.3, first column: a single upright glass on the floor,
# 0.9-1.0 m from the camera; five trials, each a different position and yaw.
experiment: circle_grasp
description: "[B] §3.3: a single upright glass, brim detection and brim grasps."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  randomiser:
    count: 1
    pool: [glass]
    region: {min: [0.38, -0.10], max: [0.52, 0.10]}
    drop_height: 0.01
    upright_probability: 1.0
params:
  attempts: 5
quick_params:
  attempts: 1
trials: 5
quick_trials: 1
seed: 1
save_images: true
expect:
  true_brims: {min: 1}
  attempts: {min: 1}
quick_expect:
  true_brims: {min: 1}
  attempts: {min: 1}
