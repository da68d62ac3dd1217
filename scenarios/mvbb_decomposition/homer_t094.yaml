# [C] Table I: the homer model decomposed at gain t = 0.94.
experiment: mvbb_decomposition
description: "[C] Table I: homer, t = 0.94."
params:
  model: homer
  gain: 0.94
trials: 1
seed: 1
expect:
  points_outside: {max: 0}
  boxes: {min: 1}
