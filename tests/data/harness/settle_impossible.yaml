# An expectation no settled scene can meet: the run must exit 1.
experiment: settle
scene:
  floor: hard
  storage_box: false
  randomiser:
    count: 1
    pool: [box]
params:
  max_settle_s: 1.0
  energy_window_s: 0.1
trials: 1
seed: 2
expect:
  max_penetration_mm: {min: 1000}
