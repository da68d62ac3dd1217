experiment: settle
scene_from: negative_mass.yaml
