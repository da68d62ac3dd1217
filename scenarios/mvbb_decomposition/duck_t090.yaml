# [C] Table I: the duck model decomposed at gain t = 0.90.
experiment: mvbb_decomposition
description: "[C] Table I: duck, t = 0.90."
params:
  model: duck
  gain: 0.90
trials: 1
seed: 1
expect:
  points_outside: {max: 0}
  boxes: {min: 1}
