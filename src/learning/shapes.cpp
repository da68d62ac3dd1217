#include "learning/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace oac::learning {

namespace {

Vec2 area_centroid(const std::vector<Vec2>& poly) {
  double a = 0;
  Vec2 c(0, 0);
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % poly.size()];
    const double cross = p.x() * q.y() - q.x() * p.y();
    a += cross;
    c += (p + q) * cross;
  }
  return c / (3.0 * a);
}

Shape centred(std::string name, std::vector<Vec2> outline, std::vector<std::vector<Vec2>> pieces, Vec2 marker) {
  const Vec2 c = area_centroid(outline);
  for (auto& p : outline) p -= c;
  for (auto& piece : pieces)
    for (auto& p : piece) p -= c;
  return {std::move(name), std::move(outline), std::move(pieces), marker - c};
}

std::vector<Vec2> box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

}  // namespace

const std::vector<std::string>& shape_names() {
  static const std::vector<std::string> names{"square", "rectangle", "triangle", "l_shape", "pentagon"};
  return names;
}

Shape make_shape(const std::string& name) {
  // Markers sit well inside the top face, away from the centroid, so that the
  // image gives the orientation of symmetric shapes too.
  if (name == "square") {
    auto o = box(-0.04, -0.04, 0.04, 0.04);
    return centred(name, o, {o}, {0.022, 0.012});
  }
  if (name == "rectangle") {
    auto o = box(-0.05, -0.03, 0.05, 0.03);
    return centred(name, o, {o}, {0.028, 0.010});
  }
  if (name == "triangle") {
    std::vector<Vec2> o{{-0.05, 0.0}, {0.05, 0.0}, {0.0, 0.09}};
    return centred(name, o, {o}, {0.012, 0.022});
  }
  if (name == "l_shape") {
    std::vector<Vec2> o{{0, 0}, {0.10, 0}, {0.10, 0.04}, {0.04, 0.04}, {0.04, 0.10}, {0, 0.10}};
    return centred(name, o, {box(0, 0, 0.10, 0.04), box(0, 0.04, 0.04, 0.10)}, {0.075, 0.02});
  }
  if (name == "pentagon") {
    std::vector<Vec2> o{{0, 0}, {0.09, 0.005}, {0.11, 0.06}, {0.045, 0.10}, {-0.015, 0.055}};
    return centred(name, o, {o}, {0.07, 0.03});
  }
  throw std::invalid_argument("unknown poking shape '" + name + "'");
}

Vec2 rotate(const Vec2& v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

double perimeter(const std::vector<Vec2>& outline) {
  double l = 0;
  for (std::size_t i = 0; i < outline.size(); ++i) l += (outline[(i + 1) % outline.size()] - outline[i]).norm();
  return l;
}

double area(const std::vector<Vec2>& outline) {
  double a = 0;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Vec2& p = outline[i];
    const Vec2& q = outline[(i + 1) % outline.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

double polar_moment(const std::vector<Vec2>& outline) {
  // Sum over edges of the triangle (origin, p, q) moments.
  double j = 0;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Vec2& p = outline[i];
    const Vec2& q = outline[(i + 1) % outline.size()];
    const double cross = p.x() * q.y() - q.x() * p.y();
    j += cross * (p.squaredNorm() + p.dot(q) + q.squaredNorm());
  }
  return j / 12.0;
}

bool inside(const std::vector<Vec2>& outline, const Vec2& p) {
  bool in = false;
  for (std::size_t i = 0, j = outline.size() - 1; i < outline.size(); j = i++) {
    const Vec2& a = outline[i];
    const Vec2& b = outline[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

double boundary_distance(const std::vector<Vec2>& outline, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Vec2& a = outline[i];
    const Vec2 ab = outline[(i + 1) % outline.size()] - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

BoundaryPoint boundary_point(const std::vector<Vec2>& outline, double s) {
  const double l = perimeter(outline);
  s = std::fmod(s, l);
  if (s < 0) s += l;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Vec2& a = outline[i];
    const Vec2 ab = outline[(i + 1) % outline.size()] - a;
    const double len = ab.norm();
    if (s <= len || i + 1 == outline.size()) {
      const Vec2 t = ab / len;
      // CCW outline: the interior lies to the left of each edge.
      return {a + std::min(s, len) * t, Vec2(-t.y(), t.x()), static_cast<int>(i)};
    }
    s -= len;
  }
  return {outline.front(), Vec2(0, 1), 0};
}

}  // namespace oac::learning
