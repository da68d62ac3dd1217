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

// Rest-to-rest quintic segments through waypoints (make_trajectory), or one
// smooth motion along a path of waypoints (make_path_trajectory). Either way
// no joint exceeds speed_fraction times its nominal speed, nor the
// acceleration limit.
struct JointTrajectory {
  std::vector<Joints> waypoints;
  std::vector<double> times;  // arrival (or passing) time of each waypoint, times[0] = start
  double start() const { return times.front(); }
  double end() const { return times.back(); }
  JointSample sample(double t) const;

  // make_path_trajectory: a natural cubic spline q(u) through the waypoints,
  // u running through `knots`, travelled with the profile u(t) of
  // `PathProfile`. Empty knots: rest-to-rest segments.
  struct PathProfile {
    double length = 0;        // u at the last waypoint
    double cruise_speed = 0;  // du/dt while cruising
    double ramp_time = 0;     // s of each quintic blend from rest to cruise and back
  };
  std::vector<double> knots;
  std::vector<Joints> curvature;  // d2q/du2 at the knots
  PathProfile profile;
};

struct TrajectoryLimits {
  double speed_fraction = 1.0;          // of the nominal joint speeds
  double max_acceleration = 20.0;       // rad/s^2 on every joint (estimate, docs/models.md)
};

JointTrajectory make_trajectory(const std::vector<Joints>& waypoints, double t_start,
                                const TrajectoryLimits& limits = {});

// One motion along closely spaced waypoints (a straight tool line is a chain
// of IK solutions 5 mm apart) without stopping at each, as a robot
// controller's linear move does: rest at the first and the last waypoint
// only. The path is a natural cubic spline through the waypoints whose
// parameter advances on each segment by the time the segment needs at the
// limits (chord-length parametrisation in time units, so a segment with a
// big wrist turn gets its share of time); it is travelled with a trapezoidal
// speed profile whose corners are quintic blends (no jump in acceleration).
// The joint speed and acceleration limits are checked on the sampled result
// and the whole motion slowed uniformly where the spline needs it.
// `min_segment_seconds` (optional, one per segment): the least time a
// segment may take at cruise, e.g. its TCP length over a TCP speed limit.
JointTrajectory make_path_trajectory(const std::vector<Joints>& waypoints, double t_start,
                                     const TrajectoryLimits& limits = {},
                                     const std::vector<double>& min_segment_seconds = {});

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
// closed jaw on an object squeezes with that force. The law's damping (400 N
// s/m) is the driven jaw's joint damping in mjcf/grippers/pg70.xml, which
// MuJoCo integrates implicitly; `kd` adds explicit damping on top (none).
struct GripperDrive {
  double target_jaw = PG70::max_jaw;    // m per finger, 0 closed .. 0.034 open
  double setpoint = PG70::max_jaw;
  double force_limit = PG70::default_grip_force;  // N, sum over both jaws (Schunk's definition)
  double speed = PG70::jaw_speed;
  double kp = 20000.0;                  // N/m
  double kd = 0.0;                      // N s/m, explicit (see above)
  void command(double jaw) { target_jaw = jaw; }
  // Advances the set-point by one step of dt and writes the drive's ctrl.
  void apply(const mjModel* m, mjData* d, const Rx60Ids& ids, double dt);
};

}  // namespace oac::robot
