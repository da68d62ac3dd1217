#include "robot/kinematics.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/numeric.hpp"

namespace oac::robot {

namespace {

constexpr double kHalfPi = kPi / 2;

// The closed form below is written for this shape of the DH table: a
// PUMA-type arm (J2 and J3 parallel, J1 perpendicular to them) with the
// shoulder offset d2 along the J2 axis and a spherical wrist. If the table
// changes shape, these fail rather than the IK silently going wrong.
static_assert(kRx60Dh[0].alpha == 0.0 && kRx60Dh[0].a == 0.0 && kRx60Dh[0].d == 0.0 && kRx60Dh[0].offset == 0.0);
static_assert(kRx60Dh[1].alpha == deg(-90) && kRx60Dh[1].a == 0.0 && kRx60Dh[1].offset == deg(-90));
static_assert(kRx60Dh[2].alpha == 0.0 && kRx60Dh[2].d == 0.0 && kRx60Dh[2].offset == deg(-90));
static_assert(kRx60Dh[3].alpha == deg(-90) && kRx60Dh[3].a == 0.0 && kRx60Dh[3].offset == 0.0);
// Spherical wrist: no link length or offset between J4, J5 and J6.
static_assert(kRx60Dh[4].alpha == deg(90) && kRx60Dh[4].a == 0.0 && kRx60Dh[4].d == 0.0 && kRx60Dh[4].offset == 0.0);
static_assert(kRx60Dh[5].alpha == deg(-90) && kRx60Dh[5].a == 0.0 && kRx60Dh[5].d == 0.0 && kRx60Dh[5].offset == deg(180));

constexpr double kShoulderOffset = kRx60Dh[1].d;  // d2 = 49 mm, along the J2 axis
constexpr double kUpperArm = kRx60Dh[2].a;        // a2 = 290 mm, J2 to J3
constexpr double kForearm = kRx60Dh[3].d;         // d4 = 310 mm, J3 to the wrist centre

// Poses this far outside the reachable set (in the squared lengths the
// solution works with) still count as on its boundary: they come from
// rounding, and the solution found misses them by ~1e-11 m.
constexpr double kBoundaryTolerance = 1e-12;  // m^2
constexpr double kElbowTolerance = 1e-10;     // on sin(theta3)
// Below this |sin q5| only q4 + q6 is meaningful; fixing q4 then turns the
// flange by at most 2 |q5| rad, i.e. < 2e-12 rad. Above it the separate q4
// is still exact enough because q6 takes up its error (see below).
constexpr double kWristSingularity = 1e-12;
// Joint angles recovered at a limit may land 1e-15 rad outside it.
constexpr double kLimitTolerance = 1e-12;

struct DhTrig {
  double cos_alpha, sin_alpha;
};

const std::array<DhTrig, 6>& dh_trig() {
  static const std::array<DhTrig, 6> trig = [] {
    std::array<DhTrig, 6> t{};
    for (std::size_t i = 0; i < 6; ++i) {
      // The alphas are multiples of 90 deg: round so that exact zeros stay exact.
      t[i].cos_alpha = std::round(std::cos(kRx60Dh[i].alpha));
      t[i].sin_alpha = std::round(std::sin(kRx60Dh[i].alpha));
    }
    return t;
  }();
  return trig;
}

// Walks the DH chain, calling visit(i, R, p) with frame i's pose in the base frame.
template <typename Visit>
void walk_chain(const Joints& q, Eigen::Matrix3d& R, Eigen::Vector3d& p, Visit&& visit) {
  const auto& trig = dh_trig();
  R.setIdentity();
  p = Eigen::Vector3d(0, 0, kBaseToJ2);
  for (std::size_t i = 0; i < 6; ++i) {
    const DhRow& row = kRx60Dh[i];
    const double ca = trig[i].cos_alpha, sa = trig[i].sin_alpha;
    const double th = q[i] + row.offset;
    const double ct = std::cos(th), st = std::sin(th);
    // Craig: RotX(alpha) TransX(a) RotZ(theta) TransZ(d).
    Eigen::Matrix3d step;
    step << ct, -st, 0, st * ca, ct * ca, -sa, st * sa, ct * sa, ca;
    p += R * Eigen::Vector3d(row.a, -sa * row.d, ca * row.d);
    R = R * step;
    visit(i, R, p);
  }
}

// pose * RotZ(pi), exactly: the X and Y axes reversed.
Eigen::Isometry3d turned_about_z(const Eigen::Isometry3d& pose) {
  Eigen::Isometry3d turned = pose;
  turned.linear().col(0) = -pose.linear().col(0);
  turned.linear().col(1) = -pose.linear().col(1);
  return turned;
}

// Wrist-centre coordinate X along the arm's facing direction x1 (the plane
// coordinate whose sign is the shoulder branch), from q2 and q3.
struct ArmPlane {
  double x_forward;  // X: wrist centre along x1
  double cos_theta3;
};
ArmPlane arm_plane(const Joints& q) {
  const double th2 = q[1] - kHalfPi, th3 = q[2] - kHalfPi;
  const double x2 = kUpperArm - kForearm * std::sin(th3), y2 = kForearm * std::cos(th3);
  return {std::cos(th2) * x2 - std::sin(th2) * y2, std::cos(th3)};
}

// Clamps a joint vector that is inside the limits up to rounding; false if it is not.
bool accept_into_limits(double& value, std::size_t joint) {
  if (value < kJointMin[joint] - kLimitTolerance || value > kJointMax[joint] + kLimitTolerance) return false;
  value = std::clamp(value, kJointMin[joint], kJointMax[joint]);
  return true;
}

Eigen::Vector3d rotation_error(const Eigen::Matrix3d& target, const Eigen::Matrix3d& current) {
  const Eigen::AngleAxisd aa(target * current.transpose());
  return aa.angle() * aa.axis();
}

}  // namespace

double wrap_angle(double a) {
  // The IK's angles are within a turn or two of the range: a shift is
  // cheaper than remainder() and exact for them.
  if (a > -kPi && a <= kPi) return a;
  if (a > kPi && a <= 3 * kPi) return a - 2 * kPi;
  if (a > -3 * kPi && a <= -kPi) return a + 2 * kPi;
  a = std::remainder(a, 2 * kPi);  // [-pi, pi]
  return a <= -kPi ? a + 2 * kPi : a;
}

Eigen::Isometry3d fk_flange(const Joints& q) {
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  walk_chain(q, R, p, [](std::size_t, const Eigen::Matrix3d&, const Eigen::Vector3d&) {});
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = p + kJ5ToFlange * R.col(2);
  return T;
}

Eigen::Isometry3d default_tool() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, 0.070 + 0.135);  // F/T sensor with adapter + PG70 to its TCP
  return T;
}

