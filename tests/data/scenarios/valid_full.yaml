# Every key of the schema, with values that differ from the defaults.
experiment: settle
name: settle_full
description: "A mug, a can and a box on the hard floor, plus five random drops."
robot: rx60_pg70
cameras:
  stereo:
    model: bumblebee2
    lens: 43deg
    resolution: [640, 480]
    baseline: 0.12
    position: [1.2, 0.0, 0.45]
    look_at: [0.45, 0.0, -0.25]
    znear: 0.1
    zfar: 4
scene:
  floor: hard
  storage_box: false
  objects:
    - type: mug
      name: red_mug
      size: {radius: 0.04, height: 0.1}
      color: red
      mass: 0.3
      friction: 0.9
      pose:
        position: [0.45, 0.0, -0.25]
        rpy_deg: [0, 0, 90]
    - type: can
      color: [0.1, 0.2, 0.3, 0.5]
      fixed: true
      pose:
        position: [0.5, 0.2, -0.25]
        quat: [2, 0, 0, 0]
    - type: box
      size: {length: 0.12}
      pose: {position: [0.6, -0.2, -0.25], rpy_deg: [90, 0, 0]}
  randomiser:
    count: 5
    pool: [mug, can, box]
    region: {min: [0.3, -0.3], max: [0.65, 0.3]}
    drop_height: 0.15
    seed: 18446744073709551615
params:
  settle_time: 2.5
  count: 3
  verbose: true
  label: "7"
  mode: fast
trials: 10
quick_trials: 2
seed: 42
save_images: true
expect:
  at_rest_fraction: {min: 0.9}
  max_penetration_mm:
    max: 5
    stat: max
