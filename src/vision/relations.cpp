#include "vision/relations.hpp"

#include <Eigen/Geometry>

#include <cmath>

#include "core/numeric.hpp"

namespace oac::vision {

namespace {

}  // namespace

cv::Point2d left_normal(double orientation) { return {std::sin(orientation), -std::cos(orientation)}; }

double line_angle(double orientation, const cv::Point2d& v) {
  double a = orientation - std::atan2(v.y, v.x);
  // Undirected lines: reduce to [-pi/2, pi/2].
  a = std::remainder(a, kPi);
  return a;
}

double collinearity(const Primitive2D& a, const Primitive2D& b) {
  cv::Point2d v = b.position - a.position;
  if (std::hypot(v.x, v.y) == 0) v = {std::cos(a.orientation), std::sin(a.orientation)};
  const double alpha_a = line_angle(a.orientation, v);
  const double alpha_b = line_angle(b.orientation, v);
  return 1.0 - std::abs(std::sin((std::abs(alpha_a) + std::abs(alpha_b)) / 2));
}

Colour facing_colour(const Primitive2D& a, const Primitive2D& b) {
  const cv::Point2d n = left_normal(a.orientation);
  const cv::Point2d v = b.position - a.position;
  return n.dot(v) >= 0 ? a.colour_left : a.colour_right;
}

double cocolority(const Primitive2D& a, const Primitive2D& b) {
  const Colour ca = facing_colour(a, b), cb = facing_colour(b, a);
  return 1.0 - cv::norm(ca - cb) / std::sqrt(3.0);
}

double coplanarity(const Primitive3D& a, const Primitive3D& b) {
  const Eigen::Vector3d v = a.position - b.position;
  if (v.norm() == 0) return 1.0;
  const Eigen::Vector3d unit_v = v.normalized();
  const Eigen::Vector3d na = a.orientation.normalized().cross(unit_v);
  const Eigen::Vector3d nb = b.orientation.normalized().cross(unit_v);
  if (na.norm() < kAlongLineSine || nb.norm() < kAlongLineSine) return 1.0;
  const Eigen::Vector3d ua = na.normalized(), ub = nb.normalized();
  const Eigen::Vector3d perpendicular = ua - ua.dot(ub) * ub;
  return 1.0 - perpendicular.norm();
}

}  // namespace oac::vision
