# [C] Table I: the homer model decomposed at gain t = 0.90.
experiment: mvbb_decomposition
description: "[C] Table I: homer, t = 0.90."
params:
  model: homer
  gain: 0.90
trials: 1
seed: 1
expect:
  points_outside: {max: 0}
  boxes: {min: 1}
