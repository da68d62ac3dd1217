#pragma once
// Joint-trajectory tracking for the arm and the force-limited position drive of
// the gripper. The real RX60 controller tracks to +-0.02 mm; a computed-torque
// law on MuJoCo's own mass matrix gives the simulated arm that stiffness.
#include <mujoco/mujoco.h>

#include <vector>

#include "robot/rx60.hpp"

namespace oac::robot {

struct JointSample {
  Joints q{}, qd{}, qdd{};
};

// Rest-to-rest quintic segments through waypoints. Each segment lasts long
// enough that no joint exceeds speed_fraction times its nominal speed, nor the
// acceleration limit.
struct JointTrajectory {
  std::vector<Joints> waypoints;
  std::vector<double> times;  // arrival time of each waypoint, times[0] = start
  double start() const { return times.front(); }
  double end() const { return times.back(); }
  JointSample sample(double t) const;
};

struct TrajectoryLimits {
  double speed_fraction = 1.0;          // of the nominal joint speeds
  double max_acceleration = 20.0;       // rad/s^2 on every joint (estimate, docs/models.md)
};

JointTrajectory make_trajectory(const std::vector<Joints>& waypoints, double t_start,
                                const TrajectoryLimits& limits = {});

struct ArmGains {
  double kp = 900.0;   // 1/s^2: 30 rad/s closed-loop bandwidth
  double kd = 60.0;    // 1/s: critically damped
};

// Computed torque: tau = M (qdd_ref + kp e + kd de) + bias - passive, from the
// mass matrix and bias forces of the last step. Writes the arm actuators' ctrl.
void apply_arm_control(const mjModel* m, mjData* d, const Rx60Ids& ids, const JointSample& ref,
                       const ArmGains& gains = {});

// The PG70 drive: the jaw set-point moves toward the target at the jaw speed;
// a PD law on the set-point whose force saturates at the grip-force limit, so a
// closed jaw on an object squeezes with that force.
struct GripperDrive {
  double target_jaw = PG70::max_jaw;    // m per finger, 0 closed .. 0.034 open
  double setpoint = PG70::max_jaw;
  double force_limit = PG70::default_grip_force;  // N, sum over both jaws (Schunk's definition)
  double speed = PG70::jaw_speed;
  double kp = 20000.0;                  // N/m
  double kd = 400.0;                    // N s/m
  void command(double jaw) { target_jaw = jaw; }
  // Advances the set-point by one step of dt and writes the drive's ctrl.
  void apply(const mjModel* m, mjData* d, const Rx60Ids& ids, double dt);
};

}  // namespace oac::robot
