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

// The path parameter u(t) of a path trajectory and its derivatives. The
// blends from rest to cruise and back are the quintic's speed curve: speed
// V s(tau), tau = t / ramp, covering V ramp (2.5 tau^4 - 3 tau^5 + tau^6).
struct ProfileSample { double u = 0, du = 0, ddu = 0; };

double profile_duration(const JointTrajectory::PathProfile& p) { return p.length / p.cruise_speed + p.ramp_time; }

ProfileSample profile_at(const JointTrajectory::PathProfile& p, double t) {
  const double V = p.cruise_speed, Ta = p.ramp_time, T = profile_duration(p);
  if (t <= 0) return {};
  if (t >= T) return {p.length, 0, 0};
  auto ramp = [&](double tau, double& dist, double& speed, double& acc) {
    double s, ds, dds;
    quintic(tau, s, ds, dds);
    (void)dds;
    const double t4 = tau * tau * tau * tau;
    dist = V * Ta * t4 * (2.5 - 3 * tau + tau * tau);
    speed = V * s;
    acc = V / Ta * ds;
  };
  ProfileSample out;
  if (t < Ta) {
    ramp(t / Ta, out.u, out.du, out.ddu);
  } else if (t > T - Ta) {
    ramp((T - t) / Ta, out.u, out.du, out.ddu);
    out.u = p.length - out.u;
    out.ddu = -out.ddu;
  } else {
    out = {V * Ta / 2 + V * (t - Ta), V, 0};
  }
  return out;
}

// The natural cubic spline q(u) of a path trajectory on segment k.
void spline_at(const JointTrajectory& tr, double u, Joints& q, Joints& dq, Joints& ddq) {
  const auto& knots = tr.knots;
  const std::size_t last = knots.size() - 2;
  std::size_t k = static_cast<std::size_t>(std::upper_bound(knots.begin(), knots.end(), u) - knots.begin());
  k = std::min(k == 0 ? 0 : k - 1, last);
  const double h = knots[k + 1] - knots[k];
  const double a = knots[k + 1] - u, b = u - knots[k];
  for (int i = 0; i < 6; ++i) {
    const double m0 = tr.curvature[k][i], m1 = tr.curvature[k + 1][i];
    const double c0 = tr.waypoints[k][i] / h - m0 * h / 6, c1 = tr.waypoints[k + 1][i] / h - m1 * h / 6;
    q[i] = (m0 * a * a * a + m1 * b * b * b) / (6 * h) + c0 * a + c1 * b;
    dq[i] = (m1 * b * b - m0 * a * a) / (2 * h) - c0 + c1;
    ddq[i] = (m0 * a + m1 * b) / h;
  }
}

JointSample path_sample(const JointTrajectory& tr, double t) {
  const ProfileSample p = profile_at(tr.profile, t - tr.times.front());
  Joints dq_du, ddq_du;
  JointSample out;
  spline_at(tr, p.u, out.q, dq_du, ddq_du);
  for (int i = 0; i < 6; ++i) {
    out.qd[i] = dq_du[i] * p.du;
    out.qdd[i] = ddq_du[i] * p.du * p.du + dq_du[i] * p.ddu;
  }
  return out;
}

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

