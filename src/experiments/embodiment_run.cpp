#include "skills/trial_rendering.hpp"
#include "experiments/embodiment_run.hpp"

#include <cmath>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "render/stereo_renderer.hpp"
#include "robot/kinematics.hpp"
#include "sim/world.hpp"
#include "vision/draw.hpp"

namespace oac::experiments {

nlohmann::json frame_json(const FrameRecord& f) {
  auto frac = [](int part, int whole) { return whole > 0 ? static_cast<double>(part) / whole : 0.0; };
  return {{"frame", f.frame},
          {"phase", f.phase},
          {"time", f.time},
          {"primitives", f.primitives},
          {"body", f.body},
          {"body_points", f.body_points},
          {"evidence", f.evidence},
          {"gripper_body_fraction", frac(f.truth.robot_body, f.truth.robot)},
          {"tool_integrated_fraction", frac(f.truth.tool_body, f.truth.tool)},
          {"false_body_fraction", frac(f.truth.world_body, f.truth.world)},
          {"drifting_body_fraction", frac(f.truth.drifting_body, f.truth.drifting)},
          {"tool_primitives", f.truth.tool},
          {"tool_height_truth", f.tool_height},
          {"moving_near_body", f.moving_near_body},
          {"predicted", f.predicted},
          {"unpredictability", f.unpredictability},
          {"boredom_b", f.boredom_b},
          {"boredom_reason", f.boredom_reason},
          {"novel_primitives", f.novel}};
}

EmbodimentRun::EmbodimentRun(harness::TrialContext& ctx, skills::RobotSession& robot,
                             const embodiment::BodyImageParams& body_image, const embodiment::NoveltyParams& novelty,
                             double table_plane_margin)
    : ctx_(ctx),
      robot_(robot),
      body_(body_image),
      novelty_(novelty, sim::CellLayout::floor_z),
      motion_rng_(ctx.seed, "motions"),
      drift_rng_(ctx.seed, "drift"),
      table_plane_margin_(table_plane_margin) {
  const mjModel* m = ctx.model();
  robot_root_ = m->body_rootid[m->site_bodyid[robot.ids().tcp_site]];
  perception_.mode = vision::PerceptionMode::stereo;
}

Eigen::Isometry3d EmbodimentRun::tcp_from_joints() const {
  return robot::fk_tcp(robot::arm_qpos(ctx_.data, robot_.ids()));
}

bool EmbodimentRun::wander(const std::string& phase, const robot::TrajectoryLimits& limits) {
  for (int tries = 0; tries < 20; ++tries) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    // Holding, the hand stays level and high: a tilted spoon turns in the
    // fingers and its end finds the floor.
    const double yaw = motion_rng_.uniform(-1.0, 1.0), tilt = tool >= 0 ? 0.0 : motion_rng_.uniform(-0.3, 0.3);
    T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI + tilt, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    T.translation() = Eigen::Vector3d(motion_rng_.uniform(0.36, 0.54), motion_rng_.uniform(-0.10, 0.12),
                                      sim::CellLayout::floor_z + motion_rng_.uniform(tool >= 0 ? 0.17 : 0.13, 0.26));
    // Holding a tool, no half-turn of the hand (it would swing the tool round).
    const auto q = robot::choose_closest(tool >= 0 ? robot::ik_tcp(T) : robot::ik_tcp_symmetric(T),
                                         robot::arm_qpos(ctx_.data, robot_.ids()));
    if (q && tool >= 0) {
      const robot::Joints now = robot::arm_qpos(ctx_.data, robot_.ids());
      double largest = 0;
      for (int j = 0; j < 6; ++j) largest = std::max(largest, std::abs((*q)[j] - now[j]));
      if (largest > 1.2) continue;
    }
    if (!q) continue;
    robot_.move({*q}, limits);
    robot_.hold(0.3);
    perceive(phase);
    return true;
  }
  return false;
}

void EmbodimentRun::hold_still(const std::string& phase) {
  robot_.hold(0.3);
  perceive(phase);
}

embodiment::NovelGroup EmbodimentRun::largest_new_group() const {
  embodiment::NovelGroup group = novelty_.largest_new_group();
  for (int& member : group.members) member = last_index_[member];
  return group;
}

bool EmbodimentRun::is_new_object(const embodiment::NovelGroup& group) const {
  return novelty_.is_new_object(group);
}

