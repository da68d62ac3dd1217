#pragma once
// The camera path of [C] Fig. 5(j) inside a trial (docs/boxes.md, "The camera
// path"): the workcell's Bumblebee2 pair rendered and handed to the path
// (strategies/camera_path.hpp). Also the scoring of its clusters against the
// true objects (scoring only: nothing here feeds a strategy).
#include <Eigen/Core>

#include <nlohmann/json.hpp>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "grasp/box_decomposition.hpp"
#include "harness/experiment.hpp"
#include "strategies/camera_path.hpp"
#include "vision/point_segmentation.hpp"

namespace oac::experiments {

// Renders the trial's current state (kinematics must be current) and runs
// the camera path (strategies/camera_path.hpp) on it, the support plane's
// RANSAC seeded from the trial's stream "support_plane".
strategies::CameraObjects perceive_objects(harness::TrialContext& ctx, const strategies::CameraPathSettings& s);


// --- Scoring against the truth ----------------------------------------------

struct TrueObject {
  std::string name;
  std::vector<Eigen::Vector3d> surface;  // surface samples in the base frame, now
  Eigen::Vector3d centre;                // centre of the surface samples' axis-aligned bounds
};
// The objects of the workcell as they are in `ctx.data` (mj_forward done), 3000 surface samples each.
std::vector<TrueObject> true_objects(const harness::TrialContext& ctx);

struct ClusterScore {
  int object = -1;                       // index into the true objects; -1: nothing within `spurious_distance`
  double distance_to_surface = 0;        // m: median over the cluster of the distance to that object's surface
  double centre_error = 0;               // m: root box centre to the object's centre
};

struct SceneScore {
  std::vector<ClusterScore> clusters;
  int objects = 0;                       // true objects in the workspace
  int objects_found = 0;                 // with at least one cluster
  int split_objects = 0;                 // with more than one cluster
  int merged_clusters = 0;               // clusters holding points of two or more objects (> 10 % each)
  int spurious_clusters = 0;             // clusters near no object
  nlohmann::json to_json() const;
};

// Each cluster goes to the object whose surface is nearest to most of its
// points; `root_boxes` (one per cluster, same order) give the centre errors.
SceneScore score_clusters(const std::vector<std::vector<Eigen::Vector3d>>& clusters,
                          const std::vector<grasp::OrientedBox>& root_boxes, const std::vector<TrueObject>& truth,
                          const vision::WorkspaceBox& workspace, double spurious_distance = 0.02);

}  // namespace oac::experiments
