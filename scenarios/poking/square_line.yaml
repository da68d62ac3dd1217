# [E] Fig. 2 and 3: a square poked by a free finger; learning curves, the
# quasi-static reference, and the 30 cm straight path with and without
# feedback and with online updating. Acceptance of issue 8: the learned model
# beats the constant mean by a clear margin, feedback tracks the line within
# 2 cm on average, the blind execution is clearly worse.
experiment: poking
description: "[E]: square, 30 cm straight path; learned vs constant mean; feedback vs blind."
params:
  shape: square
  path: line
trials: 3
quick_trials: 1
seed: 8
quick_params:
  test_pokes: 50
  curve_pokes: "10,40,100"
  train_pokes: 100
  response_points: 16
  analytic: true
expect:
  prediction_error: {max: 0.5}
  constant_mean_error: {min: 0.9}
  tracking_error_mean_m: {max: 0.02}
  open_loop_tracking_error_mean_m: {min: 0.03}
  final_error_m: {max: 0.03}
  curve_error_random_first: {min: 0.6}
  curve_error_random_last: {max: 0.5}
