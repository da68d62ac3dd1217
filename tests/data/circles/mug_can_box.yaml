# Two upright vessels and a box: circle detection scored against the truth,
# brim grasps executed in physics.
experiment: circle_grasp
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    - {type: mug, name: mug, pose: {position: [0.42, 0.10, -0.25], rpy_deg: [0, 0, 160]}}
    - {type: can, name: can, pose: {position: [0.50, -0.08, -0.25]}}
    - {type: box, name: box, pose: {position: [0.36, -0.12, -0.25], rpy_deg: [0, 0, 20]}}
params:
  attempts: 3
trials: 2
seed: 5
save_images: true
