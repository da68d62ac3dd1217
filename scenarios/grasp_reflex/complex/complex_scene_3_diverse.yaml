# selection: diverse (thesis §7.3). # Thesis §7.2, complex scene 3: the scene of scenarios/random_grasp/complex_scene_3.yaml, so
# the reflex and the random baseline meet the same objects (Tables 7.17-7.21).
experiment: grasp_reflex
description: "Thesis §7.2, complex scene 3: the reflex with the diversity-aware selection, 30 attempts."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene_from: ../../random_grasp/complex_scene_3.yaml
params:
  selection: diverse
  attempts: 30
quick_params:
  attempts: 2
trials: 1
seed: 1
save_images: true
expect:
  attempts: {min: 1}
  primitives_3d: {min: 100}
quick_expect:
  primitives_3d: {min: 100}
