# Thesis §7.2, complex scene 1: 8 objects; the heavy block (11) and the thin plate (12) in reach, as in Fig. 7.30.
# Shared by random_grasp and the reflex (vision issue) so both run on the same scene.
experiment: random_grasp
description: Random grasping on complex scene 1 (8 objects; the heavy block (11) and the thin plate (12) in reach, as in Fig. 7.30).
scene:
  floor: foam
  objects:
    - {type: heavy_block, name: heavy, pose: {position: [0.40, -0.12, -0.25], rpy_deg: [0, 0, 20]}}
    - {type: thin_plate, name: thin, pose: {position: [0.46, 0.10, -0.25], rpy_deg: [0, 0, -30]}}
    - {type: mug, name: mug, pose: {position: [0.34, 0.05, -0.25], rpy_deg: [0, 0, 60]}}
    - {type: box, name: box, pose: {position: [0.52, -0.02, -0.25], rpy_deg: [0, 0, 10]}}
    - {type: can, name: can, pose: {position: [0.30, -0.22, -0.25], rpy_deg: [0, 0, 0]}}
    - {type: cup, name: cup, pose: {position: [0.55, 0.20, -0.25], rpy_deg: [0, 0, 0]}}
    - {type: bowl, name: bowl, pose: {position: [0.47, -0.25, -0.25], rpy_deg: [0, 0, 0]}}
    - {type: carton, name: carton, pose: {position: [0.33, 0.24, -0.25], rpy_deg: [0, 0, 15]}}
params:
  attempts: 30
quick_params:
  attempts: 2
  batch_size: 50
trials: 1
seed: 1
save_images: true
expect:
  attempts: {min: 30}
  objects_in_storage_truth: {max: 3}
  successful: {max: 4}
  unsuccessful: {min: 18}
quick_expect:
  attempts: {min: 2}
  hypotheses_processed: {min: 2}
