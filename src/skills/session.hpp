#pragma once
// The robot inside a trial: arm trajectory tracking and the gripper drive run
// every physics step (1 kHz, as the real controller), and the wrist F/T sensor
// is watched for overloads, which become events in the trial record. The
// session needs only the physics it drives (a sim::Stepper): a trial's
// (TrialContext::stepper) or any world's of its own (the arm poking table).
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <set>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "harness/experiment.hpp"
#include "robot/controller.hpp"
#include "robot/ft_sensor.hpp"
#include "robot/rx60.hpp"
#include "sim/stepper.hpp"

namespace oac::skills {

// Active collision detection with the wrist F/T sensor (thesis ch. 6): the
// measured load minus the calibrated dead load's gravity (eqs. 6.1, 6.2),
// against the total force and torque limits (eq. 6.3).
struct FtCollisionDetector {
  robot::DeadLoad dead_load;          // from the ft_calibration procedure
  double limit_force = 15.0;          // N, L_force (thesis §6.3)
  double limit_torque = 0.5;          // N m, L_torque (thesis §6.3)
  robot::FtNoise noise;               // the sensor's noise while monitoring
};

// What the detector saw while it was armed.
struct DetectorTrace {
  double max_force = 0;               // max |F_d| (N)
  double max_torque = 0;              // max |T_d| (N m)
  bool fired = false;
  double fired_at = -1;               // s
  // With stop_at_touch: |F_d| passed the touch force and the arm stopped there.
  bool touched = false;
  double touched_at = -1;             // s
};

class RobotSession {
 public:
  RobotSession(sim::Stepper& physics, const robot::Joints& start, double jaw = robot::PG70::max_jaw);

  // One physics step with control.
  void step();
  // Keeps the current reference for `seconds`.
  void hold(double seconds);
  // Moves through waypoints (from the current reference) and waits until done.
  void move(const std::vector<robot::Joints>& waypoints, const robot::TrajectoryLimits& limits = {});
  // Starts a move without waiting; step() follows it.
  void start_move(const std::vector<robot::Joints>& waypoints, const robot::TrajectoryLimits& limits = {});
  // A move along a path of closely spaced waypoints (the tool line) without
  // stopping at each (robot::make_path_trajectory), the TCP no faster than
  // `max_tcp_speed` (m/s; 0: only the joint limits) along it.
  void start_path(const std::vector<robot::Joints>& path, const robot::TrajectoryLimits& limits, double max_tcp_speed);
  void move_along(const std::vector<robot::Joints>& path, const robot::TrajectoryLimits& limits, double max_tcp_speed);
  bool moving() const;

  const robot::Rx60Ids& ids() const { return ids_; }
  robot::GripperDrive& gripper() { return gripper_; }
  const robot::JointTrajectory& trajectory() const { return trajectory_; }
  robot::JointSample reference() const;
  sim::Stepper& stepper() { return physics_; }
  const sim::Stepper& stepper() const { return physics_; }
  const mjModel* model() const { return physics_.model(); }
  mjData* data() const { return physics_.data(); }
  // F/T overload events seen so far (thesis Table 6.1 limits).
  const std::vector<nlohmann::json>& events() const { return events_; }

  // Arms the collision detector: from now on step() compares every F/T sample
  // with the gravity model and stops the arm (holds its reference) when it
  // fires. `noise` draws the sensor noise.
  void arm_detector(const FtCollisionDetector& detector, Rng* noise);
  void disarm_detector() { detector_armed_ = false; }
  // While the detector is armed, a |F_d| above `force` (N) or a |T_d| above
  // `torque` (N m) stops the arm where it is, as a touch, not a collision;
  // force 0 turns it off.
  void stop_at_touch(double force, double torque = 0) {
    touch_force_ = force;
    touch_torque_ = torque;
  }
  const DetectorTrace& detector_trace() const { return trace_; }
  void reset_detector_trace() { trace_ = {}; }
  // Moves through waypoints with the detector armed; returns false (with the
  // arm stopped where the detector fired) on a collision.
  bool guarded_move(const std::vector<robot::Joints>& waypoints, const robot::TrajectoryLimits& limits = {});
  bool guarded_move_along(const std::vector<robot::Joints>& path, const robot::TrajectoryLimits& limits,
                          double max_tcp_speed);

 private:
  sim::Stepper& physics_;
  robot::Rx60Ids ids_;
  robot::GripperDrive gripper_;
  robot::JointTrajectory trajectory_;
  robot::FtLimits ft_limits_;
  std::set<std::string> overloaded_;   // axes in overload now (an event fires on entry)
  std::vector<nlohmann::json> events_;
  FtCollisionDetector detector_;
  Rng* detector_noise_ = nullptr;
  bool detector_armed_ = false;
  double touch_force_ = 0, touch_torque_ = 0;
  DetectorTrace trace_;

  bool follow_guarded();
};

// A skill of a whole trial (settle_scene, explore, execute_grasp) takes the
// trial and its robot; this throws std::logic_error (a bug) when the robot
// drives other physics than the trial's (ctx.stepper).
void require_robot_of(const harness::TrialContext& ctx, const RobotSession& robot);

// The engine that places a trial's randomised objects: the randomiser's own
// seed when the scenario fixes one (the same layout in every trial), else the
// trial's.
Rng scene_layout_rng(const harness::TrialContext& ctx);

// The three stable orientations of the empty gripper for the dead-load
// calibration (thesis §6.2, Fig. 6.2): tool down, tool horizontal, and tool
// horizontal turned a quarter turn about its own axis, which expose the
// centre of mass in all three axes.
extern const robot::Joints kFtCalibrationOrientations[3];

// The mean of `samples` consecutive F/T readings (1 kHz) with sensor noise.
robot::FtReading average_ft_reading(RobotSession& robot, int samples, Rng& noise, const robot::FtNoise& model = {});

// A body's pose in the world now (d->xpos / d->xmat: kinematics must be current).
Eigen::Isometry3d body_pose(const mjData* d, int body);

// Saves the current stereo pair (left/right PNG, depth, calibration) into the
// trial's image folder, if it has one; returns the files relative to the run folder.
std::vector<std::string> save_trial_images(harness::TrialContext& ctx, const std::string& label);

// Writes one picture as "trial<NNNN>_<label>.png" into the trial's image
// folder and returns it relative to the run folder; empty (and nothing
// written) when the trial keeps no images.
std::string save_trial_picture(const harness::TrialContext& ctx, const std::string& label, const cv::Mat& picture);
// "cycle<NN>_<kind>", the label of an exploration cycle's picture.
std::string cycle_label(int cycle, const std::string& kind);

}  // namespace oac::skills
