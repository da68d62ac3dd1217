experiment: settle
cameras:
  stereo:
    model: bumblebee2
    lens: 97deg
