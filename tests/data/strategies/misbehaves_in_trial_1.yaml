# The external strategy end to end: a process that answers trial 1's observe
# with a line that is not JSON. Trial 1 must end with status strategy_error,
# trials 0 and 2 as if nothing had happened, the run must finish, exit 1.
experiment: grasp
description: An external strategy that misbehaves in trial 1 of 3.
strategy: {external: [python3, misbehaves_in_trial_1.py], call_timeout_s: 20, start_timeout_s: 20}
scene:
  floor: foam
  objects:
    - {type: box, name: box, pose: {position: [0.45, 0.0, -0.25], rpy_deg: [0, 0, 0]}}
params:
  attempts: 2
  place_in_storage: false
trials: 3
seed: 1
