experiment: hand_made
params:
  alpha: 1.5