// One frame: render, perceive, update the body image and the novelty, score.
void EmbodimentRun::perceive(const std::string& phase) {
  if (drifting >= 0 && phase == "learn_body") drift();
  mjData* d = ctx_.data;
  mj_forward(ctx_.model(), d);
  auto& renderer = skills::trial_renderer(ctx_);
  const render::StereoFrame frame = renderer.render(d);
  const render::StereoCalibration calib = renderer.calibration(d);
  vision::SceneRepresentation scene = vision::perceive(frame, calib, perception_);
  // The table's own texture lies on the table plane, which the robot knows.
  std::vector<Eigen::Vector3d> points;
  std::vector<int> index;
  for (std::size_t i = 0; i < scene.primitives.size(); ++i)
    if (scene.primitives[i].position.z() > sim::CellLayout::floor_z + table_plane_margin_) {
      points.push_back(scene.primitives[i].position);
      index.push_back(static_cast<int>(i));
    }
  const Eigen::Isometry3d tcp = tcp_from_joints();
  auto in_view = [&](const Eigen::Vector3d& p) {
    const cv::Vec3d c = render::to_camera(calib.left, cv::Vec3d(p.x(), p.y(), p.z()));
    if (c[2] <= 0) return false;
    const cv::Point2d px = render::project(calib.left, cv::Vec3d(p.x(), p.y(), p.z()));
    return px.x >= 0 && px.y >= 0 && px.x < calib.image_size.width && px.y < calib.image_size.height;
  };
  const auto update = body_.update(points, tcp, in_view);
  const Eigen::Vector3d camera(calib.left.t_base_cam[0], calib.left.t_base_cam[1], calib.left.t_base_cam[2]);
  frames.push_back(record_frame(phase, points, update, tcp, camera));
  novelty_.observe(points, update.body, tcp, body_);
  last_scene_ = std::move(scene);
  last_body_ = update.body;
  last_index_ = std::move(index);
  if (!ctx_.image_dir.empty()) save_picture(frame.left);
}

FrameRecord EmbodimentRun::record_frame(const std::string& phase, const std::vector<Eigen::Vector3d>& points,
                                        const embodiment::FrameUpdate& update, const Eigen::Isometry3d& tcp,
                                        const Eigen::Vector3d& camera) const {
  const mjData* d = ctx_.data;
  FrameRecord f;
  f.frame = static_cast<int>(frames.size());
  f.phase = phase;
  f.time = d->time;
  f.primitives = static_cast<int>(points.size());
  f.evidence = update.evidence;
  f.body_points = body_.body_points();
  // The unpredictability of what the hand holds: the moving primitives near
  // the body at the fingers' height or below, not the arm above it.
  for (std::size_t k = 0; k < update.near_in_tcp.size(); ++k)
    if (update.near_in_tcp[k].z() > embodiment::kFingerHeightInTcp)
      ++f.moving_near_body, f.predicted += update.near_predicted[k];
  f.unpredictability = f.moving_near_body > 0 ? 1.0 - static_cast<double>(f.predicted) / f.moving_near_body : 0.0;
  if (tool_object >= 0)
    f.tool_height = d->xpos[3 * ctx_.workcell.object_body[tool_object] + 2] - sim::CellLayout::floor_z;
  for (std::size_t i = 0; i < points.size(); ++i) f.body += update.body[i];
  const scoring::ScoredScene scored{ctx_.workcell.object_body, robot_root_, tool, drifting};
  f.truth = scoring::score_body_labels(ctx_.model(), d, camera, points, update.body, tcp, scored);
  return f;
}

// [G] Fig. 4 / deliverable Fig. 7: body primitives black-grey, the world's in their colours.
void EmbodimentRun::save_picture(const cv::Mat& left) {
  std::vector<vision::Primitive2D> drawn;
  for (std::size_t k = 0; k < last_index_.size(); ++k) {
    const auto& p3 = last_scene_.primitives[last_index_[k]];
    if (p3.left_index < 0 || p3.left_index >= static_cast<int>(last_scene_.left.size())) continue;
    vision::Primitive2D p = last_scene_.left[p3.left_index];
    if (last_body_[k]) {
      p.colour_left = vision::Colour(0.05f, 0.05f, 0.05f);
      p.colour_middle = vision::Colour(0.3f, 0.3f, 0.3f);
      p.colour_right = vision::Colour(0.6f, 0.6f, 0.6f);
    }
    drawn.push_back(p);
  }
  char name[64];
  std::snprintf(name, sizeof name, "trial%04d_frame%03d.png", ctx_.index, static_cast<int>(frames.size()) - 1);
  cv::imwrite((ctx_.image_dir / name).string(), vision::draw_primitives(left, drawn));
  images.push_back(std::filesystem::relative(ctx_.image_dir / name, ctx_.run_dir).string());
}

// The object that moves on its own: before every learning frame it is put
// beside the gripper, 8 cm off the TCP at a new random bearing and turn, at
// rest; between frames it falls where physics takes it. It is near the body
// (proximity holds) but its motion has nothing to do with the robot's.
void EmbodimentRun::drift() {
  mjData* d = ctx_.data;
  const mjModel* m = ctx_.model();
  const int body = ctx_.workcell.object_body[drifting];
  const int jnt = m->body_jntadr[body];
  if (jnt < 0) return;
  mj_forward(m, d);
  const Eigen::Isometry3d tcp = tcp_from_joints();
  const double bearing = drift_rng_.uniform(0.0, 2.0 * M_PI);
  const double turn = drift_rng_.uniform(-M_PI, M_PI);
  const Eigen::Vector3d at = tcp * Eigen::Vector3d(0.08 * std::cos(bearing), 0.08 * std::sin(bearing), 0.0);
  const Eigen::Quaterniond q_world(Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()));
  double* q = d->qpos + m->jnt_qposadr[jnt];
  q[0] = at.x(), q[1] = at.y(), q[2] = at.z();
  q[3] = q_world.w(), q[4] = q_world.x(), q[5] = q_world.y(), q[6] = q_world.z();
  double* v = d->qvel + m->jnt_dofadr[jnt];
  for (int k = 0; k < 6; ++k) v[k] = 0;
  mj_forward(m, d);
}

}  // namespace oac::experiments
