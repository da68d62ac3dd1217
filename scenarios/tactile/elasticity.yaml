# [D] §III-D, Figs. 10-11: a plastic cup (59 mm at the top, 57.5 mm at the
# bottom) squeezed to 5 N at five heights, then 11 times at the top and 16
# times at the bottom.
experiment: elasticity
description: Squeeze an elastic cup to 5 N at five heights; Hooke's law per height; the top and bottom clusters of the distance to 5 N.
robot: cartesian_pg70_tactile
scene:
  floor: hard
  storage_box: false
  objects:
    - {type: elastic_cup, name: cup, fixed: true, pose: {position: [0.45, 0.0, -0.25]}}
trials: 2
quick_trials: 1
seed: 15
quick_params:
  heights: 3
  repeats_top: 3
  repeats_bottom: 3
expect:
  stiffness_slope_per_m: {max: 0, stat: max}
  separation: {min: 2.0, stat: min}
  missed: {max: 0, stat: max}
