# [G] §4.1, Fig. 4 and the deliverable's Fig. 7: the robot learns its body
# image by moving. An upside-down green cup enters: the reflex tries to grasp
# it, the fingers feel the failure, and the robot pushes it instead. Then a
# spoon enters, and the reflex's grasp on its primitives holds it; its
# primitives join the body image while the robot moves with it; it pushes a
# second newcomer (a box) with the held spoon; bored by moves the body image
# predicts, it puts the spoon down and the spoon leaves the body image.
experiment: temporary_embodiment
description: "[G] Fig. 4: body image from motion; a held spoon joins it, pushes a newcomer and leaves it again."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene:
  floor: foam
  objects:
    # Parked out of view until it enters at (tool_x, tool_y). An 8 mm (wooden) handle: docs/embodiment.md.
    - {type: spoon, name: spoon, size: {handle_thickness: 0.008}, pose: {position: [0.84, 0.36, -0.25], rpy_deg: [0, 0, 20]}}
    # Wider than the gripper opens (90 mm at its upturned foot), and open side down: no grasp holds it.
    - {type: cup, name: green_cup, color: [0.15, 0.65, 0.2, 1], size: {radius: 0.055, base_radius: 0.045, height: 0.07}, pose: {position: [0.84, -0.55, -0.18], rpy_deg: [180, 0, 0]}}
    - {type: box, name: newcomer, pose: {position: [0.84, 0.55, -0.25], rpy_deg: [0, 0, 0]}}
params:
  tool: spoon
  newcomer: newcomer
  first_newcomer: green_cup
  first_newcomer_x: 0.40
  first_newcomer_y: -0.20
  tool_x: 0.42
  tool_y: 0.10
trials: 2
quick_trials: 1
seed: 7
save_images: true
expect:
  gripper_body_fraction: {min: 0.4, stat: min}
  false_body_fraction: {max: 0.02, stat: max}
  tool_held: {min: 1.0, stat: min}
  tool_integrated_fraction_final: {min: 0.5, stat: min}
  tool_push_success: {min: 1.0, stat: min}
  first_grasp_success: {max: 0.0, stat: max}
  pushed_after_failed_grasp: {min: 1.0, stat: min}
  deintegration_time_s: {min: 0.0, stat: min}
  released_by_boredom: {min: 1.0, stat: min}
  moves_after_push_to_boredom: {min: 5.0, stat: min}
