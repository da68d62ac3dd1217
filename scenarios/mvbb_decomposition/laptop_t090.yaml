# [C] Table I analogue: the laptop model (our object, issue 6 inputs) decomposed at gain t = 0.90.
# The paper has no laptop; docs/results.md has our numbers only.
experiment: mvbb_decomposition
description: "[C] Table I analogue: laptop, t = 0.90 (no paper numbers)."
params:
  model: laptop
  gain: 0.90
trials: 1
seed: 1
expect:
  points_outside: {max: 0}
  boxes: {min: 2}   # base and lid at least (measured 4, 7, 12 at t = 0.90, 0.94, 0.98: docs/boxes.md)
  volume_ratio: {max: 0.5}   # the open laptop fills a quarter of its root box or less