JointTrajectory make_path_trajectory(const std::vector<Joints>& waypoints, double t_start,
                                     const TrajectoryLimits& limits, const std::vector<double>& min_segment_seconds) {
  if (waypoints.empty()) throw std::invalid_argument("a trajectory needs at least one waypoint");
  if (!min_segment_seconds.empty() && min_segment_seconds.size() + 1 != waypoints.size())
    throw std::invalid_argument("make_path_trajectory: one minimum duration per segment");
  // Drop repeated waypoints (a move that starts where the reference already
  // is): a zero-length segment has no spline.
  std::vector<Joints> points{waypoints.front()};
  std::vector<double> knots{0.0};
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    double du = min_segment_seconds.empty() ? 0.0 : min_segment_seconds[k - 1];
    for (int i = 0; i < 6; ++i)
      du = std::max(du, std::abs(waypoints[k][i] - points.back()[i]) / (limits.speed_fraction * kNominalSpeed[i]));
    if (du < 1e-9) continue;
    points.push_back(waypoints[k]);
    knots.push_back(knots.back() + du);
  }
  if (points.size() < 2) return make_trajectory({points.front()}, t_start, limits);

  JointTrajectory traj;
  traj.waypoints = points;
  traj.knots = knots;
  // Natural cubic spline (zero curvature at the ends), one tridiagonal
  // system per joint solved by the Thomas algorithm.
  const std::size_t n = points.size();
  traj.curvature.assign(n, Joints{});
  if (n > 2) {
    std::vector<double> diag(n), rhs(n), upper(n);
    for (int i = 0; i < 6; ++i) {
      for (std::size_t k = 1; k + 1 < n; ++k) {
        const double h0 = knots[k] - knots[k - 1], h1 = knots[k + 1] - knots[k];
        diag[k] = 2 * (h0 + h1);
        upper[k] = h1;
        rhs[k] = 6 * ((points[k + 1][i] - points[k][i]) / h1 - (points[k][i] - points[k - 1][i]) / h0);
        if (k > 1) {
          const double w = h0 / diag[k - 1];
          diag[k] -= w * upper[k - 1];
          rhs[k] -= w * rhs[k - 1];
        }
      }
      for (std::size_t k = n - 2; k >= 1; --k) {
        const double next = k + 2 < n ? traj.curvature[k + 1][i] : 0.0;
        traj.curvature[k][i] = (rhs[k] - upper[k] * next) / diag[k];
      }
    }
  }

  // The profile: cruise at du/dt = 1 (each segment at its own limit), blends
  // no harder than the acceleration limit allows for the steepest segment.
  double steepest = 0;
  for (std::size_t k = 1; k < n; ++k)
    for (int i = 0; i < 6; ++i)
      steepest = std::max(steepest, std::abs(points[k][i] - points[k - 1][i]) / (knots[k] - knots[k - 1]));
  const double accel_u = limits.max_acceleration / std::max(steepest, 1e-12);
  JointTrajectory::PathProfile& profile = traj.profile;
  profile.length = knots.back();
  profile.cruise_speed = 1.0;
  profile.ramp_time = kQuinticPeakSpeed / accel_u;
  if (profile.length < profile.cruise_speed * profile.ramp_time) {
    // Too short to reach cruise: two blends and no cruise.
    profile.cruise_speed = std::sqrt(profile.length * accel_u / kQuinticPeakSpeed);
    profile.ramp_time = kQuinticPeakSpeed * profile.cruise_speed / accel_u;
  }
  traj.times = {t_start, t_start + profile_duration(profile)};

  // The spline bends between knots and adds q'' u'^2 to the acceleration:
  // check the limits on the sampled motion and slow it all down uniformly
  // (time scaled by lambda: speeds / lambda, accelerations / lambda^2).
  const int samples = static_cast<int>(64 * n);
  double worst_speed = 0, worst_acceleration = 0;
  for (int j = 0; j <= samples; ++j) {
    const auto s = path_sample(traj, t_start + (traj.times[1] - t_start) * j / samples);
    for (int i = 0; i < 6; ++i) {
      worst_speed = std::max(worst_speed, std::abs(s.qd[i]) / (limits.speed_fraction * kNominalSpeed[i]));
      worst_acceleration = std::max(worst_acceleration, std::abs(s.qdd[i]) / limits.max_acceleration);
    }
  }
  const double lambda = std::max({1.0, worst_speed, std::sqrt(worst_acceleration)});
  profile.cruise_speed /= lambda;
  profile.ramp_time *= lambda;
  const double duration = profile_duration(profile);

  // Passing time of every waypoint (u(t) is monotonic): bisection.
  traj.times.assign(n, t_start);
  for (std::size_t k = 1; k < n; ++k) {
    double lo = 0, hi = duration;
    for (int it = 0; it < 60; ++it) {
      const double mid = (lo + hi) / 2;
      (profile_at(profile, mid).u < knots[k] ? lo : hi) = mid;
    }
    traj.times[k] = t_start + hi;
  }
  traj.times.back() = t_start + duration;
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
  if (!knots.empty()) return path_sample(*this, t);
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
  if (!ids.has_gripper()) return;  // a tool without jaws
  const double step = speed * dt;
  setpoint += std::clamp(target_jaw - setpoint, -step, step);
  const double q = d->qpos[ids.finger_pos_qpos];
  const double qd = d->qvel[ids.finger_pos_dof];
  const double f = std::clamp(kp * (setpoint - q) - kd * qd, -force_limit, force_limit);
  const int a = ids.gripper_actuator;
  d->ctrl[a] = std::clamp(f, m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
}

}  // namespace oac::robot
