#pragma once
// The robot inside a trial: arm trajectory tracking and the gripper drive run
// every physics step (1 kHz, as the real controller), and the wrist F/T sensor
// is watched for overloads, which become events in the trial record.
#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <vector>

#include "harness/experiment.hpp"
#include "robot/controller.hpp"
#include "robot/ft_sensor.hpp"
#include "robot/rx60.hpp"

namespace oac::experiments {

class RobotSession {
 public:
  RobotSession(harness::TrialContext& ctx, const robot::Joints& start, double jaw = robot::PG70::max_jaw);

  // One physics step with control.
  void step();
  // Keeps the current reference for `seconds`.
  void hold(double seconds);
  // Moves through waypoints (from the current reference) and waits until done.
  void move(const std::vector<robot::Joints>& waypoints, const robot::TrajectoryLimits& limits = {});
  // Starts a move without waiting; step() follows it.
  void start_move(const std::vector<robot::Joints>& waypoints, const robot::TrajectoryLimits& limits = {});
  bool moving() const;

  const robot::Rx60Ids& ids() const { return ids_; }
  robot::GripperDrive& gripper() { return gripper_; }
  const robot::JointTrajectory& trajectory() const { return trajectory_; }
  robot::JointSample reference() const;
  harness::TrialContext& context() { return ctx_; }
  // F/T overload events seen so far (thesis Table 6.1 limits).
  const std::vector<nlohmann::json>& events() const { return events_; }

 private:
  harness::TrialContext& ctx_;
  robot::Rx60Ids ids_;
  robot::GripperDrive gripper_;
  robot::JointTrajectory trajectory_;
  robot::FtLimits ft_limits_;
  std::set<std::string> overloaded_;   // axes in overload now (an event fires on entry)
  std::vector<nlohmann::json> events_;
};

// Saves the current stereo pair (left/right PNG, depth, calibration) into the
// trial's image folder, if it has one; returns the files relative to the run folder.
std::vector<std::string> save_trial_images(harness::TrialContext& ctx, const std::string& label);

}  // namespace oac::experiments
