# The scene of the harness tests' fake experiment (tests/unit/harness/
# test_runner.cpp): one box dropped beside the PG70 on its Cartesian mount, so
# a trial is a few physics steps of a small model and no real experiment.
experiment: fake_drop
robot: cartesian_pg70
scene:
  floor: hard
  storage_box: false
  objects:
    - {type: box, name: dropped_box, pose: {position: [0.45, 0.2, -0.2]}}
trials: 6
seed: 7
expect:
  trial_index: {max: 5}
