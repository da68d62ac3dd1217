# [D] §III-B and appendix, Figs. 6-7: an upside-down bowl fixed on the table,
# explored by the probe's element with the appendix's cycle (approach along
# the sensor normal, PI control of force and alignment, store p_c and n, lift
# off, step tangentially). The coefficients are ours: [D] gives none.
experiment: surface_exploration
description: The probe explores an upside-down salad bowl along four lines from its top; points and normals against the true surface.
robot: tactile_probe
scene:
  floor: hard
  storage_box: false
  objects:
    # A salad bowl 220 mm across and 45 mm high, upside down (roll 180 deg):
    # the body frame's origin, the centre of the foot, is then its top, the
    # bowl's height above the floor (z = -0.25). Its wall is a 16-sided cone
    # about 34 deg from the horizontal, its top the 96 mm foot disc.
    - {type: large_bowl, name: bowl, fixed: true, size: {radius: 0.11, base_radius: 0.05, height: 0.045}, pose: {position: [0.45, 0.0, -0.205], rpy_deg: [180, 0, 0]}}
params:
  surface_object: bowl
  # [D]: the controller "needs to be provided with location and orientation
  # of a point on the surface": 10 mm above the bowl's top, tool down.
  start_x: 0.45
  start_y: 0.0
  start_z: -0.195
trials: 3
quick_trials: 1
seed: 15
quick_params:
  lines: 2
expect:
  point_error_mm: {max: 2.0, stat: max}
  normal_error_deg: {max: 10.0, stat: max}
  points: {min: 20, stat: min}
