# [B] Fig. 9, last column: a tilted object. A cup standing on a ramp (a
# fixed plate) tilted 25 deg sideways; the metric max_brim_tilt_deg
# reports the tilt it settled at.
experiment: circle_grasp
description: "[B] §3.3: a cup tilted 25 deg sideways on a ramp."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    - {type: thin_plate, name: ramp, fixed: true, size: {length: 0.25, width: 0.15, thickness: 0.01}, color: grey, pose: {position: [0.4500, 0.0000, -0.2173], rpy_deg: [25, 0, 0]}}
    - {type: cup, name: cup, pose: {position: [0.4500, -0.0051, -0.2064], rpy_deg: [25, 0, 0]}}
params:
  attempts: 5
quick_params:
  attempts: 1
trials: 1
seed: 1
save_images: true
expect:
  max_brim_tilt_deg: {min: 20, max: 30}
  attempts: {min: 1}
quick_expect:
  max_brim_tilt_deg: {min: 20, max: 30}
  attempts: {min: 1}
