# Two objects at one position (they overlap), and two boxes side by side
# whose faces touch (they do not).
experiment: settle
scene:
  objects:
    - {type: mug, name: red_mug, pose: {position: [0.45, 0.0, -0.25]}}
    - {type: mug, name: blue_mug, pose: {position: [0.45, 0.0, -0.25], rpy_deg: [0, 0, 90]}}
    - {type: box, name: left_box, pose: {position: [0.40, 0.3, -0.25]}}
    - {type: box, name: right_box, pose: {position: [0.50, 0.3, -0.25]}}
