# The reflex on the scene of scenarios/box_grasp/cluttered.yaml, beside the box
# grasps ([C] §IV-B on the robot, issue 6): same scene, camera, seed and attempts.
experiment: grasp_reflex
description: "The early grasping reflex on box_grasp's cluttered scene."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene_from: ../../box_grasp/cluttered.yaml
params:
  attempts: 10
quick_params:
  attempts: 2
trials: 1
quick_trials: 1
seed: 1
save_images: true
expect:
  attempts: {min: 1}
