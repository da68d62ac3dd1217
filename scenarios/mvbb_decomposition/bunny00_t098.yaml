# [C] Table I: the bunny00 model decomposed at gain t = 0.98.
experiment: mvbb_decomposition
description: "[C] Table I: bunny00, t = 0.98."
params:
  model: bunny00
  gain: 0.98
trials: 1
seed: 1
expect:
  points_outside: {max: 0}
  boxes: {min: 1}
