experiment: hand_made
params:
  alpha: 0.25
  strategy: random
expect:
  success_rate: {min: 0.5}
