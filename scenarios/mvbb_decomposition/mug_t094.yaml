# [C] Table I: the mug model decomposed at gain t = 0.94.
experiment: mvbb_decomposition
description: "[C] Table I: mug, t = 0.94."
params:
  model: mug
  gain: 0.94
trials: 1
seed: 1
expect:
  points_outside: {max: 0}
  boxes: {min: 1}
