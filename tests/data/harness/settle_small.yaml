# A small, fast settle scenario for the harness tests (determinism, resume).
experiment: settle
scene:
  floor: foam
  storage_box: false
  randomiser:
    count: 3
    pool: [box, can, mug]
    region: {min: [0.35, -0.15], max: [0.55, 0.15]}
    drop_height: 0.05
params:
  max_settle_s: 2.0
  energy_window_s: 0.2
trials: 6
seed: 11
expect:
  at_rest_fraction: {min: 0.5}
