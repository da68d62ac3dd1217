# The thesis's random baseline (§7.2) as an external strategy in Python
# (examples/strategies/random_grasps.py): blind to the scene, its randomness
# from the trial's seed, so the same run gives the same trials with any
# --jobs and shards. Complex scene 1 of scenarios/random_grasp/.
experiment: grasp
description: "Random grasps from a Python strategy on complex scene 1 (8 objects)."
strategy: {external: [/usr/bin/python3, ../../examples/strategies/random_grasps.py]}
scene_from: ../random_grasp/complex_scene_1.yaml
params:
  attempts: 30
quick_params:
  attempts: 2
trials: 1
seed: 1
expect:
  attempts: {min: 30}
  successful: {max: 4}
quick_expect:
  attempts: {min: 2}
