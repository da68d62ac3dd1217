# An isosceles triangle along the straight path.
experiment: poking
description: "[E]: triangle, 30 cm straight path."
params:
  shape: triangle
  path: line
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
