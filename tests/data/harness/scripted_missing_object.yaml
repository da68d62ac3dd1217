# A scripted grasp of an object the scene does not have: the trial ends in an
# error, which the summary line counts (tests/e2e/test_run_diagnosis_cli.cpp).
experiment: scripted_grasp
scene:
  objects:
    - {type: box, name: box, pose: {position: [0.45, 0.0, -0.25]}}
params: {object: cc}
