# [C] Fig. 5(j): the five objects of scenarios/box_grasp/cluttered.yaml seen by
# the workcell's Bumblebee2, dense stereo (StereoSGBM), the floor plane
# fitted and removed, the rest clustered per object and each cluster
# decomposed at t = 0.94; clusters scored against the true objects.
experiment: mvbb_decomposition
description: "[C] Fig. 5(j): a cluttered scene through the camera path (camera), t = 0.94."
cameras:
  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}
scene_from: ../box_grasp/cluttered.yaml
params:
  input: camera
  gain: 0.94
trials: 1
seed: 1
save_images: true
expect:
  points_outside: {max: 0}
  objects_found: {min: 5}
  merged_clusters: {max: 0}
