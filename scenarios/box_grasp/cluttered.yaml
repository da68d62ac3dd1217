# [C] §IV-B on the robot, a cluttered scene: five objects a few centimetres
# apart, seen through dense stereo, segmented, decomposed and grasped until
# the attempts are used up. Shared with scenarios/grasp_reflex/box_scenes/cluttered.yaml.
experiment: box_grasp
description: "Box grasps from dense stereo on a cluttered scene (tea box, carton, can, mug, toolbox)."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    - {type: box, name: tea_box, pose: {position: [0.45, -0.02, -0.25], rpy_deg: [0, 0, 25]}}
    - {type: carton, name: carton, pose: {position: [0.36, 0.12, -0.25], rpy_deg: [0, 0, 10]}}
    - {type: can, name: can, pose: {position: [0.56, 0.10, -0.25], rpy_deg: [0, 0, 0]}}
    - {type: mug, name: mug, pose: {position: [0.36, -0.16, -0.25], rpy_deg: [0, 0, 70]}}
    - {type: toolbox, name: toolbox, pose: {position: [0.58, -0.17, -0.25], rpy_deg: [0, 0, -15]}}
params:
  attempts: 10
quick_params:
  attempts: 2
trials: 1
seed: 1
save_images: true
expect:
  objects_found: {min: 5}
  attempts: {min: 1}
quick_expect:
  objects_found: {min: 5}
