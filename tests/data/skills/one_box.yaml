# One tea box in front of the robot, for the exploration cycle's tests with
# strategies made for the test (tests/unit/skills/test_exploration_cycle.cpp).
experiment: grasp
strategy: oracle
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    - {type: box, name: tea_box, pose: {position: [0.42, 0.02, -0.25], rpy_deg: [0, 0, 0]}}
trials: 1
seed: 5
