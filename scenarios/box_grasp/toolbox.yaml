# [C] §IV-B on the robot: the toolbox (object 9) alone, five poses: only its handle fits the gripper.
# The scene (one object dropped with a random yaw per trial) is shared with
# scenarios/grasp_reflex/box_scenes/toolbox.yaml, so the reflex meets the same objects.
experiment: box_grasp
description: "Box grasps from dense stereo: the toolbox (object 9) alone, five poses: only its handle fits the gripper."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  randomiser:
    count: 1
    pool: [toolbox]
    region: {min: [0.40, -0.08], max: [0.52, 0.08]}
    drop_height: 0.03
params:
  attempts: 5
quick_params:
  attempts: 2
trials: 5
quick_trials: 1
seed: 1
save_images: true
expect:
  objects_found: {min: 1, stat: min}
  clusters: {min: 1, stat: min}
  attempts: {min: 1}
quick_expect:
  objects_found: {min: 1}
  attempts: {min: 1}
