experiment: hand_made
params:
  strategy: greedy
