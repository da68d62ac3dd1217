experiment: settle
scene:
  floor: hard
scene_from: valid_full.yaml
