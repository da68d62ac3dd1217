#include "tactile/pad.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace oac::tactile {

namespace {

double cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// A patch thinner than this (its smallest radius of gyration) is a line: the
// contact of an edge, where a plane's tilt across it is not determined.
constexpr double kThinnestPatch = 0.2e-3;  // m
// Points closer than this are one point.
constexpr double kOnePoint = 0.5e-3;  // m

// An element's square is its quadrant of the module: its side of both centre
// lines, within `half` of them (the module's edge; infinite: the whole quadrant).
bool in_square(const Eigen::Vector2d& x, const Eigen::Vector2d& centre, double half) {
  return x.x() * centre.x() >= 0 && x.y() * centre.y() >= 0 && std::abs(x.x()) <= half && std::abs(x.y()) <= half;
}

Polygon square_part(const Polygon& patch, const Eigen::Vector2d& centre, double half) {
  const Eigen::Vector2d su(centre.x() >= 0 ? 1.0 : -1.0, 0.0), sv(0.0, centre.y() >= 0 ? 1.0 : -1.0);
  Polygon part = clip_half_plane(clip_half_plane(patch, su, 0.0), sv, 0.0);
  if (std::isfinite(half)) part = clip_half_plane(clip_half_plane(part, -su, -half), -sv, -half);
  return part;
}

struct Share {
  double load = 0;
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();  // ∫ p x
};

// The whole load on the square that holds `x` (the first, if x is on a centre
// line).
std::vector<Share> point_share(const Eigen::Vector2d& x, const std::vector<Eigen::Vector2d>& centres, double half) {
  std::vector<Share> out(centres.size());
  for (std::size_t k = 0; k < centres.size(); ++k)
    if (in_square(x, centres[k], half)) {
      out[k] = {1.0, x};
      break;
    }
  return out;
}

// A patch's area, centroid, second moment J about the centroid, and its
// largest distance from its first corner. The moments are taken about that
// corner, not the pad's centre: a sliver's second moments would otherwise
// cancel to noise.
struct CentroidMoments {
  double area = 0, diameter = 0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  Eigen::Matrix2d j = Eigen::Matrix2d::Zero();
};

CentroidMoments centroid_moments(const Polygon& polygon) {
  CentroidMoments out;
  if (polygon.empty()) return out;
  const Eigen::Vector2d base = polygon.front();
  Polygon local = polygon;
  for (auto& x : local) {
    x -= base;
    out.diameter = std::max(out.diameter, x.norm());
  }
  const AreaMoments m = area_moments(local);
  out.area = m.a;
  if (m.a <= 0) return out;
  const double cx = m.u / m.a, cy = m.v / m.a;
  out.centroid = base + Eigen::Vector2d(cx, cy);
  out.j << m.uu - m.a * cx * cx, m.uv - m.a * cx * cy, m.uv - m.a * cx * cy, m.vv - m.a * cy * cy;
  return out;
}

// An area patch with its linear pressure, element by element.
std::vector<Share> shares_of_patch(const PadPressure& pad, const std::vector<Eigen::Vector2d>& centres, double half) {
  std::vector<Share> out(centres.size());
  const auto& p = pad.pressure;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    const AreaMoments m = area_moments(square_part(pad.patch, centres[k], half));
    out[k].load = p.c0 * m.a + p.cu * m.u + p.cv * m.v;
    out[k].moment = {p.c0 * m.u + p.cu * m.uu + p.cv * m.uv, p.c0 * m.v + p.cu * m.uv + p.cv * m.vv};
  }
  return out;
}

