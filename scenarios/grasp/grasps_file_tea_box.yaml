# Saved grasps replayed on the robot (docs/strategies.md, "Grasp files"): the
# tea box of scenarios/scripted_grasp/box_top_grasp.yaml, and per trial the
# grasps of tea_box_grasps.jsonl: trial 0 the good vertical grasp, trial 1 a
# grasp that is no rotation (counted invalid), one 3 cm too low (the F/T
# detector stops it) and the good one, trial 2 no entry (nothing proposed).
experiment: grasp
description: "Saved grasps on the tea box: a good one, an invalid one, one too low, and a trial without grasps."
strategy: {grasps_file: tea_box_grasps.jsonl}
scene:
  floor: foam
  objects:
    - {type: box, name: tea_box, pose: {position: [0.42, 0.02, -0.25], rpy_deg: [0, 0, 0]}}
params:
  attempts: 5
trials: 3
seed: 24
expect:
  successful: {min: 0.6}               # trials 0 and 1 lift the box, trial 2 has no grasp
  invalid_grasps: {min: 1, stat: max}  # trial 1's first grasp
  collisions: {min: 1, stat: max}      # trial 1's second
