# [A] §9 scene 4: a box, a cup and a bottle (Fig. 10); [A] Table 1 column 'col+gr', Table 2 counts (every column, first look).
# Every hypothesis is tested on the scene as it was ([A] §9), up to `attempts`.
experiment: grasp_reflex
description: "[A] §9 scene 4: a box, a cup and a bottle (Fig. 10), relations col with grouping (aarno2007)."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene_from: three_objects_gr_pl_col.yaml
params:
  ega_definition: aarno2007
  aarno_relations: col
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
