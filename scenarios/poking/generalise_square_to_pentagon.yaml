# Generalisation ([E] left it open): the networks learned on the square,
# mapped onto the pentagon's boundary by perimeter fraction. What happens
# (docs/poking.md): the predictions are much worse than the pentagon's own
# model (rotation worse than a constant mean), yet with feedback the pentagon
# still follows the line; the expectations record both.
experiment: poking
description: "Generalisation ([E] left it open): a model learned on the square controls the pentagon."
params:
  shape: pentagon
  train_shape: square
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
  prediction_error: {min: 0.5}
  tracking_error_mean_m: {max: 0.02}
