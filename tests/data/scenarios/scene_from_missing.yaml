experiment: settle
trials: 2
scene_from: no_such_scene.yaml
