# Ten objects from the evaluation set dropped onto the foam floor (thesis 7.2 scenes).
experiment: settle
description: Ten random objects from the evaluation set settle on the foam floor in front of the robot.
scene:
  floor: foam
  randomiser:
    count: 10
    pool: [mug, cup, plate, bowl, glass, knife, spoon, box, bottle, can, heavy_block, thin_plate, toolbox, vase]
    region: {min: [0.30, -0.30], max: [0.65, 0.30]}
    drop_height: 0.10
params:
  max_settle_s: 10.0   # a can dropped on its side may roll for several seconds on the foam
trials: 6
quick_trials: 2
seed: 1
save_images: true
expect:
  at_rest_fraction: {min: 1.0}
  settled: {min: 1.0, stat: min}
  time_to_rest_s: {max: 8.0, stat: max}
  max_penetration_mm: {max: 8.0, stat: max}
  energy_drift: {min: -0.02, max: 0.02}