Eigen::Isometry3d poking_finger_tool() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, 0.070 + 0.100);  // F/T sensor with adapter + the finger to its tip
  return T;
}

Eigen::Isometry3d fk_tcp(const Joints& q, const Eigen::Isometry3d& flange_to_tcp) { return fk_flange(q) * flange_to_tcp; }

Eigen::Matrix<double, 6, 6> jacobian_flange(const Joints& q) {
  std::array<Eigen::Vector3d, 6> axis, origin;
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  walk_chain(q, R, p, [&](std::size_t i, const Eigen::Matrix3d& Ri, const Eigen::Vector3d& pi) {
    axis[i] = Ri.col(2);
    origin[i] = pi;
  });
  const Eigen::Vector3d flange = p + kJ5ToFlange * R.col(2);
  Eigen::Matrix<double, 6, 6> J;
  for (std::size_t i = 0; i < 6; ++i) {
    J.block<3, 1>(0, static_cast<Eigen::Index>(i)) = axis[i].cross(flange - origin[i]);
    J.block<3, 1>(3, static_cast<Eigen::Index>(i)) = axis[i];
  }
  return J;
}

Branch branch_of(const Joints& q) {
  const ArmPlane plane = arm_plane(q);
  Branch b;
  b.shoulder = plane.x_forward >= 0 ? Shoulder::front : Shoulder::back;
  b.elbow = elbow_up(q) ? Elbow::up : Elbow::down;
  b.wrist = q[4] >= 0 ? Wrist::positive : Wrist::negative;
  return b;
}

