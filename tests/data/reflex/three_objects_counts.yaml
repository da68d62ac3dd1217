# [A]'s three-object scene with aarno2007: Table 2 counts, one attempt.
experiment: grasp_reflex
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene_from: ../../../scenarios/grasp_reflex/aarno/three_objects_gr_pl_col.yaml
params:
  ega_definition: aarno2007
  attempts: 1
  ft_calibration_samples: 20
trials: 1
seed: 1