// The parameters s in [lo, hi] of a + s (b - a) that lie on an element's
// square (its side of both centre lines, within `half` of them); empty if
// lo > hi.
void square_interval(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& centre, double half,
                     double& lo, double& hi) {
  for (int axis = 0; axis < 2; ++axis) {
    const double side = centre[axis] >= 0 ? 1.0 : -1.0;
    const double start = side * a[axis], rate = side * (b[axis] - a[axis]);  // side * x(s) = start + rate s in [0, half]
    if (rate == 0) {
      if (start < 0 || start > half) lo = 1, hi = 0;
    } else if (rate > 0) {
      lo = std::max(lo, -start / rate);
      if (std::isfinite(half)) hi = std::min(hi, (half - start) / rate);
    } else {
      hi = std::min(hi, -start / rate);
      if (std::isfinite(half)) lo = std::max(lo, (half - start) / rate);
    }
  }
}

// A line contact from `a` to `b` with its centre of pressure at the fraction
// `s_c` along it: the linear line load with that resultant and moment, or
// the triangle that does not pull if the centre is within a third of an end,
// integrated exactly over each element's part of the line.
std::vector<Share> shares_of_line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double s_c,
                                  const std::vector<Eigen::Vector2d>& centres, double half) {
  s_c = std::clamp(s_c, 0.0, 1.0);
  std::vector<Share> out(centres.size());
  // The load per unit s (total 1) is w0 + w1 (s - origin) on [start, stop];
  // a triangle is written from its peak, so that a short one stays exact.
  double start = 0, stop = 1, origin = 0, w0 = 4.0 - 6.0 * s_c, w1 = 12.0 * s_c - 6.0;
  if (s_c < 1.0 / 3.0 || s_c > 2.0 / 3.0) {
    const bool low = s_c < 1.0 / 3.0;
    const double length = 3.0 * (low ? s_c : 1.0 - s_c);
    origin = low ? 0.0 : 1.0;
    if (length < 1e-9) return point_share(low ? a : b, centres, half);  // all of it at the end
    start = low ? 0.0 : 1.0 - length;
    stop = low ? length : 1.0;
    w0 = 2.0 / length;
    w1 = (low ? -2.0 : 2.0) / (length * length);
  }
  for (std::size_t k = 0; k < centres.size(); ++k) {
    double lo = start, hi = stop;
    square_interval(a, b, centres[k], half, lo, hi);
    if (hi <= lo) continue;
    // ∫ w and ∫ t w over [lo, hi], t = s - origin.
    const double t0 = lo - origin, t1 = hi - origin;
    const double load = w0 * (t1 - t0) + w1 * (t1 * t1 - t0 * t0) / 2.0;
    const double first = w0 * (t1 * t1 - t0 * t0) / 2.0 + w1 * (t1 * t1 * t1 - t0 * t0 * t0) / 3.0;
    out[k].load = load;
    out[k].moment = load * a + (first + origin * load) * (b - a);
  }
  // A line on a centre line lies in the squares on both sides, so the loads
  // may sum to 2: share_pad_load scales them to the resultant (half each).
  return out;
}

// The principal axis of a polygon's area (its largest second moment about
// the centroid), or zero if it has no area.
Eigen::Vector2d long_axis(const Polygon& polygon) {
  if (polygon.size() < 3) return Eigen::Vector2d::Zero();
  const CentroidMoments m = centroid_moments(polygon);
  if (m.area <= 0) return Eigen::Vector2d::Zero();
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(m.j).eigenvectors().col(1);
}

}  // namespace

Polygon convex_hull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(),
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  Polygon hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross2(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i > 0; --i) {
    while (k >= lower && cross2(hull[k - 2], hull[k - 1], points[i - 1]) <= 0) --k;
    hull[k++] = points[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

Polygon clip_half_plane(const Polygon& polygon, const Eigen::Vector2d& n, double offset) {
  Polygon out;
  const std::size_t count = polygon.size();
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % count];
    const double da = n.dot(a) - offset, db = n.dot(b) - offset;
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) out.push_back(a + (da / (da - db)) * (b - a));
  }
  return out;
}

