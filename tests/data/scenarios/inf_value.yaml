experiment: settle
cameras:
  stereo:
    lens: 65deg
    baseline: .inf
