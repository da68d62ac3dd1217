#include "robot/controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace oac::robot {

namespace {

// s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 and its derivatives.
void quintic(double tau, double& s, double& ds, double& dds) {
  const double t2 = tau * tau, t3 = t2 * tau;
  s = t3 * (10 - 15 * tau + 6 * t2);
  ds = 30 * t2 * (1 - 2 * tau + t2);
  dds = 60 * tau * (1 - 3 * tau + 2 * t2);
}

constexpr double kQuinticPeakSpeed = 1.875;        // max ds/dtau
constexpr double kQuinticPeakAcceleration = 5.7735026918962573;  // max d2s/dtau2

}  // namespace

JointTrajectory make_trajectory(const std::vector<Joints>& waypoints, double t_start, const TrajectoryLimits& limits) {
  if (waypoints.empty()) throw std::invalid_argument("a trajectory needs at least one waypoint");
  JointTrajectory traj;
  traj.waypoints = waypoints;
  traj.times.push_back(t_start);
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    double duration = 0;
    for (int i = 0; i < 6; ++i) {
      const double delta = std::abs(waypoints[k][i] - waypoints[k - 1][i]);
      const double v = limits.speed_fraction * kNominalSpeed[i];
      duration = std::max(duration, kQuinticPeakSpeed * delta / v);
      duration = std::max(duration, std::sqrt(kQuinticPeakAcceleration * delta / limits.max_acceleration));
    }
    traj.times.push_back(traj.times.back() + std::max(duration, 1e-3));
  }
  return traj;
}

JointSample JointTrajectory::sample(double t) const {
  JointSample out;
  if (t <= times.front() || waypoints.size() == 1) {
    out.q = waypoints.front();
    return out;
  }
  if (t >= times.back()) {
    out.q = waypoints.back();
    return out;
  }
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const std::size_t k = static_cast<std::size_t>(it - times.begin());
  const double T = times[k] - times[k - 1];
  double s, ds, dds;
  quintic((t - times[k - 1]) / T, s, ds, dds);
  for (int i = 0; i < 6; ++i) {
    const double delta = waypoints[k][i] - waypoints[k - 1][i];
    out.q[i] = waypoints[k - 1][i] + s * delta;
    out.qd[i] = ds * delta / T;
    out.qdd[i] = dds * delta / (T * T);
  }
  return out;
}

void apply_arm_control(const mjModel* m, mjData* d, const Rx60Ids& ids, const JointSample& ref, const ArmGains& gains) {
  // M times the desired acceleration, using MuJoCo's sparse product (the arm
  // rows of M; other trees are not coupled to the arm through M).
  thread_local std::vector<mjtNum> acc, force;
  acc.assign(static_cast<std::size_t>(m->nv), 0.0);
  force.assign(static_cast<std::size_t>(m->nv), 0.0);
  for (int i = 0; i < 6; ++i) {
    const int dof = ids.dof[i];
    const double e = ref.q[i] - d->qpos[ids.qpos[i]];
    const double de = ref.qd[i] - d->qvel[dof];
    acc[static_cast<std::size_t>(dof)] = ref.qdd[i] + gains.kp * e + gains.kd * de;
  }
  mj_mulM(m, d, force.data(), acc.data());
  for (int i = 0; i < 6; ++i) {
    const int dof = ids.dof[i];
    const double tau = force[static_cast<std::size_t>(dof)] + d->qfrc_bias[dof] - d->qfrc_passive[dof];
    const int a = ids.actuator[i];
    d->ctrl[a] = std::clamp(tau, m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
  }
}

void GripperDrive::apply(const mjModel* m, mjData* d, const Rx60Ids& ids, double dt) {
  const double step = speed * dt;
  setpoint += std::clamp(target_jaw - setpoint, -step, step);
  const double q = d->qpos[ids.finger_pos_qpos];
  const double qd = d->qvel[ids.finger_pos_dof];
  const double f = std::clamp(kp * (setpoint - q) - kd * qd, -force_limit, force_limit);
  const int a = ids.gripper_actuator;
  d->ctrl[a] = std::clamp(f, m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
}

}  // namespace oac::robot