AreaMoments area_moments(const Polygon& polygon) {
  AreaMoments m;
  const std::size_t count = polygon.size();
  if (count < 3) return m;
  for (std::size_t i = 0; i < count; ++i) {
    const double x0 = polygon[i].x(), y0 = polygon[i].y();
    const double x1 = polygon[(i + 1) % count].x(), y1 = polygon[(i + 1) % count].y();
    const double c = x0 * y1 - x1 * y0;
    m.a += c / 2.0;
    m.u += (x0 + x1) * c / 6.0;
    m.v += (y0 + y1) * c / 6.0;
    m.uu += (x0 * x0 + x0 * x1 + x1 * x1) * c / 12.0;
    m.vv += (y0 * y0 + y0 * y1 + y1 * y1) * c / 12.0;
    m.uv += (x0 * y1 + 2.0 * x0 * y0 + 2.0 * x1 * y1 + x1 * y0) * c / 24.0;
  }
  return m;
}

PadPressure statically_equivalent_pressure(const std::vector<Eigen::Vector2d>& points, double force,
                                           const Eigen::Vector2d& centre, int max_cuts) {
  PadPressure out;
  out.patch = convex_hull(points);
  for (int cut = 0;; ++cut) {
    const CentroidMoments m = centroid_moments(out.patch);
    // A strip: its mean width under the thinnest patch taken as an area.
    if (m.area <= 0 || m.area < kThinnestPatch * m.diameter) {
      out.ok = false;  // a line: the caller lays it through the centre of pressure
      return out;
    }
    // About the patch's centroid the resultant fixes the mean pressure and
    // the moment fixes the slope: p = F/A + g·(x - x̄), J g = F (c - x̄).
    const Eigen::Vector2d& mean = m.centroid;
    const double thinnest = std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(m.j).eigenvalues()[0]) / m.area);
    if (thinnest < kThinnestPatch) {
      out.ok = false;
      return out;
    }
    const Eigen::Vector2d g = m.j.ldlt().solve(force * (centre - mean));
    out.pressure = {force / m.area - g.dot(mean), g.x(), g.y()};
    out.ok = true;
    double lowest = 0;
    for (const auto& x : out.patch) lowest = std::min(lowest, out.pressure.at(x));
    // A pad does not pull: where the field is negative the patch ends. The
    // field's zero line converges slowly toward the patch's end, so the cut
    // goes at least to where the pressure would start if it fell linearly to
    // zero across a patch of constant width (exact for a rectangle pressed
    // along a side), which keeps the centre of pressure inside.
    if (lowest >= -1e-9 * force / m.area || cut >= max_cuts) return out;
    const double slope = g.norm();
    const Eigen::Vector2d n = g / slope;
    double far = -1e300;
    for (const auto& x : out.patch) far = std::max(far, n.dot(x));
    const double zero = -out.pressure.c0 / slope, triangle = far - 3.0 * (far - n.dot(centre));
    out.patch = clip_half_plane(out.patch, n, std::max(zero, triangle));
  }
}

