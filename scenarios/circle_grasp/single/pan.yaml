# [B] Fig. 9 and §3.3, first column: a single upright pan on the floor,
# 0.9-1.0 m from the camera; five trials, each a different position and yaw.
experiment: circle_grasp
description: "[B] §3.3: a single upright pan, brim detection and brim grasps."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  randomiser:
    count: 1
    pool: [pan]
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
  # The share of trials that made a grasp attempt. Over 30 trials of this scene
  # (seed 1, 2026-12-24) 27 attempted on MuJoCo 2.2.2 and 25 on 4.2.0; the
  # others found no brim. In trial 2 on 4.2.0 the best ellipse's supporting
  # edges cover 57.9 % of it, under [B]'s alpha_3 = 60 %. The earlier "every
  # trial attempts" held by luck on 2.2.2's first 5 trials. At least 3 of the 5.
  attempted: {min: 0.6}
quick_expect:
  true_brims: {min: 1}
  # The share of trials that made a grasp attempt. Over 30 trials of this scene
  # (seed 1, 2026-12-24) 27 attempted on MuJoCo 2.2.2 and 25 on 4.2.0; the
  # others found no brim. In trial 2 on 4.2.0 the best ellipse's supporting
  # edges cover 57.9 % of it, under [B]'s alpha_3 = 60 %. The earlier "every
  # trial attempts" held by luck on 2.2.2's first 5 trials. At least 3 of the 5.
  attempted: {min: 0.6}
