#pragma once
// The frames of a temporary_embodiment trial ([G] §4.1; docs/embodiment.md):
// the arm moves (process D), the rendered stereo pair is perceived, the body
// image (processes B, C) and the novelty (G) are updated from the 3D
// primitives and the joint sensors alone, and each frame is scored against
// the truth (body_label_scoring.hpp) and drawn.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "core/rng.hpp"
#include "embodiment/body_image.hpp"
#include "embodiment/novelty.hpp"
#include "scoring/body_label_scoring.hpp"
#include "skills/session.hpp"
#include "harness/experiment.hpp"
#include "robot/controller.hpp"
#include "vision/perceive.hpp"

namespace oac::experiments {

// One frame of the trial: what the body image made of it, and the truth.
struct FrameRecord {
  int frame = 0;
  std::string phase;
  double time = 0;
  int primitives = 0, body = 0;       // primitives above the table plane, and those labelled body
  scoring::BodyLabelScore truth;               // the labels by their true owners (scoring)
  int body_points = 0;
  bool evidence = false;
  double tool_height = 0;             // truth: the tool's height above the floor (scoring)
  // What the body image predicted of this motion, and the boredom (holding).
  int moving_near_body = 0, predicted = 0;
  double unpredictability = 0;
  int boredom_b = -1;                 // B after this frame's move (-1: not holding)
  std::string boredom_reason;
  int novel = 0;                      // primitives in the largest new group (process G)
};

nlohmann::json frame_json(const FrameRecord& f);

class EmbodimentRun {
 public:
  // `table_plane_margin`: primitives lower than this above the floor lie on
  // the table plane, which the robot knows (neither body nor novel).
  EmbodimentRun(harness::TrialContext& ctx, skills::RobotSession& robot, const embodiment::BodyImageParams& body_image,
                const embodiment::NoveltyParams& novelty, double table_plane_margin);

  int tool = -1;         // object index of the held tool, while held
  int tool_object = -1;  // the tool's object index (scoring its height)
  int drifting = -1;     // object index of the object that moves on its own (a test device)
  std::vector<FrameRecord> frames;
  std::vector<std::string> images;

  // Moves the TCP to a random pose above the table (process D) and
  // perceives; false (and no frame) when no pose was reachable.
  bool wander(const std::string& phase, const robot::TrajectoryLimits& limits = {0.5, 4.0});
  // Perceives without moving.
  void hold_still(const std::string& phase);

  // The largest group of the last frame's new primitives (process G), its
  // members indices into last_scene().primitives.
  embodiment::NovelGroup largest_new_group() const;
  // Whether a group is large enough to be a new object.
  bool is_new_object(const embodiment::NovelGroup& group) const;

  const embodiment::BodyImage& body() const { return body_; }
  const vision::SceneRepresentation& last_scene() const { return last_scene_; }

 private:
  Eigen::Isometry3d tcp_from_joints() const;
  void perceive(const std::string& phase);
  FrameRecord record_frame(const std::string& phase, const std::vector<Eigen::Vector3d>& points,
                           const embodiment::FrameUpdate& update, const Eigen::Isometry3d& tcp,
                           const Eigen::Vector3d& camera) const;
  void save_picture(const cv::Mat& left);
  void drift();

  harness::TrialContext& ctx_;
  skills::RobotSession& robot_;
  embodiment::BodyImage body_;
  embodiment::NoveltyDetector novelty_;
  Rng motion_rng_, drift_rng_;
  int robot_root_ = 0;
  vision::PerceptionParams perception_;
  double table_plane_margin_;
  vision::SceneRepresentation last_scene_;
  std::vector<bool> last_body_;   // per primitive above the table plane
  std::vector<int> last_index_;   // their indices into last_scene_.primitives
};

}  // namespace oac::experiments
