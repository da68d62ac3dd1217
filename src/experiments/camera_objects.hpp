#pragma once
// The camera path of [C] Fig. 5(j) inside a trial (docs/boxes.md, "The camera
// path"): the workcell's Bumblebee2 pair rendered, a dense cloud (StereoSGBM,
// or the true depth buffer in the `oracle` input), the support plane removed
// and the rest clustered per object. Also the scoring of those clusters
// against the true objects (scoring only: nothing here feeds a strategy).
#include <Eigen/Core>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "grasp/box_decomposition.hpp"
#include "harness/experiment.hpp"
#include "vision/dense_stereo.hpp"
#include "vision/point_segmentation.hpp"

namespace oac::experiments {

// `camera`: dense stereo on the rendered pair; `camera_oracle`: the true left depth buffer.
enum class CloudInput { camera, camera_oracle };
CloudInput cloud_input_from(const std::string& name);

struct CameraPathSettings {
  CloudInput input = CloudInput::camera;
  vision::DenseStereoParams stereo;
  int oracle_stride = 2;            // px between depth-buffer samples (the stereo cloud's density at downscale 2)
  vision::SegmentationParams segmentation;
};

// Parameters every camera-path experiment declares (names in docs/boxes.md).
std::vector<harness::ParamDecl> camera_path_param_decls();
CameraPathSettings camera_path_settings(const harness::Params& p);

struct CameraObjects {
  vision::DenseCloud cloud;
  vision::SegmentedScene scene;
  double cloud_ms = 0, segment_ms = 0;   // wall time
  cv::Mat left;                          // the left image it saw (BGR)
};

// Renders the trial's current state (kinematics must be current) and runs the path.
CameraObjects perceive_objects(harness::TrialContext& ctx, const CameraPathSettings& s);

// A box as JSON: centre, half extents, axes (rows are the box axes).
nlohmann::json box_json(const grasp::OrientedBox& b);

// The left image with each cluster's points in its colour and its leaf boxes'
// edges: the analogue of [C] Fig. 5(j).
cv::Mat cluster_picture(const cv::Mat& left, const render::CameraModel& cam,
                        const std::vector<std::vector<Eigen::Vector3d>>& clusters, const std::vector<grasp::BoxTree>& trees);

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
