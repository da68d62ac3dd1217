# [E] executed by the RX60 (issue 8): the square's model is learned with the
# free finger and transferred to the arm with the finger tool on its F/T
# sensor; the same inverse and feedback controller push the square along the
# 30 cm straight path, every poke placed by IK and tracked in physics by the
# arm's joint controller, the pose measured from the rendered top view with
# the arm parked. With and without feedback; the free finger on the same path
# in the same trial for comparison; held-out pokes made by both pushers.
experiment: poking
description: "[E] on the RX60: free-finger model transferred to the arm's finger tool, square, 30 cm line; feedback vs blind."
params:
  shape: square
  path: line
  pusher: arm
  learning_curves: false
  analytic: false
  response_points: 0
  arm_test_pokes: 30
trials: 2
quick_trials: 1
seed: 8
quick_params:
  test_pokes: 50
  train_pokes: 100
  arm_test_pokes: 4
  online_initial_pokes: 0
# Measured (docs/poking.md): feedback 7-8 mm mean, blind 25-43 mm mean and
# 18-21 cm off at the end; the transferred model predicts the arm's pokes as
# well as the free finger's.
expect:
  tracking_error_mean_m: {max: 0.02}
  final_error_m: {max: 0.03}
  open_loop_tracking_error_mean_m: {min: 0.015}
  open_loop_final_error_m: {min: 0.1}
  arm_unreachable_pokes: {max: 0}
