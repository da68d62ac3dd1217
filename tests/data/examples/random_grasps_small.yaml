# The Python random baseline (examples/strategies/random_grasps.py) on a small
# scene, for the determinism tests: --jobs 1, --jobs 2 and two shards merged
# must give the same trials.jsonl (apart from wall times).
experiment: grasp
strategy: {external: [/usr/bin/python3, ../../../examples/strategies/random_grasps.py]}
scene:
  floor: foam
  objects:
    - {type: box, name: box, pose: {position: [0.40, 0.05, -0.25], rpy_deg: [0, 0, 30]}}
    - {type: can, name: can, pose: {position: [0.45, -0.12, -0.25]}}
params:
  attempts: 2
  scene_knowledge: oracle
  ft_calibration_samples: 50
trials: 4
seed: 8
