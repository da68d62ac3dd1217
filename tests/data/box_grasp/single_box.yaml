# tests/e2e/test_box_grasp_cli.cpp: one tea box on the foam floor, seen through dense
# stereo (not the oracle), decomposed and grasped on a box face in physics.
experiment: box_grasp
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    - {type: box, name: tea_box, pose: {position: [0.46, 0.02, -0.25], rpy_deg: [0, 0, 20]}}
params:
  input: camera
  attempts: 2
trials: 1
seed: 3
save_images: true
