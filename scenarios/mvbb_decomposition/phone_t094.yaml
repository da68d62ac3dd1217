# [C] Table I analogue: the phone model (our object, issue 6 inputs) decomposed at gain t = 0.94.
# The paper has no phone; docs/results.md has our numbers only.
experiment: mvbb_decomposition
description: "[C] Table I analogue: phone, t = 0.94 (no paper numbers)."
params:
  model: phone
  gain: 0.94
trials: 1
seed: 1
expect:
  points_outside: {max: 0}
  boxes: {min: 1, max: 2}