bool elbow_up(const Joints& q) {
  // In the arm's plane (X forward along x1, Z up) the cross product of
  // shoulder->wrist and shoulder->elbow is a2 d4 cos(theta3); mirroring the
  // plane for a back shoulder puts the wrist centre in front again.
  const ArmPlane plane = arm_plane(q);
  const double side = plane.x_forward >= 0 ? 1.0 : -1.0;
  return side * plane.cos_theta3 >= 0;
}

bool within_limits(const Joints& q, double tolerance) {
  for (std::size_t i = 0; i < 6; ++i)
    if (q[i] < kJointMin[i] - tolerance || q[i] > kJointMax[i] + tolerance) return false;
  return true;
}

namespace {

// The closed form, emitting each solution with its labels.
template <typename Emit>
void solve_flange(const Eigen::Isometry3d& flange_pose, double singular_q4, Emit&& emit) {
  if (!flange_pose.matrix().allFinite()) return;
  const Eigen::Matrix3d& R = flange_pose.linear();
  // Wrist centre in DH frame 0 (J2 height).
  Eigen::Vector3d w = flange_pose.translation() - kJ5ToFlange * R.col(2);
  w.z() -= kBaseToJ2;

  // Shoulder: the arm's plane is offset d2 from the J1 axis, so the wrist
  // centre is at X = +-sqrt(r^2 - d2^2) along the facing direction x1. It can
  // never come closer to the J1 axis than d2; X = 0 is the shoulder
  // singularity, where the front and back branches meet.
  const double radial_sq = w.x() * w.x() + w.y() * w.y();
  double forward_sq = radial_sq - kShoulderOffset * kShoulderOffset;
  if (forward_sq < -kBoundaryTolerance) return;
  forward_sq = std::max(forward_sq, 0.0);
  const double forward = std::sqrt(forward_sq);
  const double azimuth = std::atan2(w.y(), w.x());
  const double height = w.z();

  // Elbow: the distance J2 -> wrist centre fixes sin(theta3).
  double s3 = (kUpperArm * kUpperArm + kForearm * kForearm - forward_sq - height * height) / (2 * kUpperArm * kForearm);
  if (std::abs(s3) > 1 + kElbowTolerance) return;
  s3 = std::clamp(s3, -1.0, 1.0);
  const double c3_abs = std::sqrt(1 - s3 * s3);  // 0: arm stretched (or folded), the elbow branches meet
  const double x2 = kUpperArm - kForearm * s3;

  for (const Shoulder shoulder : {Shoulder::front, Shoulder::back}) {
    const double side = shoulder == Shoulder::front ? 1.0 : -1.0;
    if (shoulder == Shoulder::back && forward == 0) break;
    const double X = side * forward;
    const double th1 = azimuth - std::atan2(kShoulderOffset, X);
    double q1 = wrap_angle(th1);
    if (!accept_into_limits(q1, 0)) continue;
    const double c1 = std::cos(th1), s1 = std::sin(th1);

    for (const Elbow elbow : {Elbow::up, Elbow::down}) {
      if (elbow == Elbow::down && c3_abs == 0) break;
      const double c3 = (elbow == Elbow::up ? side : -side) * c3_abs;
      const double th3 = std::atan2(s3, c3);
      const double y2 = kForearm * c3;
      // (X, -Z) is (x2, y2) turned by theta2.
      const double th2 = std::atan2(-height, X) - std::atan2(y2, x2);
      double q2 = wrap_angle(th2 + kHalfPi);
      double q3 = wrap_angle(th3 + kHalfPi);
      if (!accept_into_limits(q2, 1) || !accept_into_limits(q3, 2)) continue;

      // R03 = RotZ(th1) RotX(-90) RotZ(th2 + th3).
      const double c23 = std::cos(th2 + th3), s23 = std::sin(th2 + th3);
      Eigen::Matrix3d R03;
      R03 << c1 * c23, -c1 * s23, -s1, s1 * c23, -s1 * s23, c1, -s23, -c23, 0;
      // R36 = RotY(th4) RotZ(th5) RotY(th6) RotX(-90) in DH frame 3, so
      // M = R36 RotX(90) is a Y-Z-Y Euler rotation.
      Eigen::Matrix3d flange_x90;
      flange_x90.col(0) = R.col(0);
      flange_x90.col(1) = R.col(2);
      flange_x90.col(2) = -R.col(1);
      const Eigen::Matrix3d M = R03.transpose() * flange_x90;

      // th4 + th6 from the well-conditioned entries (1 + cos th5 >= 0.49 in
      // the q5 range); th4 alone from the entries scaled by sin th5; th6 as
      // the difference, so that the error of th4 near the singularity moves
      // th6 the opposite way and the flange stays put.
      const double wrist_sum = std::atan2(M(0, 2) - M(2, 0), M(0, 0) + M(2, 2));
      const double s5_abs = 0.5 * (std::sqrt(M(0, 1) * M(0, 1) + M(2, 1) * M(2, 1)) +
                                   std::sqrt(M(1, 0) * M(1, 0) + M(1, 2) * M(1, 2)));
      const double c5 = M(1, 1);
      const bool singular = s5_abs < kWristSingularity;

      for (const Wrist wrist : {Wrist::positive, Wrist::negative}) {
        if (wrist == Wrist::negative && singular) break;
        const double sign = wrist == Wrist::positive ? 1.0 : -1.0;
        Joints q{q1, q2, q3, 0, std::atan2(sign * s5_abs, c5), 0};
        if (!accept_into_limits(q[4], 4)) continue;
        const double th4 = singular ? singular_q4 : std::atan2(sign * M(2, 1), -sign * M(0, 1));
        q[3] = singular ? singular_q4 : wrap_angle(th4);
        q[5] = wrap_angle(wrist_sum - th4 - kPi);
        if (singular && !accept_into_limits(q[3], 3)) continue;
        emit(q, Branch{shoulder, elbow, wrist});
      }
    }
  }
}

}  // namespace

