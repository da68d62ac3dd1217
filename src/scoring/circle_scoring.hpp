#pragma once
// Scoring circle detection against the scene's true circles ([B]; issue 5's
// metrics). Ground truth only scores here: nothing in this file feeds a
// strategy.
#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "render/calibration.hpp"
#include "sim/world.hpp"

namespace oac::scoring {

// A circular edge of an object in the scene, in the robot base frame.
struct TrueCircle {
  std::string object;                 // the object's scene name
  std::string name;                   // "brim", "foot", ... (sim::ObjectCircle)
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double outer_radius = 0, inner_radius = 0;
  bool brim = false;
  double tilt_deg = 0;                // angle of the normal from the vertical
  // Share of the edge the left camera sees (points on the outer edge whose
  // depth matches the rendered depth buffer): 1 unoccluded, 0 hidden.
  double visible_fraction = 0;
};

// The circles of every object at its current pose, with their visibility in
// the left camera of `calib` given that camera's rendered depth buffer.
std::vector<TrueCircle> true_circles(const sim::Workcell& wc, const mjData* d, const render::StereoCalibration& calib,
                                     const cv::Mat& left_depth);

// A detected circle as the scorer sees it.
struct CircleEstimate {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double radius = 0;
};

struct CircleMatchParams {
  // A detection is "of" a true circle when all three hold (ours: loose
  // enough that a 5 mm / 5 deg detection is never missed, tight enough
  // that the neighbouring object's circle is not taken).
  double max_centre_distance = 0.020;  // m
  double max_radius_difference = 0.012;
  double max_normal_angle_deg = 20.0;
  // A brim counts for recall when the camera sees at least this share of it
  // ("unoccluded"; [B]'s α3 = 60 % is the share the detector needs).
  double min_visible_fraction = 0.8;
};

struct CircleMatch {
  int truth = -1;               // index into the true circles, -1: a false circle
  double centre_error = 0;      // m
  double radius_error = 0;      // m, to the nearer of the edge's two sides (outer and inner face)
  double normal_error_deg = 0;  // unsigned: a normal and its opposite are the same plane
};

struct CircleScore {
  std::vector<CircleMatch> detections;   // one per detection, in order
  std::vector<int> detection_of_truth;   // per true circle: the detection matched to it, -1 none
  int visible_brims = 0;                 // brims counting for recall
  int detected_brims = 0;                // of those, matched
  int false_circles = 0;                 // detections matching no true circle of any kind
  // Detections of a true circle another detection already took (e.g. the
  // inner face of a rim beside the outer one): reported, not false.
  int duplicates = 0;
};

// Each true circle takes at most one detection (greedy by centre distance,
// ties by detection order); a second detection of an already matched circle
// is a duplicate.
CircleScore score_circles(const std::vector<TrueCircle>& truth, const std::vector<CircleEstimate>& detections,
                          const CircleMatchParams& p = {});

}  // namespace oac::scoring
