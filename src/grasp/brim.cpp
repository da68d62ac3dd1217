#include "grasp/brim.hpp"

#include <algorithm>
#include <cmath>

namespace oac::grasp {

namespace {

Eigen::Vector3d upward(const Eigen::Vector3d& n) {
  const Eigen::Vector3d unit = n.normalized();
  return unit.z() < 0 ? Eigen::Vector3d(-unit) : unit;
}

}  // namespace

Eigen::Vector3d standard_u(const BrimCircle& c, const Eigen::Vector3d& towards) {
  const Eigen::Vector3d n = upward(c.normal);
  Eigen::Vector3d u = towards - c.centre;
  u -= u.dot(n) * n;
  if (u.norm() < 1e-9) u = n.unitOrthogonal();
  return u.normalized();
}

double brim_opening(double radius, const BrimParams& p) {
  return std::clamp(2 * radius, p.min_opening, p.max_opening);
}

GraspHypothesis brim_grasp(const BrimCircle& c, const Eigen::Vector3d& u, double t, const BrimParams& p) {
  const Eigen::Vector3d n = upward(c.normal);
  const Eigen::Vector3d radial = std::cos(t) * u + std::sin(t) * n.cross(u);  // y_G
  GraspHypothesis g;
  Eigen::Matrix3d R;
  R.col(0) = radial;
  R.col(2) = -n;
  R.col(1) = R.col(2).cross(R.col(0));
  g.tcp.linear() = R;
  const Eigen::Vector3d finger_ends = c.radius * radial + c.centre - n * p.depth;  // p of eq. (6)
  g.tcp.translation() = finger_ends + n * p.tcp_to_finger_end;
  g.type = GraspType::closing;
  g.initial_opening = brim_opening(c.radius, p);
  // The fingers end on the wall, a few mm apart: a pinch for R_ft ([A]).
  g.pinch = true;
  g.label = "brim";
  return g;
}

std::vector<GraspHypothesis> brim_grasps(const BrimCircle& c, const Eigen::Vector3d& towards, const BrimParams& p,
                                         double score_base) {
  const Eigen::Vector3d u = standard_u(c, towards);
  const int n = std::max(1, p.samples);
  const double step = 2 * M_PI / n;
  std::vector<GraspHypothesis> out;
  out.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    // 0, +1, -1, +2, -2, ...: the standard t, then ever farther from it.
    const int offset = (k + 1) / 2 * (k % 2 ? 1 : -1);
    out.push_back(brim_grasp(c, u, offset * step, p));
    out.back().score = score_base + (n - k);
  }
  return out;
}

}  // namespace oac::grasp
