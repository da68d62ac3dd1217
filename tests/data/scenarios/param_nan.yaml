experiment: settle
params:
  gain: .nan
