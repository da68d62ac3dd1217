# tests/data/reflex/box_alone.yaml through the grasping experiment with the
# reflex as its strategy (the same scene, seed and parameters).
experiment: grasp
strategy: {name: reflex, ega_definition: popovic2008}
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  randomiser:
    count: 1
    pool: [box]
    region: {min: [0.42, -0.05], max: [0.48, 0.05]}
    drop_height: 0.02
params:
  attempts: 2
  ft_calibration_samples: 20
trials: 2
seed: 3
save_images: true