std::vector<Joints> ik_flange(const Eigen::Isometry3d& flange_pose, double singular_q4) {
  std::vector<Joints> out;
  out.reserve(8);
  solve_flange(flange_pose, singular_q4, [&](const Joints& q, const Branch&) { out.push_back(q); });
  return out;
}

std::vector<Joints> ik_tcp(const Eigen::Isometry3d& tcp_pose, const Eigen::Isometry3d& flange_to_tcp, double singular_q4) {
  return ik_flange(tcp_pose * flange_to_tcp.inverse(), singular_q4);
}

std::vector<IkSolution> ik_tcp_symmetric_labelled(const Eigen::Isometry3d& tcp_pose, const Eigen::Isometry3d& flange_to_tcp,
                                                  double singular_q4) {
  std::vector<IkSolution> out;
  out.reserve(16);
  const Eigen::Isometry3d tcp_to_flange = flange_to_tcp.inverse();
  const Eigen::Isometry3d turned_pose = turned_about_z(tcp_pose);
  for (const bool turned : {false, true}) {
    const Eigen::Isometry3d& pose = turned ? turned_pose : tcp_pose;
    solve_flange(pose * tcp_to_flange, singular_q4,
                 [&](const Joints& q, const Branch& b) { out.push_back(IkSolution{q, b, turned}); });
  }
  return out;
}

std::vector<Joints> ik_tcp_symmetric(const Eigen::Isometry3d& tcp_pose, const Eigen::Isometry3d& flange_to_tcp,
                                     double singular_q4) {
  std::vector<Joints> out;
  out.reserve(16);
  const Eigen::Isometry3d tcp_to_flange = flange_to_tcp.inverse();
  const Eigen::Isometry3d turned_pose = turned_about_z(tcp_pose);
  for (const Eigen::Isometry3d* pose : {&tcp_pose, &turned_pose})
    solve_flange(*pose * tcp_to_flange, singular_q4, [&](const Joints& q, const Branch&) { out.push_back(q); });
  return out;
}

