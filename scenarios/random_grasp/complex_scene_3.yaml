# Thesis §7.2, complex scene 3: 8 objects; the can (7), the carton (13) and the thin plate (12) close together, as in Fig. 7.32.
# Shared by random_grasp and the reflex (vision issue) so both run on the same scene.
experiment: random_grasp
description: Random grasping on complex scene 3 (8 objects; the can (7), the carton (13) and the thin plate (12) close together, as in Fig. 7.32).
scene:
  floor: foam
  objects:
    - {type: can, name: can, pose: {position: [0.40, 0.02, -0.25], rpy_deg: [0, 0, 0]}}
    - {type: carton, name: carton, pose: {position: [0.40, 0.12, -0.25], rpy_deg: [0, 0, 0]}}
    - {type: thin_plate, name: thin, pose: {position: [0.45, 0.07, -0.25], rpy_deg: [0, 0, 90]}}
    - {type: mug, name: mug, pose: {position: [0.32, -0.18, -0.25], rpy_deg: [0, 0, -40]}}
    - {type: cup, name: cup, pose: {position: [0.55, -0.10, -0.25], rpy_deg: [0, 0, 0]}}
    - {type: box, name: box, pose: {position: [0.52, 0.22, -0.25], rpy_deg: [0, 0, 35]}}
    - {type: bowl, name: bowl, pose: {position: [0.30, 0.22, -0.25], rpy_deg: [0, 0, 0]}}
    - {type: vase, name: vase, pose: {position: [0.48, -0.24, -0.25], rpy_deg: [0, 0, 0]}}
params:
  attempts: 30
quick_params:
  attempts: 2
  batch_size: 50
trials: 1
seed: 3
save_images: true
expect:
  attempts: {min: 30}
  objects_in_storage_truth: {max: 3}
  successful: {max: 4}
  unsuccessful: {min: 18}
quick_expect:
  attempts: {min: 2}
  hypotheses_processed: {min: 2}
