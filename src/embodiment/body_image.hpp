#pragma once
// The robot's body image ([G] §4.1, processes B and C): which 3D primitives
// of the scene are its own body. Nothing is given: a primitive becomes body
// when, while the robot moves, it keeps its place in the robot's own frame
// (the TCP pose from its joint sensors) - the rigid-body-motion principle
// correlated with the robot's motor commands. A grasped tool that moves with
// the gripper is integrated the same way, step by step from the body outward
// (proximity, [G] §2), and leaves again once it no longer moves with it.
//
// The image is a set of points in the TCP frame, each with a confidence that
// rises when, after a motion of the robot, a moving primitive is seen where
// the point predicts, and falls when the point is in view but nothing moved
// there. Without motion there is no evidence either way.
#include <Eigen/Geometry>

#include <functional>
#include <optional>
#include <vector>

namespace oac::embodiment {

struct BodyImageParams {
  double match_radius = 0.012;    // m: a primitive confirms a point this close (TCP frame); about the stereo's scatter
  double static_radius = 0.008;   // m: a primitive this close to one of the last frame stayed put in the world
  double min_translation = 0.01;  // m of TCP motion between frames for evidence ...
  double min_rotation = 0.05;     // ... or rad
  double gain = 0.2;              // confidence added per confirming frame
  // Confidence lost per frame in view without confirmation: less than the
  // gain, because a point in view may still be hidden behind the gripper.
  double loss = 0.1;
  double threshold = 0.6;         // confidence from which a point is body
  // Proximity ([G] §2): a new candidate must be this close to the TCP, or to
  // a point that is already body.
  double tcp_proximity = 0.12;    // m
  double body_proximity = 0.04;   // m
};

struct BodyPoint {
  Eigen::Vector3d in_tcp = Eigen::Vector3d::Zero();
  double confidence = 0;
  int confirmations = 0;
  int born = 0;                   // the frame (update count) it was added in
};

struct FrameUpdate {
  std::vector<bool> body;         // per primitive of the frame, after the update
  bool evidence = false;          // the robot moved enough since the last frame
  int confirmed = 0, weakened = 0, added = 0, removed = 0;
  // What the image predicted of this motion ([G] §5's Unpredictability for
  // the motion of the body and what it holds): of the moving primitives
  // proximate to the body (`moving_near_body`), those a body point predicted
  // where they were seen (`predicted`). With evidence only.
  int moving_near_body = 0, predicted = 0;
  // Those primitives one by one (TCP frame), and whether each was predicted.
  std::vector<Eigen::Vector3d> near_in_tcp;
  std::vector<bool> near_predicted;
  // 1 - predicted / moving_near_body; 0 when nothing near the body moved.
  double unpredictability() const {
    return moving_near_body > 0 ? 1.0 - static_cast<double>(predicted) / moving_near_body : 0.0;
  }
};

class BodyImage {
 public:
  explicit BodyImage(BodyImageParams p = {}) : params_(p) {}

  // One frame: the primitives' positions (robot base frame), the TCP pose
  // from the robot's joint sensors, and whether a base-frame point is in the
  // camera's view (points out of view neither gain nor lose).
  FrameUpdate update(const std::vector<Eigen::Vector3d>& primitives, const Eigen::Isometry3d& tcp,
                     const std::function<bool(const Eigen::Vector3d&)>& in_view);
  // Labels without learning.
  std::vector<bool> label(const std::vector<Eigen::Vector3d>& primitives, const Eigen::Isometry3d& tcp) const;

  const std::vector<BodyPoint>& points() const { return points_; }
  int body_points() const;
  // The body point farthest from the TCP (TCP frame): the end of a held tool.
  std::optional<Eigen::Vector3d> farthest_body_point() const;
  const BodyImageParams& params() const { return params_; }
  int frames() const { return frames_; }

 private:
  BodyImageParams params_;
  std::vector<BodyPoint> points_;
  std::vector<Eigen::Vector3d> last_primitives_;
  std::optional<Eigen::Isometry3d> last_tcp_;
  int frames_ = 0;
};

// The height in the TCP frame from which a point lies at the fingers'
// height or below (TCP z points down from the hand, along the approach):
// the held tool's, not the arm's above, whose links move otherwise than the
// TCP.
inline constexpr double kFingerHeightInTcp = -0.02;  // m

// The part of the body image a held tool added: the body points born at
// update `born_from` (the grasp) or later, at the fingers' height or below
// (TCP z is the approach direction) and farther from the TCP's axis than
// the gripper reaches (`gripper_reach`, m). What the robot can tell of the
// tool from its own image, not from the truth.
std::vector<Eigen::Vector3d> held_tool_points(const BodyImage& body, int born_from, double gripper_reach);
// Of those, the one farthest from the TCP's axis (TCP frame): the tool's end.
std::optional<Eigen::Vector3d> held_tool_end(const BodyImage& body, int born_from, double gripper_reach);

}  // namespace oac::embodiment