std::vector<Joints> turn_equivalents(const Joints& q) {
  std::vector<Joints> out{q};
  for (const double shift4 : {0.0, 2 * kPi, -2 * kPi})
    for (const double shift6 : {0.0, 2 * kPi, -2 * kPi}) {
      if (shift4 == 0 && shift6 == 0) continue;
      Joints v = q;
      v[3] += shift4;
      v[5] += shift6;
      if (within_limits(v)) out.push_back(v);
    }
  return out;
}

std::vector<Joints> with_turn_equivalents(const std::vector<Joints>& solutions) {
  std::vector<Joints> out;
  out.reserve(solutions.size() * 4);
  for (const auto& q : solutions)
    for (const auto& v : turn_equivalents(q)) out.push_back(v);
  return out;
}

std::optional<Joints> ik_numeric(const Eigen::Isometry3d& flange_pose, const Joints& seed, int max_iterations) {
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  const auto pose_error = [&](const Joints& q) {
    const Eigen::Isometry3d T = fk_flange(q);
    Vector6d e;
    e.head<3>() = flange_pose.translation() - T.translation();
    e.tail<3>() = rotation_error(flange_pose.linear(), T.linear());
    return e;
  };
  Joints q = seed;
  Vector6d e = pose_error(q);
  double damping = 1e-3;
  for (int it = 0; it < max_iterations; ++it) {
    if (e.head<3>().norm() < 1e-12 && e.tail<3>().norm() < 1e-12) {
      for (auto& a : q) a = wrap_angle(a);
      return q;
    }
    const Eigen::Matrix<double, 6, 6> J = jacobian_flange(q);
    const Eigen::Matrix<double, 6, 6> JtJ = J.transpose() * J;
    const Vector6d g = J.transpose() * e;
    // Levenberg-Marquardt: grow the damping until a step lowers the error.
    bool improved = false;
    for (int tries = 0; tries < 30 && !improved; ++tries) {
      Eigen::Matrix<double, 6, 6> A = JtJ;
      A.diagonal().array() += damping;
      const Vector6d dq = A.ldlt().solve(g);
      Joints next = q;
      for (std::size_t i = 0; i < 6; ++i) next[i] += dq[static_cast<Eigen::Index>(i)];
      const Vector6d e_next = pose_error(next);
      if (e_next.squaredNorm() < e.squaredNorm()) {
        q = next;
        e = e_next;
        damping = std::max(damping / 3, 1e-15);
        improved = true;
      } else {
        damping *= 4;
      }
    }
    if (!improved) break;
  }
  if (e.head<3>().norm() < 1e-12 && e.tail<3>().norm() < 1e-12) {
    for (auto& a : q) a = wrap_angle(a);
    return q;
  }
  return std::nullopt;
}

double joint_distance(const Joints& a, const Joints& b) {
  double sum = 0;
  for (std::size_t i = 0; i < 6; ++i) {
    const double t = (a[i] - b[i]) / kNominalSpeed[i];
    sum += t * t;
  }
  return std::sqrt(sum);
}

std::optional<Joints> choose_closest(const std::vector<Joints>& candidates, const Joints& reference) {
  std::optional<Joints> best;
  double best_distance = 0;
  bool best_up = false;
  for (const auto& q : candidates) {
    const double d = joint_distance(q, reference);
    const bool up = elbow_up(q);
    const bool clearly_closer = !best || d < best_distance - 1e-12;
    const bool tie_won = best && std::abs(d - best_distance) <= 1e-12 && up && !best_up;
    if (clearly_closer || tie_won) {
      best = q;
      best_distance = d;
      best_up = up;
    }
  }
  return best;
}

}  // namespace oac::robot