std::vector<std::vector<TipContact>> share_pad_load(const std::vector<TipContact>& pad_contacts,
                                                    const std::vector<Eigen::Vector2d>& element_centres,
                                                    double module_half) {
  std::vector<std::vector<TipContact>> out(element_centres.size());
  std::vector<Eigen::Vector2d> points;
  double normal = 0, height = 0;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero(), tangential = Eigen::Vector2d::Zero();
  for (const auto& c : pad_contacts) {
    const double fn = -c.force.z();
    if (fn <= 0) continue;  // a pulling contact does not load the FSRs (as on a tip of its own)
    points.emplace_back(c.position.x(), c.position.y());
    normal += fn;
    centre += fn * points.back();
    height += fn * c.position.z();
    tangential += c.force.head<2>();
  }
  if (normal <= 0) return out;
  centre /= normal;
  height /= normal;

  // The shares over the module's squares out to `half` (infinite: the
  // whole plane, so that they add up to the resultant).
  const PadPressure patch = statically_equivalent_pressure(points, normal, centre);
  Eigen::Vector2d line_a = centre, line_b = centre;
  double line_centre = 0.5;
  bool is_line = false;
  if (!patch.ok) {
    // An edge, a patch cut down to a strip, or a point: a line through the
    // centre of pressure along the longest extent of what is left (the cut
    // patch if there is one, else the contacts), so the moment is kept.
    const std::vector<Eigen::Vector2d>& along = patch.patch.size() >= 2 ? patch.patch : points;
    Eigen::Vector2d direction = Eigen::Vector2d::Zero();
    double longest = 0;
    for (std::size_t i = 0; i < along.size(); ++i)
      for (std::size_t j = i + 1; j < along.size(); ++j)
        if ((along[i] - along[j]).norm() > longest) longest = (along[i] - along[j]).norm(), direction = along[j] - along[i];
    if (longest >= kOnePoint) {
      direction /= longest;
      // A strip with an area runs along its principal axis, not its diagonal.
      if (const Eigen::Vector2d axis = long_axis(along); axis.squaredNorm() > 0) direction = axis;
      double t_min = 0, t_max = 0;
      for (const auto& x : along) {
        const double t = direction.dot(x - centre);
        t_min = std::min(t_min, t), t_max = std::max(t_max, t);
      }
      // Within the patch, if it has an area: the line through the centre
      // of pressure ends where it leaves the patch.
      if (along.size() >= 3 && area_moments(along).a > 0)
        for (std::size_t i = 0; i < along.size(); ++i) {
          const Eigen::Vector2d e = along[(i + 1) % along.size()] - along[i];
          const Eigen::Vector2d inward(-e.y(), e.x());  // counter-clockwise polygon
          const double at_centre = inward.dot(centre - along[i]), rate = inward.dot(direction);
          if (rate > 0) t_min = std::max(t_min, -at_centre / rate);
          if (rate < 0) t_max = std::min(t_max, -at_centre / rate);
        }
      t_min = std::min(t_min, 0.0), t_max = std::max(t_max, 0.0);
      is_line = true;
      line_a = centre + t_min * direction, line_b = centre + t_max * direction;
      line_centre = t_max > t_min ? -t_min / (t_max - t_min) : 0.5;
    }
  }
  auto shares_within = [&](double half) {
    std::vector<Share> shares = patch.ok  ? shares_of_patch(patch, element_centres, half)  // in newtons: scaled below
                                : is_line ? shares_of_line(line_a, line_b, line_centre, element_centres, half)
                                          : point_share(centre, element_centres, half);
    for (auto& sh : shares)
      if (sh.load <= 0) sh = Share{};
    return shares;
  };
  // Shares as fractions of the resultant: tension the cuts did not remove (at
  // most `max_cuts`) is dropped, and a line on a centre line split half and
  // half. What lies beyond the module's edge is the housing's.
  const std::vector<Share> whole = shares_within(std::numeric_limits<double>::infinity());
  std::vector<Share> shares = std::isfinite(module_half) ? shares_within(module_half) : whole;
  // (Never less than what the bounded squares hold: tension left in a
  // quadrant can make its bounded part the larger.)
  double carried = 0, bounded = 0;
  for (const auto& sh : whole) carried += sh.load;
  for (const auto& sh : shares) bounded += sh.load;
  carried = std::max(carried, bounded);
  if (carried > 0)
    for (auto& sh : shares) sh.load /= carried, sh.moment /= carried;
  for (std::size_t k = 0; k < element_centres.size(); ++k) {
    const double fraction = shares[k].load;
    if (fraction <= 1e-12) continue;
    const Eigen::Vector2d at = shares[k].moment / fraction - element_centres[k];
    out[k].push_back({Eigen::Vector3d(at.x(), at.y(), height),
                      Eigen::Vector3d(fraction * tangential.x(), fraction * tangential.y(), -fraction * normal)});
  }
  return out;
}

}  // namespace oac::tactile
