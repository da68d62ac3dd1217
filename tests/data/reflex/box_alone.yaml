# The reflex on one box, randomised yaw per trial: perception from the rendered pair, EGAs, two attempts.
experiment: grasp_reflex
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
