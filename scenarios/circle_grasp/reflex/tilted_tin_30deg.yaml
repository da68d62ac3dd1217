# The reflex on circle_grasp/tilted/tin_30deg.yaml's scene, for the comparison of [B]'s brim
# grasps with the early grasping reflex (docs/results.md).
experiment: grasp_reflex
description: "The reflex on the circle scene tilted/tin_30deg."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene_from: ../tilted/tin_30deg.yaml
params:
  attempts: 5
quick_params:
  attempts: 1
trials: 1
quick_trials: 1
seed: 1
save_images: true
expect:
  primitives_3d: {min: 30}
  attempts: {min: 1}
quick_expect:
  primitives_3d: {min: 30}
  attempts: {min: 1}
