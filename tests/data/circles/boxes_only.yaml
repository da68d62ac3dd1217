# No circle in the scene: nothing detected, nothing tried.
experiment: circle_grasp
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    - {type: box, name: box, pose: {position: [0.42, 0.05, -0.25], rpy_deg: [0, 0, 20]}}
    - {type: carton, name: carton, pose: {position: [0.50, -0.10, -0.25], rpy_deg: [0, 0, 50]}}
params:
  attempts: 3
trials: 1
seed: 5
