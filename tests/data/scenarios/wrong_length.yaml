experiment: settle
cameras:
  stereo:
    position: [1.2, 0.0]
