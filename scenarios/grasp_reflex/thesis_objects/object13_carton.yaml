# Thesis §7.1: object 13 (carton) alone; three trials, each a different pose
# (the randomiser drops it with a random yaw, usually upright). Table 7.15.
experiment: grasp_reflex
description: "Thesis §7.1, object 13 (carton) alone in three poses (Tables 7.1-7.16 counts)."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  randomiser:
    count: 1
    pool: [carton]
    region: {min: [0.40, -0.08], max: [0.52, 0.08]}
    drop_height: 0.03
params:
  attempts: 10
quick_params:
  attempts: 2
trials: 3
quick_trials: 1
seed: 13
save_images: true
expect:
  primitives_3d: {min: 30}
  attempts: {min: 1}
quick_expect:
  primitives_3d: {min: 30}
  attempts: {min: 1}
