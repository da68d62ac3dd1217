#include "skills/session.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "skills/trial_rendering.hpp"
#include "render/calibration.hpp"
#include "render/image_io.hpp"
#include "render/stereo_renderer.hpp"
#include "robot/kinematics.hpp"

namespace oac::skills {

RobotSession::RobotSession(sim::Stepper& physics, const robot::Joints& start, double jaw)
    : physics_(physics), ids_(robot::find_rx60(physics.model())) {
  robot::set_configuration(physics.model(), physics.data(), ids_, start, jaw);
  trajectory_ = robot::make_trajectory({start}, physics.data()->time);
  gripper_.setpoint = jaw;
  gripper_.target_jaw = jaw;
}

robot::JointSample RobotSession::reference() const { return trajectory_.sample(data()->time); }

bool RobotSession::moving() const { return data()->time < trajectory_.end(); }

void RobotSession::step() {
  const mjModel* m = model();
  mjData* d = data();
  robot::apply_arm_control(m, d, ids_, trajectory_.sample(d->time));
  gripper_.apply(m, d, ids_, m->opt.timestep);
  physics_.step();
  const auto reading = robot::read_ft(d, ids_);
  const auto axis = robot::ft_overload(reading, ft_limits_);
  if (axis && !overloaded_.count(*axis)) {
    overloaded_.insert(*axis);
    events_.push_back({{"type", "ft_overload"}, {"axis", *axis}, {"time", d->time},
                       {"force", {reading.force.x(), reading.force.y(), reading.force.z()}},
                       {"torque", {reading.torque.x(), reading.torque.y(), reading.torque.z()}}});
  }
  if (!axis) overloaded_.clear();
  if (detector_armed_ && !trace_.fired) {
    const auto measured = robot::read_ft(d, ids_, detector_noise_, detector_.noise);
    const auto gravity = robot::predict_gravity(detector_.dead_load, robot::sensor_rotation(d, ids_));
    const double f = (measured.force - gravity.force).norm();
    const double t = (measured.torque - gravity.torque).norm();
    trace_.max_force = std::max(trace_.max_force, f);
    trace_.max_torque = std::max(trace_.max_torque, t);
    if (f > detector_.limit_force || t > detector_.limit_torque) {
      trace_.fired = true;
      trace_.fired_at = d->time;
      // Stop: hold the configuration the arm has reached.
      trajectory_ = robot::make_trajectory({robot::arm_qpos(d, ids_)}, d->time);
    } else if (touch_force_ > 0 && !trace_.touched && (f > touch_force_ || (touch_torque_ > 0 && t > touch_torque_))) {
      trace_.touched = true;
      trace_.touched_at = d->time;
      trajectory_ = robot::make_trajectory({robot::arm_qpos(d, ids_)}, d->time);
    }
  }
}

void RobotSession::arm_detector(const FtCollisionDetector& detector, Rng* noise) {
  detector_ = detector;
  detector_noise_ = noise;
  detector_armed_ = true;
}

bool RobotSession::follow_guarded() {
  while (moving()) {
    step();
    if (trace_.fired) return false;
  }
  return true;
}

bool RobotSession::guarded_move(const std::vector<robot::Joints>& waypoints, const robot::TrajectoryLimits& limits) {
  start_move(waypoints, limits);
  return follow_guarded();
}

bool RobotSession::guarded_move_along(const std::vector<robot::Joints>& path, const robot::TrajectoryLimits& limits,
                                      double max_tcp_speed) {
  start_path(path, limits, max_tcp_speed);
  return follow_guarded();
}

void RobotSession::start_path(const std::vector<robot::Joints>& path, const robot::TrajectoryLimits& limits,
                              double max_tcp_speed) {
  std::vector<robot::Joints> points{trajectory_.sample(data()->time).q};
  points.insert(points.end(), path.begin(), path.end());
  std::vector<double> min_seconds;
  if (max_tcp_speed > 0) {
    Eigen::Vector3d previous = robot::fk_tcp(points.front()).translation();
    for (std::size_t k = 1; k < points.size(); ++k) {
      const Eigen::Vector3d p = robot::fk_tcp(points[k]).translation();
      min_seconds.push_back((p - previous).norm() / max_tcp_speed);
      previous = p;
    }
  }
  trajectory_ = robot::make_path_trajectory(points, data()->time, limits, min_seconds);
}

void RobotSession::move_along(const std::vector<robot::Joints>& path, const robot::TrajectoryLimits& limits,
                              double max_tcp_speed) {
  start_path(path, limits, max_tcp_speed);
  while (moving()) step();
}

void RobotSession::hold(double seconds) {
  const int n = static_cast<int>(std::lround(seconds / model()->opt.timestep));
  for (int k = 0; k < n; ++k) step();
}

void RobotSession::start_move(const std::vector<robot::Joints>& waypoints, const robot::TrajectoryLimits& limits) {
  std::vector<robot::Joints> points{trajectory_.sample(data()->time).q};
  points.insert(points.end(), waypoints.begin(), waypoints.end());
  trajectory_ = robot::make_trajectory(points, data()->time, limits);
}

void RobotSession::move(const std::vector<robot::Joints>& waypoints, const robot::TrajectoryLimits& limits) {
  start_move(waypoints, limits);
  while (moving()) step();
}

void require_robot_of(const harness::TrialContext& ctx, const RobotSession& robot) {
  if (&robot.stepper() != &ctx.stepper)
    throw std::logic_error("the robot session drives other physics than trial " + std::to_string(ctx.index) + "'s");
}

Rng scene_layout_rng(const harness::TrialContext& ctx) {
  const auto& r = ctx.workcell.spec.scene.randomiser;
  return r && r->seed ? Rng(*r->seed, "layout") : Rng(ctx.seed, "layout");
}

const robot::Joints kFtCalibrationOrientations[3] = {
    {0.0, 0.0, robot::deg(100), 0.0, robot::deg(80), 0.0},
    {0.0, 0.0, robot::deg(100), 0.0, robot::deg(-10), 0.0},
    {0.0, 0.0, robot::deg(100), 0.0, robot::deg(-10), robot::deg(90)},
};

robot::FtReading average_ft_reading(RobotSession& robot, int samples, Rng& noise, const robot::FtNoise& model) {
  robot::FtReading mean;
  for (int k = 0; k < samples; ++k) {
    robot.step();
    const auto r = robot::read_ft(robot.data(), robot.ids(), &noise, model);
    mean.force += r.force;
    mean.torque += r.torque;
  }
  mean.force /= samples;
  mean.torque /= samples;
  return mean;
}

Eigen::Isometry3d body_pose(const mjData* d, int body) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) T.linear()(i, j) = d->xmat[9 * body + 3 * i + j];
  T.translation() = Eigen::Vector3d(d->xpos + 3 * body);
  return T;
}

