# Thesis §7.2, complex scene 5: 6 objects with the heavy block (11) and the narrowing, slippery vase (14), as in Fig. 7.34.
# Shared by random_grasp and the reflex (vision issue) so both run on the same scene.
experiment: random_grasp
description: Random grasping on complex scene 5 (6 objects with the heavy block (11) and the narrowing, slippery vase (14), as in Fig. 7.34).
scene:
  floor: foam
  objects:
    - {type: heavy_block, name: heavy, pose: {position: [0.38, 0.10, -0.25], rpy_deg: [0, 0, -15]}}
    - {type: vase, name: vase, pose: {position: [0.46, -0.06, -0.25], rpy_deg: [0, 0, 0]}}
    - {type: mug, name: mug, pose: {position: [0.33, -0.20, -0.25], rpy_deg: [0, 0, 30]}}
    - {type: bottle, name: bottle, pose: {position: [0.54, 0.14, -0.25], rpy_deg: [0, 0, 0]}}
    - {type: can, name: can, pose: {position: [0.52, -0.22, -0.25], rpy_deg: [0, 0, 0]}}
    - {type: box, name: box, pose: {position: [0.30, 0.00, -0.25], rpy_deg: [0, 0, 80]}}
params:
  attempts: 30
quick_params:
  attempts: 2
  batch_size: 50
trials: 1
seed: 5
save_images: true
expect:
  attempts: {min: 30}
  objects_in_storage_truth: {max: 3}
  successful: {max: 4}
  unsuccessful: {min: 18}
quick_expect:
  attempts: {min: 2}
  hypotheses_processed: {min: 2}
