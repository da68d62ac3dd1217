experiment: settle
cameras:
  stereo:
    position: [0.45, 0.0, 0.8]
    look_at: [0.45, 0.0, -0.25]