std::string save_trial_picture(const harness::TrialContext& ctx, const std::string& label, const cv::Mat& picture) {
  if (ctx.image_dir.empty()) return {};
  char name[96];
  std::snprintf(name, sizeof name, "trial%04d_%s.png", ctx.index, label.c_str());
  cv::imwrite((ctx.image_dir / name).string(), picture);
  return std::filesystem::relative(ctx.image_dir / name, ctx.run_dir).string();
}

std::string cycle_label(int cycle, const std::string& kind) {
  char label[64];
  std::snprintf(label, sizeof label, "cycle%02d_%s", cycle, kind.c_str());
  return label;
}

std::vector<std::string> save_trial_images(harness::TrialContext& ctx, const std::string& label) {
  if (ctx.image_dir.empty()) return {};
  char prefix[64];
  std::snprintf(prefix, sizeof prefix, "trial%04d_%s", ctx.index, label.c_str());
  auto& renderer = trial_renderer(ctx);
  const auto frame = renderer.render(ctx.data);
  render::save_stereo_frame(frame, ctx.image_dir, prefix);
  render::save_calibration(renderer.calibration(ctx.data), ctx.image_dir / "calibration.yaml");
  std::vector<std::string> out;
  for (const char* suffix : {"_left.png", "_right.png", "_left_depth.png", "_right_depth.png"})
    out.push_back(std::filesystem::relative(ctx.image_dir / (std::string(prefix) + suffix), ctx.run_dir).string());
  out.push_back(std::filesystem::relative(ctx.image_dir / "calibration.yaml", ctx.run_dir).string());
  return out;
}

}  // namespace oac::skills
