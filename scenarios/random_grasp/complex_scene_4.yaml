# Thesis §7.2, complex scene 4: 9 objects spread over the workspace, as in Fig. 7.33.
# Shared by random_grasp and the reflex (vision issue) so both run on the same scene.
experiment: random_grasp
description: Random grasping on complex scene 4 (9 objects spread over the workspace, as in Fig. 7.33).
scene:
  floor: foam
  objects:
    - {type: toolbox, name: toolbox, pose: {position: [0.50, 0.00, -0.25], rpy_deg: [0, 0, 90]}}
    - {type: box, name: box, pose: {position: [0.35, 0.20, -0.25], rpy_deg: [0, 0, -20]}}
    - {type: bottle, name: bottle, pose: {position: [0.33, -0.05, -0.25], rpy_deg: [0, 0, 0]}}
    - {type: cup, name: cup, pose: {position: [0.40, -0.22, -0.25], rpy_deg: [0, 0, 0]}}
    - {type: can, name: can, pose: {position: [0.58, -0.20, -0.25], rpy_deg: [0, 0, 0]}}
    - {type: plate, name: plate, pose: {position: [0.55, 0.25, -0.25], rpy_deg: [0, 0, 0]}}
    - {type: ball, name: ball, pose: {position: [0.30, 0.10, -0.25], rpy_deg: [0, 0, 0]}}
    - {type: pan, name: pan, pose: {position: [0.43, 0.12, -0.25], rpy_deg: [0, 0, 120]}}
    - {type: bowl, name: bowl, pose: {position: [0.60, 0.08, -0.25], rpy_deg: [0, 0, 0]}}
params:
  attempts: 30
quick_params:
  attempts: 2
  batch_size: 50
trials: 1
seed: 4
save_images: true
expect:
  attempts: {min: 30}
  objects_in_storage_truth: {max: 3}
  successful: {max: 4}
  unsuccessful: {min: 18}
quick_expect:
  attempts: {min: 2}
  hypotheses_processed: {min: 2}
