# [G] §5.1, Fig. 5: a pusher that should clear its path of boxes learns by
# doing. It starts with an innate "Go"; when nothing it knows can be performed
# it asks the teacher, who names "PFR" (push the box ahead from the right) or
# "PL" (push the box beside it away). Then STRIPS-like rules induced from its
# cause-effect pairs plan the clearing of arrangements it has not seen.
# Acceptance of issue 9: fewer teacher requests as it goes; the rules clear
# the unseen arrangements.
experiment: discovery_by_doing
description: "[G] Fig. 5: learn Go/PFR/PL by doing with a teacher, then plan with the induced rules on unseen arrangements."
params:
  episodes: 12
  test_arrangements: 4
trials: 3
quick_trials: 1
seed: 5
quick_params:
  episodes: 8
  test_arrangements: 2
save_images: true
expect:
  rules_learned: {min: 3, stat: min}
  plan_success: {min: 0.75, stat: mean}
