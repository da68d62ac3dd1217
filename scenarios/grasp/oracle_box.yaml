# The oracle strategy (grasps from the true object pose; an oracle mode) on
# the thesis's object 2, the box, alone in three poses: the evaluator's
# upper bound and a check on it (docs/strategies.md, "The oracle"). Every
# trial's first grasp should hold the box.
experiment: grasp
strategy: oracle
description: "The oracle strategy on the box alone: the upper bound of the grasp evaluator."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  randomiser:
    count: 1
    pool: [box]
    region: {min: [0.40, -0.08], max: [0.52, 0.08]}
    drop_height: 0.03
params:
  attempts: 3
trials: 3
quick_trials: 1
seed: 2
expect:
  successful: {min: 1, stat: min}
  attempts: {max: 1, stat: max}
