# [A] §9 scene 1: a plate (Fig. 8); [A] Table 1 column 'gr+pl+col', Table 2 counts (every column, first look).
# Every hypothesis is tested on the scene as it was ([A] §9), up to `attempts`.
experiment: grasp_reflex
description: "[A] §9 scene 1: a plate (Fig. 8), relations pl+col with grouping (aarno2007)."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    - {type: plate, name: plate, pose: {position: [0.45, 0.0, -0.25], rpy_deg: [0, 0, 0]}}
params:
  ega_definition: aarno2007
  aarno_relations: pl+col
  aarno_grouping: true
  reset_scene_after_attempt: true
  attempts: 20
  per_cycle: 20
quick_params:
  attempts: 2
  per_cycle: 2
trials: 1
seed: 1
save_images: true
expect:
  primitives_3d: {min: 50}
  attempts: {min: 1}
quick_expect:
  primitives_3d: {min: 50}
