#include "grasp/mvbb.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

#include <Eigen/Geometry>

namespace oac::grasp {
namespace {

double cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Akl-Toussaint: the points strictly inside the octagon of the extremes
// along x, y, x + y and x - y cannot be hull vertices; dropping them first
// leaves the sort a few dozen of the 200 sample points.
void drop_interior_points(std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 16) return;
  std::array<std::size_t, 8> extreme{};  // counter-clockwise: -y, x-y, x, x+y, y, y-x, -x, -x-y
  std::array<double, 8> value;
  value.fill(-std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double x = points[i].x(), y = points[i].y();
    const double h[8] = {-y, x - y, x, x + y, y, y - x, -x, -x - y};
    for (int d = 0; d < 8; ++d) {
      const bool higher = h[d] > value[d];
      value[d] = higher ? h[d] : value[d];
      extreme[d] = higher ? i : extreme[d];
    }
  }
  std::array<Eigen::Vector2d, 8> polygon;
  std::size_t corners = 0;
  for (int d = 0; d < 8; ++d) {
    const Eigen::Vector2d& p = points[extreme[d]];
    if (corners == 0 || p != polygon[corners - 1]) polygon[corners++] = p;
  }
  if (corners > 1 && polygon[corners - 1] == polygon[0]) --corners;
  if (corners < 3) return;
  // Edge c as the half-plane nx * x + ny * y > offset (inside, strictly).
  std::array<double, 8> nx, ny, offset;
  for (std::size_t c = 0; c < corners; ++c) {
    const Eigen::Vector2d& p = polygon[c];
    const Eigen::Vector2d& q = polygon[c + 1 == corners ? 0 : c + 1];
    nx[c] = p.y() - q.y();
    ny[c] = q.x() - p.x();
    offset[c] = nx[c] * p.x() + ny[c] * p.y();
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double x = points[i].x(), y = points[i].y();
    bool inside = true;
    for (std::size_t c = 0; c < corners && inside; ++c) inside = nx[c] * x + ny[c] * y > offset[c];
    if (!inside) points[kept++] = points[i];
  }
  points.resize(kept);
}

// Andrew's monotone chain into `hull`; counter-clockwise, collinear points
// dropped. Reorders `points`.
void convex_hull_2d(std::vector<Eigen::Vector2d>& points, std::vector<Eigen::Vector2d>& hull) {
  drop_interior_points(points);
  std::sort(points.begin(), points.end(),
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) {
    hull = points;
    return;
  }
  hull.resize(2 * points.size());
  std::size_t k = 0;
  for (const auto& p : points) {
    while (k >= 2 && cross2(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross2(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
}

MinAreaRectangle min_area_rectangle_of_hull(const std::vector<Eigen::Vector2d>& hull);

// Buffers reused across the directions of one MVBB.
struct Workspace {
  std::vector<Eigen::Vector2d> projected, hull;
};

Eigen::Matrix3d right_handed(Eigen::Matrix3d r) {
  if (r.determinant() < 0.0) r.col(2) = -r.col(2);
  return r;
}

// Any unit vector perpendicular to the unit vector `w`.
Eigen::Vector3d any_perpendicular(const Eigen::Vector3d& w) {
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  Eigen::Index smallest = 0;
  w.cwiseAbs().minCoeff(&smallest);
  axis[smallest] = 1.0;
  return w.cross(axis).normalized();
}

// Approximate diameter pair by repeated farthest-point jumps (a cheap
// stand-in for [14]'s (1+eps)-diameter; its direction only seeds the grid).
template <int D>
Eigen::Matrix<double, D, 1> approximate_diameter_direction(const Eigen::Matrix<double, D, Eigen::Dynamic>& pts) {
  using Vec = Eigen::Matrix<double, D, 1>;
  Vec best_dir = Vec::Zero();
  best_dir[0] = 1.0;
  if (pts.cols() < 2) return best_dir;
  Eigen::Index from = 0;
  double best = 0.0;
  for (int jump = 0; jump < 4; ++jump) {
    Eigen::Index to = 0;
    const double d2 = (pts.colwise() - pts.col(from)).colwise().squaredNorm().maxCoeff(&to);
    if (d2 <= best) break;
    best = d2;
    best_dir = (pts.col(to) - pts.col(from)).normalized();
    from = to;
  }
  return best_dir;
}

// The box fitted around `sample` (3 x m) with one axis `w`: the projection onto
// the plane normal to w gets its minimum-area rectangle. Returns the frame and
// the volume.
struct FrameFit {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  double volume = std::numeric_limits<double>::infinity();
};

FrameFit fit_with_axis(const Eigen::Matrix3Xd& sample, const Eigen::Vector3d& w, Workspace& work) {
  const Eigen::Vector3d u = any_perpendicular(w);
  const Eigen::Vector3d v = w.cross(u);
  std::vector<Eigen::Vector2d>& projected = work.projected;
  projected.resize(static_cast<std::size_t>(sample.cols()));
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (Eigen::Index i = 0; i < sample.cols(); ++i) {
    const auto p = sample.col(i);
    projected[static_cast<std::size_t>(i)] = {u.dot(p), v.dot(p)};
    const double h = w.dot(p);
    low = std::min(low, h);
    high = std::max(high, h);
  }
  convex_hull_2d(projected, work.hull);
  const MinAreaRectangle rect = min_area_rectangle_of_hull(work.hull);
  FrameFit fit;
  const Eigen::Vector3d a = (rect.direction.x() * u + rect.direction.y() * v).normalized();
  fit.rotation.col(0) = a;
  fit.rotation.col(1) = w.cross(a);
  fit.rotation.col(2) = w;
  fit.rotation = right_handed(fit.rotation);
  fit.volume = rect.area * (high - low);
  return fit;
}

int gcd3(int a, int b, int c) { return std::gcd(std::gcd(std::abs(a), std::abs(b)), std::abs(c)); }

double volume_in_frame(const Eigen::Matrix3Xd& sample, const Eigen::Matrix3d& rotation) {
  const Eigen::Matrix3Xd local = rotation.transpose() * sample;
  return (local.rowwise().maxCoeff() - local.rowwise().minCoeff()).prod();
}

// Coordinate descent over the box frame: the best rotation about each axis.
// Clearly smaller: by a relative 1e-9, and by more than the round-off of a
// flat or straight cloud's zero volume (`floor`), so that such a cloud
// keeps the frame of its diameter.
bool clearly_smaller(double volume, double than, double floor) { return volume < than * (1.0 - 1e-9) - floor; }

void refine(const Eigen::Matrix3Xd& sample, FrameFit& best, int max_rounds, double floor, Workspace& work) {
  for (int round = 0; round < max_rounds; ++round) {
    bool improved = false;
    for (int axis = 0; axis < 3; ++axis) {
      const FrameFit fit = fit_with_axis(sample, best.rotation.col(axis), work);
      if (clearly_smaller(fit.volume, best.volume, floor)) {
        best = fit;
        improved = true;
      }
    }
    if (!improved) break;
  }
}

// The extreme point of the cloud along each of the 26 directions (+-1, 0)^3
// of the frame `rotation`, duplicates removed.
std::vector<int> support_points(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices,
                                const Eigen::Matrix3d& rotation) {
  std::array<Eigen::Vector3d, 13> directions;
  std::size_t d = 0;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) {
        const int lead = i != 0 ? i : (j != 0 ? j : k);
        if (lead > 0) directions[d++] = Eigen::Vector3d(i, j, k);
      }
  std::array<double, 13> high, low;
  std::array<int, 13> high_at{}, low_at{};
  high.fill(-std::numeric_limits<double>::infinity());
  low.fill(std::numeric_limits<double>::infinity());
  const Eigen::Matrix3d rt = rotation.transpose();
  for (const int i : indices) {
    const Eigen::Vector3d local = rt * points[static_cast<std::size_t>(i)];
    for (std::size_t q = 0; q < directions.size(); ++q) {
      const double h = directions[q].dot(local);
      if (h > high[q]) high[q] = h, high_at[q] = i;
      if (h < low[q]) low[q] = h, low_at[q] = i;
    }
  }
  std::vector<int> out(high_at.begin(), high_at.end());
  out.insert(out.end(), low_at.begin(), low_at.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

bool OrientedBox::contains(const Eigen::Vector3d& p, double tolerance) const {
  const Eigen::Vector3d local = to_local(p);
  const double slack = tolerance * std::max(half_extents.maxCoeff(), center.cwiseAbs().maxCoeff()) + 1e-12;
  return (local.cwiseAbs() - half_extents).maxCoeff() <= slack;
}

std::array<Eigen::Vector3d, 8> OrientedBox::corners() const {
  std::array<Eigen::Vector3d, 8> out;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d sign((c & 1) ? 1.0 : -1.0, (c & 2) ? 1.0 : -1.0, (c & 4) ? 1.0 : -1.0);
    out[static_cast<std::size_t>(c)] = center + rotation * sign.cwiseProduct(half_extents);
  }
  return out;
}

MinAreaRectangle min_area_rectangle(std::vector<Eigen::Vector2d> points) {
  std::vector<Eigen::Vector2d> hull;
  convex_hull_2d(points, hull);
  return min_area_rectangle_of_hull(hull);
}

namespace {

MinAreaRectangle min_area_rectangle_of_hull(const std::vector<Eigen::Vector2d>& hull) {
  MinAreaRectangle best;
  const std::size_t m = hull.size();
  if (m < 2) return best;
  if (m == 2) {
    best.direction = (hull[1] - hull[0]).normalized();
    return best;
  }
  auto at = [&](std::size_t i) -> const Eigen::Vector2d& { return hull[i % m]; };
  // Rotating calipers (Freeman and Shapira: one rectangle side is flush with a
  // hull edge): for edge i, j is the farthest vertex along the inner normal,
  // k and l the extremes along the edge; all three only advance.
  std::size_t j = 0, k = 0, l = 0;
  best.area = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Vector2d e = (at(i + 1) - at(i)).normalized();
    const Eigen::Vector2d n(-e.y(), e.x());  // inward: the hull is counter-clockwise
    if (i == 0) {
      double jn = -std::numeric_limits<double>::infinity(), kn = jn, ln = -jn;
      for (std::size_t q = 0; q < m; ++q) {
        const double dn = n.dot(hull[q] - hull[0]), de = e.dot(hull[q] - hull[0]);
        if (dn > jn) jn = dn, j = q;
        if (de > kn) kn = de, k = q;
        if (de < ln) ln = de, l = q;
      }
    } else {
      for (std::size_t s = 0; s < m && n.dot(at(j + 1) - at(j)) > 0.0; ++s) ++j;
      for (std::size_t s = 0; s < m && e.dot(at(k + 1) - at(k)) > 0.0; ++s) ++k;
      for (std::size_t s = 0; s < m && e.dot(at(l + 1) - at(l)) < 0.0; ++s) ++l;
    }
    const double width = e.dot(at(k) - at(l));
    const double height = n.dot(at(j) - at(i));
    const double area = width * height;
    if (area < best.area) {
      best.area = area;
      best.direction = e;
    }
  }
  return best;
}

}  // namespace

OrientedBox box_in_frame(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices,
                         const Eigen::Matrix3d& rotation) {
  OrientedBox box;
  box.rotation = right_handed(rotation);
  if (indices.empty()) return box;
  const Eigen::Matrix3d rt = box.rotation.transpose();
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), high = -low;
  for (const int i : indices) {
    const Eigen::Vector3d local = rt * points[static_cast<std::size_t>(i)];
    low = low.cwiseMin(local);
    high = high.cwiseMax(local);
  }
  box.center = box.rotation * (0.5 * (low + high));
  box.half_extents = 0.5 * (high - low);
  return box;
}

OrientedBox approximate_mvbb(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices,
                             const MvbbParams& params) {
  if (indices.empty()) throw std::invalid_argument("approximate_mvbb: no points");
  // 1. The sample ([C] §IV-A: 200 points), by a partial Fisher-Yates shuffle.
  std::vector<int> chosen = indices;
  if (params.sample_size > 0 && chosen.size() > params.sample_size) {
    std::mt19937_64 rng(params.seed);
    for (std::size_t s = 0; s < params.sample_size; ++s) {
      std::uniform_int_distribution<std::size_t> pick(s, chosen.size() - 1);
      std::swap(chosen[s], chosen[pick(rng)]);
    }
    chosen.resize(params.sample_size);
  }
  // Centre the sample: the projections then lose no digits to a far origin.
  Eigen::Matrix3Xd sample(3, static_cast<Eigen::Index>(chosen.size()));
  for (std::size_t s = 0; s < chosen.size(); ++s) sample.col(static_cast<Eigen::Index>(s)) = points[static_cast<std::size_t>(chosen[s])];
  const Eigen::Vector3d origin = sample.rowwise().mean();
  sample.colwise() -= origin;

  // 2. The seed frame: the diameter direction, then the diameter of the
  // projection onto its normal plane.
  const Eigen::Vector3d d1 = approximate_diameter_direction<3>(sample);
  const double diameter = (d1.transpose() * sample).maxCoeff() - (d1.transpose() * sample).minCoeff();
  const double floor = 1e-12 * diameter * diameter * diameter;
  const Eigen::Vector3d u = any_perpendicular(d1), v = d1.cross(u);
  Eigen::Matrix2Xd planar(2, sample.cols());
  planar.row(0) = u.transpose() * sample;
  planar.row(1) = v.transpose() * sample;
  const Eigen::Vector2d e2 = approximate_diameter_direction<2>(planar);
  const Eigen::Vector3d d2 = (e2.x() * u + e2.y() * v).normalized();
  const Eigen::Vector3d d3 = d1.cross(d2);

  // 3. The grid of directions; a direction and its negative, or a multiple
  // of it, give the same box, so only primitive vectors with a positive
  // leading entry are tried.
  Workspace work;
  FrameFit best;
  best.rotation.col(0) = d1;
  best.rotation.col(1) = d2;
  best.rotation.col(2) = d3;
  {
    const OrientedBox seed_box = box_in_frame(points, chosen, best.rotation);
    best.volume = seed_box.volume();
  }
  const int g = std::max(0, params.grid_size);
  for (int i = -g; i <= g; ++i)
    for (int j = -g; j <= g; ++j)
      for (int k = -g; k <= g; ++k) {
        const int lead = i != 0 ? i : (j != 0 ? j : k);
        if (lead <= 0 || gcd3(i, j, k) != 1) continue;
        const FrameFit fit = fit_with_axis(sample, (i * d1 + j * d2 + k * d3).normalized(), work);
        if (clearly_smaller(fit.volume, best.volume, floor)) best = fit;
      }

  // 4. Refinement: re-fit around each axis of the best box while it shrinks.
  refine(sample, best, params.max_refinement_rounds, floor, work);

  // 5. Grow to every input point, not just the sample.
  OrientedBox box = box_in_frame(points, indices, best.rotation);

  // 6. Polishing (ours, not in [14]): a 200-point sample of a dense cloud
  // holds few of the points that touch the faces, so the frame found on it
  // is a degree or two off and the grown box pays for it (up to 28 % on a
  // solid L). The support points of the whole cloud along the 26 directions
  // of the box (axes, face and space diagonals) join the sample and the
  // refinement runs again; kept only when the grown box shrinks.
  for (int round = 0; round < params.polish_rounds && indices.size() > chosen.size(); ++round) {
    const Eigen::Index before = sample.cols();
    const std::vector<int> support = support_points(points, indices, box.rotation);
    sample.conservativeResize(3, before + static_cast<Eigen::Index>(support.size()));
    for (std::size_t s = 0; s < support.size(); ++s)
      sample.col(before + static_cast<Eigen::Index>(s)) = points[static_cast<std::size_t>(support[s])] - origin;
    FrameFit polished = best;
    polished.volume = volume_in_frame(sample, polished.rotation);
    refine(sample, polished, params.max_refinement_rounds, floor, work);
    const OrientedBox candidate = box_in_frame(points, indices, polished.rotation);
    if (!clearly_smaller(candidate.volume(), box.volume(), floor)) break;
    best = polished;
    box = candidate;
  }
  return box;
}

OrientedBox approximate_mvbb(const std::vector<Eigen::Vector3d>& points, const MvbbParams& params) {
  std::vector<int> all(points.size());
  std::iota(all.begin(), all.end(), 0);
  return approximate_mvbb(points, all, params);
}

}  // namespace oac::grasp
