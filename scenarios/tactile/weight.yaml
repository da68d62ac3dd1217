# [D] §III-C, Figs. 8-9: a cup grasped with the tactile arrays and lifted 1 cm,
# filled with steel discs from 100 g to 400 g, then 20 repeats at 400 g.
experiment: haptic_weight
description: A 100 g cup filled with six 50 g discs, d = s - n per weight, 20 repeats at 400 g.
robot: cartesian_pg70_tactile
scene:
  floor: hard
  storage_box: false
  objects:
    # A cup without a handle (a handle's torque turns the cup in the grasp).
    - {type: tin, name: cup, size: {radius: 0.030, height: 0.095}, mass: 0.10, friction: 0.8, pose: {position: [0.45, 0.0, -0.25]}}
    - {type: weight_disc, name: w1, pose: {position: [0.80, 0.50, -0.25]}}
    - {type: weight_disc, name: w2, pose: {position: [0.80, 0.55, -0.25]}}
    - {type: weight_disc, name: w3, pose: {position: [0.80, 0.60, -0.25]}}
    - {type: weight_disc, name: w4, pose: {position: [0.80, 0.65, -0.25]}}
    - {type: weight_disc, name: w5, pose: {position: [0.70, 0.50, -0.25]}}
    - {type: weight_disc, name: w6, pose: {position: [0.70, 0.55, -0.25]}}
params:
  # 0.5 N per array ([D]) cannot hold 400 g here: with the rubber's friction of 1
  # the weight needs 2 N per finger, and 3 N and 6 N still let 350-400 g slip
  # (MuJoCo's friction is soft). docs/tactile.md.
  grip_force_n: 10.0
trials: 2
quick_trials: 1
seed: 14
quick_params:
  repeats_full: 3
  fill_steps: 3
expect:
  slope: {min: 0.05, stat: mean}
  dropped: {max: 0, stat: max}
