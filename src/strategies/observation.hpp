#pragma once
// What a grasp strategy is given at the start of each exploration cycle
// (DESIGN.md, "The one rule"): what the robot in the source could sense. The
// stereo pair as rendered, the calibration, the robot's own state, the
// outcomes of this trial's earlier attempts, and products the harness
// computes from those pixels. Ground truth (the depth buffers, the true
// object poses) is here only when the scenario names an oracle mode, and the
// trial's record then says so (`observation: oracle`).
#include <Eigen/Geometry>
#include <mujoco/mujoco.h>
#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "render/calibration.hpp"
#include "render/stereo_renderer.hpp"
#include "vision/primitives.hpp"

namespace oac::strategies {

// The robot's state as its own sensors give it (robot base frame).
struct RobotState {
  std::array<double, 6> joints{};                         // rad, the RX60's six joints
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();  // the TCP pose by forward kinematics
  double gripper_opening = 0;                             // m, the PG70's finger distance
  std::array<double, 6> ft{};                             // the FTACL 50-80's reading: N (x, y, z), N m (x, y, z), sensor frame
};

// One earlier attempt of this trial, as the robot saw it end (the outcome
// classes of thesis §7.1, from the finger distance and the F/T sensor only).
struct AttemptFeedback {
  int attempt = 0;                    // 0-based within the trial
  int cycle = 0;
  int rank = 0;                       // 0-based rank of the grasp in its cycle's proposal
  std::string label;                  // the strategy's label for the grasp
  std::string outcome;                // success | unsuccessful | unstable | collision
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();  // the proposed TCP pose (base frame)
  double finger_distance = -1;        // m, after closing or opening (-1: not reached)
  double finger_distance_home = -1;   // m, back at home after the lift (-1: not reached)
  double ft_peak_force = 0;           // N, max |F_d| while the F/T collision detector was armed
  double ft_peak_torque = 0;          // N m, the same for |T_d|
};

// A point cloud in the robot base frame, with the colour each point had in
// the left image (BGR).
struct ColouredCloud {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<unsigned char, 3>> colours;
};

// An object of the scene as it truly is (oracle only).
struct TrueObject {
  std::string name, type;                                  // scene name, object type (sim/objects.hpp)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // body frame in the robot base frame
  Eigen::Vector3d com = Eigen::Vector3d::Zero();           // centre of mass, base frame
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // of its geoms' box in the body frame, m
  Eigen::Vector3d box_centre = Eigen::Vector3d::Zero();    // that box's centre in the body frame
};

// A circular edge of a true object (a brim, a foot), base frame (oracle only).
struct TrueCircle {
  int object = -1;  // index into OracleView::objects
  std::string name; // "brim", "foot", ...
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double outer_radius = 0, inner_radius = 0;  // m
  bool brim = false;  // the rim of an opening
};

// Ground truth, in oracle modes only.
struct OracleView {
  cv::Mat left_depth, right_depth;       // CV_32FC1, metres along each optical axis, 0 where no surface
  std::vector<TrueObject> objects;
  std::vector<TrueCircle> circles;
  // The simulation itself, for oracle perception modes that sample the true
  // geometry (vision::oracle_edge_representation); never kept past the call.
  const mjModel* model = nullptr;
  const mjData* data = nullptr;
  std::vector<int> object_body;          // body ids of the scene objects in `model`
};

struct Observation {
  int trial = 0;
  int cycle = 0;   // 0-based exploration cycle
  // 0 at the cycle's start. k > 0: none of the grasps proposed so far in this
  // cycle was executable (unreachable, in collision, no path) and the cycle
  // asks for more; a strategy that has no more returns an empty proposal.
  int batch = 0;
  // The stereo pair as rendered: CV_8UC3, BGR (OpenCV's order), row 0 at the top.
  cv::Mat left, right;
  double image_time = 0;                 // s, simulated time of the rendered state
  // Both cameras in OpenCV conventions (K, D, and each camera's pose in the
  // robot base frame: R_base_cam, t_base_cam; R, T left -> right).
  render::StereoCalibration calibration;
  RobotState robot;
  std::vector<AttemptFeedback> earlier;  // this trial's attempts so far, in order
  // Computed by the harness from the pixels, when the strategy asks for it
  // (StrategyNeeds::cloud): the dense-stereo cloud of the pair (rectification
  // and StereoSGBM, vision/dense_stereo.hpp), in the robot base frame.
  std::optional<ColouredCloud> cloud;
  // Also from the pixels, when asked (StrategyNeeds::early_vision): the early
  // cognitive vision representation (docs/vision.md).
  std::optional<vision::SceneRepresentation> early_vision;
  std::optional<OracleView> oracle;      // only in an oracle mode (StrategyNeeds::oracle)

  // The left camera's pose in the robot base frame.
  Eigen::Isometry3d left_camera_pose() const;
  // The pair as the vision library takes it, with the depth buffers only in
  // an oracle mode.
  render::StereoFrame stereo_frame() const;
};

}  // namespace oac::strategies
