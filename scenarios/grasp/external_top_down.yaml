# An external strategy in Python that sees only the stereo pair
# (examples/strategies/top_down_stereo.py, docs/strategies.md): its own
# rectification and SGBM matching, the support plane, the clusters on it, and
# closing grasps from above across each cluster's narrow side. The tea box
# (object 2) alone, dropped with a random yaw, as scenarios/box_grasp/tea_box.yaml.
# Debian's python3 with python3-numpy and python3-opencv.
experiment: grasp
description: "Top-down grasps from the stereo pair alone (a Python strategy): the tea box in ten poses."
strategy: {external: [/usr/bin/python3, ../../examples/strategies/top_down_stereo.py]}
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
trials: 10
quick_trials: 2
seed: 24
save_images: true
expect:
  successful: {min: 0.5}
quick_expect:
  attempts: {min: 1}
