# A short temporary_embodiment run for the tests: fewer frames in each phase.
experiment: temporary_embodiment
description: short run for the tests
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    - {type: spoon, name: spoon, size: {handle_thickness: 0.008}, pose: {position: [0.84, 0.36, -0.25], rpy_deg: [0, 0, 20]}}
    - {type: box, name: drifter, size: {length: 0.05, width: 0.04, height: 0.04}, pose: {position: [0.80, -0.50, -0.25]}}
    - {type: cup, name: green_cup, color: [0.15, 0.65, 0.2, 1], size: {radius: 0.055, base_radius: 0.045, height: 0.07}, pose: {position: [0.84, -0.55, -0.18], rpy_deg: [180, 0, 0]}}
    - {type: box, name: newcomer, pose: {position: [0.84, 0.55, -0.25], rpy_deg: [0, 0, 0]}}
params:
  tool: spoon
  newcomer: newcomer
  drifting_object: drifter
  first_newcomer: green_cup
  first_newcomer_x: 0.40
  first_newcomer_y: -0.20
  tool_x: 0.42
  tool_y: 0.10
  first_grasp_attempts: 1
  learn_frames: 8
  after_frames: 5
trials: 1
seed: 7
