# [C] §IV-B, Fig. 6: the Karlsruhe hand on laptop, box-face grasps (root and t = 0.90, 0.94, 0.98)
# against the spherical baseline (10 deg: 22,104 grasps, dealt over 36 trials).
experiment: box_grasp_quality
description: "[C] Fig. 6 analogue (no paper numbers): laptop, box grasps vs. 22,104 spherical grasps."
params:
  model: laptop
  sphere_step_deg: 10
  shards: 36
trials: 36
seed: 1
quick_trials: 2
quick_params:
  sphere_step_deg: 45
  shards: 2
  gains: "0.94"
expect:
  grasps_sphere_total: {min: 22104, max: 22104}
  grasps_root: {min: 24, max: 24}
quick_expect:
  grasps_root: {min: 24, max: 24}
