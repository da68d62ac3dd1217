experiment: hand_made
params:
  use_foam: "yes"
