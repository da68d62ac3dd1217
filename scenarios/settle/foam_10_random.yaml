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
# The rest bounds are rates, measured over 30 trials (seed 1) on both
# engines (docs/engine.md, "Resting contacts between boxes"): some drops end
# with a thin object across another, or a glass wobbling on its base rim,
# still moving after 10 s or moving again after rest. MuJoCo 2.2.2: 27 of 30
# trials met the former all-trials bounds (objects at rest 99.3 %, trials
# settled 96.7 %, mean time to rest 3.1 s); 4.2.0: 28 of 30 (99.7 %, 100 %,
# 2.8 s; one trial in ten takes 8-10 s, so two trials can average 5). These
# bounds hold with room on both and fail when resting breaks.
expect:
  at_rest_fraction: {min: 0.9}
  settled: {min: 0.8}
  time_to_rest_s: {max: 6.0}
  max_penetration_mm: {max: 8.0, stat: max}
  energy_drift: {min: -0.02, max: 0.02}
