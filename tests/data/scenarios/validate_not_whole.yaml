experiment: hand_made
params:
  alpha: 0.5
  n_hypotheses: 7.5
