experiment: settle
# the scene of valid_full.yaml, the rest its own
scene_from: valid_full.yaml
trials: 2
