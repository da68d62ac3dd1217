# [C] Table I: the can model decomposed at gain t = 0.98.
experiment: mvbb_decomposition
description: "[C] Table I: can, t = 0.98."
params:
  model: can
  gain: 0.98
trials: 1
seed: 1
expect:
  points_outside: {max: 0}
  boxes: {min: 1}
