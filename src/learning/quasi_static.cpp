#include "learning/quasi_static.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace oac::learning {

namespace {

// Closest outline point to p and the unit normal from p towards it (into the object).
std::pair<Vec2, double> closest_point(const std::vector<Vec2>& outline, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  Vec2 at = outline.front();
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Vec2& a = outline[i];
    const Vec2 ab = outline[(i + 1) % outline.size()] - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const double d = (a + t * ab - p).norm();
    if (d < best) { best = d; at = a + t * ab; }
  }
  return {at, best};
}

struct Twist {
  double vx, vy, w;
};

// Object twist about the centre of friction for a pusher displacement u at
// contact point (x, y) (relative to the COF) with inward normal n (Lynch 1992).
Twist pushed_twist(double c2, double x, double y, const Vec2& n, const Vec2& u, double mu) {
  const Vec2 t(-n.y(), n.x());
  auto twist_of_force = [&](const Vec2& f) { return Twist{c2 * f.x(), c2 * f.y(), x * f.y() - y * f.x()}; };
  auto contact_velocity = [&](const Twist& v) { return Vec2(v.vx - v.w * y, v.vy + v.w * x); };
  const Twist tl = twist_of_force(n + mu * t), tr = twist_of_force(n - mu * t);
  const Vec2 vl = contact_velocity(tl), vr = contact_velocity(tr);
  auto cross = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
  // Inside the motion cone spanned by vr and vl: sticking.
  const double span = cross(vr, vl);
  const bool inside = cross(vr, u) * span >= 0 && cross(u, vl) * span >= 0;
  if (inside) {
    const double d = c2 + x * x + y * y;
    const double vx = ((c2 + x * x) * u.x() + x * y * u.y()) / d;
    const double vy = (x * y * u.x() + (c2 + y * y) * u.y()) / d;
    return {vx, vy, (x * vy - y * vx) / c2};
  }
  // Sliding: the edge on u's side, scaled so the normal velocities match.
  auto angle_between = [](const Vec2& a, const Vec2& b) { return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)); };
  const bool left = angle_between(u, vl) < angle_between(u, vr);
  const Twist& e = left ? tl : tr;
  const Vec2 ve = left ? vl : vr;
  const double k = u.dot(n) / ve.dot(n);
  return {k * e.vx, k * e.vy, k * e.w};
}

}  // namespace

Outcome quasi_static_poke(const QuasiStaticSetup& setup, const Poke& poke) {
  const auto& outline = setup.shape->outline;
  double total = 0, cx = 0, cy = 0;
  for (const auto& s : setup.supports) { total += s.normal_force; cx += s.normal_force * s.point.x(); cy += s.normal_force * s.point.y(); }
  if (total <= 0) return {};
  const Vec2 cof(cx / total, cy / total);
  double m = 0;
  for (const auto& s : setup.supports) m += s.normal_force * (s.point - cof).norm();
  const double c = m / total;                 // m_max / f_max: μ cancels
  const double c2 = c * c;

  const BoundaryPoint bp = boundary_point(outline, poke.s);
  const Vec2 d = rotate(bp.inward_normal, poke.angle);  // world frame = object frame at the start
  const double r = setup.finger_radius;
  const Vec2 start = bp.point - bp.inward_normal * r - d * setup.approach;  // as PokingWorld::poke
  Pose2 pose;                                  // object origin (area centroid) in the world
  const int steps = static_cast<int>(std::ceil((setup.approach + setup.push_length) / setup.step));
  for (int i = 1; i <= steps; ++i) {
    const Vec2 finger = start + d * (setup.step * i);
    const Vec2 f_obj = rotate(finger - Vec2(pose.x, pose.y), -pose.theta);
    const auto [cp, dist] = closest_point(outline, f_obj);
    if (dist >= r && !inside(outline, f_obj)) continue;
    Vec2 n = inside(outline, f_obj) ? Vec2(f_obj - cp) : Vec2(cp - f_obj);
    if (n.norm() < 1e-12) n = bp.inward_normal;
    n.normalize();
    // The pusher's motion in the object frame; its normal part is whatever
    // removes the overlap (quasi-static: the object moves just enough).
    const Vec2 u_world = rotate(d * setup.step, -pose.theta);
    const double overlap = inside(outline, f_obj) ? r + dist : r - dist;
    const Vec2 t(-n.y(), n.x());
    const Vec2 u = t * u_world.dot(t) + n * std::max(0.0, overlap);
    const Twist v = pushed_twist(c2, cp.x() - cof.x(), cp.y() - cof.y(), n, u, setup.finger_friction);
    // The origin's displacement from the COF's: v_o = v_cof + ω × (0 - r_cof).
    const Vec2 v_origin(v.vx + v.w * cof.y(), v.vy - v.w * cof.x());
    const Vec2 dw = rotate(v_origin, pose.theta);
    pose.x += dw.x();
    pose.y += dw.y();
    pose.theta += v.w;
  }
  return relative_motion(Pose2{}, pose);
}

}  // namespace oac::learning
