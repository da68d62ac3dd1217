# The square along a curved path ([E] Fig. 3 shows a curved desired motion).
experiment: poking
description: "[E]: square along a quarter arc (r = 0.2 m) with feedback."
params:
  shape: square
  path: arc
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
