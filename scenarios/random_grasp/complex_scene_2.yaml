# Thesis §7.2, complex scene 2: 7 objects; the mug (1) pressed against the heavy block (11), as in Fig. 7.31.
# Shared by random_grasp and the reflex (vision issue) so both run on the same scene.
experiment: random_grasp
description: Random grasping on complex scene 2 (7 objects; the mug (1) pressed against the heavy block (11), as in Fig. 7.31).
scene:
  floor: foam
  objects:
    - {type: heavy_block, name: heavy, pose: {position: [0.42, 0.00, -0.25], rpy_deg: [0, 0, 0]}}
    - {type: mug, name: mug, pose: {position: [0.42, 0.09, -0.25], rpy_deg: [0, 0, 90]}}
    - {type: pan, name: pan, pose: {position: [0.32, -0.20, -0.25], rpy_deg: [0, 0, 40]}}
    - {type: bottle, name: bottle, pose: {position: [0.53, -0.12, -0.25], rpy_deg: [0, 0, 0]}}
    - {type: toolbox, name: toolbox, pose: {position: [0.55, 0.20, -0.25], rpy_deg: [0, 0, -10]}}
    - {type: ball, name: ball, pose: {position: [0.30, 0.18, -0.25], rpy_deg: [0, 0, 0]}}
    - {type: plate, name: plate, pose: {position: [0.35, -0.02, -0.25], rpy_deg: [0, 0, 0]}}
params:
  attempts: 30
quick_params:
  attempts: 2
  batch_size: 50
trials: 1
seed: 2
save_images: true
expect:
  attempts: {min: 30}
  objects_in_storage_truth: {max: 3}
  successful: {max: 4}
  unsuccessful: {min: 18}
quick_expect:
  attempts: {min: 2}
  hypotheses_processed: {min: 2}
