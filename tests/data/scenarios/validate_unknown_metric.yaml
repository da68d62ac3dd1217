experiment: hand_made
expect:
  success_rate: {min: 0.5}
  grasp_quality:
    min: 0.1
