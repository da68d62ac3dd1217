# Objects placed by hand (not randomised) on the hard floor variant: upright
# vessels, a box on its face, a plate and a knife, as in thesis Fig. 7.2-7.29.
experiment: settle
description: Five hand-placed objects settle on the hard floor; exercises explicit poses.
scene:
  floor: hard
  objects:
    - {type: mug, name: red_mug, color: red, pose: {position: [0.40, -0.15, -0.25], rpy_deg: [0, 0, 30]}}
    - {type: box, name: tea_box, pose: {position: [0.50, 0.05, -0.25], rpy_deg: [0, 0, -20]}}
    - {type: can, name: can, color: blue, pose: {position: [0.38, 0.15, -0.25]}}
    - {type: plate, name: plate, color: white, pose: {position: [0.58, -0.12, -0.25]}}
    - {type: knife, name: knife, pose: {position: [0.62, 0.16, -0.25], rpy_deg: [0, 0, 70]}}
trials: 3
quick_trials: 1
seed: 4
save_images: true
expect:
  settled: {min: 1.0, stat: min}
  at_rest_fraction: {min: 1.0, stat: min}
  time_to_rest_s: {max: 2.0, stat: max}
  max_penetration_mm: {max: 1.0, stat: max}
  energy_drift: {min: -0.02, max: 0.02}
