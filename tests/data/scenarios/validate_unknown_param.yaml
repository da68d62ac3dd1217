experiment: hand_made
params:
  alpha: 0.25
  beta: 3
