# [B] Fig. 9, last column: a tilted object. A can standing on a ramp (a
# fixed plate) tilted 20 deg away from the camera; the metric max_brim_tilt_deg
# reports the tilt it settled at.
experiment: circle_grasp
description: "[B] §3.3: a can tilted 20 deg away from the camera on a ramp."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    - {type: thin_plate, name: ramp, fixed: true, size: {length: 0.25, width: 0.15, thickness: 0.01}, color: grey, pose: {position: [0.4500, 0.0000, -0.2062], rpy_deg: [0, -20, 0]}}
    - {type: can, name: can, pose: {position: [0.4459, 0.0000, -0.1950], rpy_deg: [0, -20, 0]}}
params:
  attempts: 5
quick_params:
  attempts: 1
trials: 1
seed: 1
save_images: true
expect:
  max_brim_tilt_deg: {min: 15, max: 25}
quick_expect:
  max_brim_tilt_deg: {min: 15, max: 25}
