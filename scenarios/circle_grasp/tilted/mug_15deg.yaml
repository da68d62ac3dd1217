# [B] Fig. 9, last column: a tilted object. A mug standing on a ramp (a
# fixed plate) tilted 15 deg towards the camera; the metric max_brim_tilt_deg
# reports the tilt it settled at.
experiment: circle_grasp
description: "[B] §3.3: a mug tilted 15 deg towards the camera on a ramp."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    - {type: thin_plate, name: ramp, fixed: true, size: {length: 0.25, width: 0.15, thickness: 0.01}, color: grey, pose: {position: [0.4500, 0.0000, -0.2166], rpy_deg: [0, 15, 0]}}
    - {type: mug, name: mug, pose: {position: [0.4531, 0.0000, -0.2051], rpy_deg: [0, 15, 0]}}
params:
  attempts: 5
quick_params:
  attempts: 1
trials: 1
seed: 1
save_images: true
expect:
  max_brim_tilt_deg: {min: 10, max: 20}
  attempts: {min: 1}
quick_expect:
  max_brim_tilt_deg: {min: 10, max: 20}
  attempts: {min: 1}
