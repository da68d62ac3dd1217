# Uneven pressure distribution: three supports and the centre of mass 1 cm off the centroid.
experiment: poking
description: "Uneven pressure: a square on three supports, centre of mass offset."
params:
  shape: square
  path: line
  support: tripod
  com_offset_x: 0.01
  com_offset_y: 0.005
  learning_curves: false
  response_points: 0
trials: 2
quick_trials: 1
seed: 8
quick_params:
  test_pokes: 30
  train_pokes: 120
  online_initial_pokes: 0
  analytic: false
expect:
  prediction_error: {max: 0.6}
  tracking_error_mean_m: {max: 0.02}
  final_error_m: {max: 0.04}
