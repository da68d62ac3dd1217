#include "vision/circles.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

#include <opencv2/imgproc.hpp>

#include "core/numeric.hpp"

namespace oac::vision {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double reduce_orientation(double a) {
  a = std::fmod(a, kPi);
  return a < 0 ? a + kPi : a;
}

// Undirected difference of two orientations in [0, pi/2].
double orientation_difference(double a, double b) {
  const double d = std::abs(reduce_orientation(a) - reduce_orientation(b));
  return std::min(d, kPi - d);
}

bool finite(const Conic& q) {
  return std::isfinite(q.a) && std::isfinite(q.b) && std::isfinite(q.c) && std::isfinite(q.d) &&
         std::isfinite(q.f) && std::isfinite(q.g);
}

// Eberly's bisection for the root of F(s) = (r0 z0 / (s + r0))^2 + (z1 / (s + 1))^2 - 1.
double eberly_root(double r0, double z0, double z1, double g) {
  const double n0 = r0 * z0;
  double s0 = z1 - 1, s1 = g < 0 ? 0 : std::hypot(n0, z1) - 1, s = 0;
  for (int i = 0; i < 200; ++i) {
    s = (s0 + s1) / 2;
    if (s == s0 || s == s1) break;
    const double ratio0 = n0 / (s + r0), ratio1 = z1 / (s + 1);
    const double value = ratio0 * ratio0 + ratio1 * ratio1 - 1;
    if (value > 0)
      s0 = s;
    else if (value < 0)
      s1 = s;
    else
      break;
  }
  return s;
}

// The closest point (x0, x1) to (y0, y1) >= 0 on the ellipse with semi-axes e0 >= e1 > 0.
void eberly_closest(double e0, double e1, double y0, double y1, double& x0, double& x1) {
  if (y1 > 0) {
    if (y0 > 0) {
      const double z0 = y0 / e0, z1 = y1 / e1, g = z0 * z0 + z1 * z1 - 1;
      if (g != 0) {
        const double r0 = (e0 / e1) * (e0 / e1);
        const double s = eberly_root(r0, z0, z1, g);
        x0 = r0 * y0 / (s + r0);
        x1 = y1 / (s + 1);
      } else {
        x0 = y0;
        x1 = y1;
      }
    } else {
      x0 = 0;
      x1 = e1;
    }
  } else {
    const double numer0 = e0 * y0, denom0 = e0 * e0 - e1 * e1;
    if (numer0 < denom0) {
      const double xde0 = numer0 / denom0;
      x0 = e0 * xde0;
      x1 = e1 * std::sqrt(std::max(0.0, 1 - xde0 * xde0));
    } else {
      x0 = e0;
      x1 = 0;
    }
  }
}

// Arc length along an ellipse as a function of the eccentric anomaly t in
// [0, 2pi), tabulated (trapezoid rule on |dp/dt|) and interpolated.
class ArcLength {
 public:
  explicit ArcLength(const Ellipse2D& e) {
    cumulative_[0] = 0;
    const double h = 2 * kPi / kSteps;
    auto speed = [&](double t) { return std::hypot(e.semi_major * std::sin(t), e.semi_minor * std::cos(t)); };
    for (int k = 0; k < kSteps; ++k)
      cumulative_[static_cast<std::size_t>(k) + 1] = cumulative_[static_cast<std::size_t>(k)] +
                                                      h / 2 * (speed(k * h) + speed((k + 1) * h));
  }
  double total() const { return cumulative_[kSteps]; }
  double at(double t) const {
    t = std::fmod(t, 2 * kPi);
    if (t < 0) t += 2 * kPi;
    const double x = t / (2 * kPi) * kSteps;
    const int k = std::min(kSteps - 1, static_cast<int>(x));
    const double w = x - k;
    return (1 - w) * cumulative_[static_cast<std::size_t>(k)] + w * cumulative_[static_cast<std::size_t>(k) + 1];
  }

 private:
  static constexpr int kSteps = 256;
  std::array<double, kSteps + 1> cumulative_{};
};

// Length of the union of arcs [s - w/2, s + w/2] on a closed curve of length L.
double union_length(const std::vector<std::pair<double, double>>& arcs, double L) {
  std::vector<std::pair<double, double>> pieces;
  pieces.reserve(arcs.size() + 4);
  for (const auto& [lo, hi] : arcs)
    if (hi - lo >= L) return L;
  for (const auto& [lo0, hi0] : arcs) {
    const double width = hi0 - lo0;
    double lo = std::fmod(lo0, L);
    if (lo < 0) lo += L;
    const double hi = lo + width;
    if (hi <= L) {
      pieces.push_back({lo, hi});
    } else {
      pieces.push_back({lo, L});
      pieces.push_back({0, hi - L});
    }
  }
  std::sort(pieces.begin(), pieces.end());
  double covered = 0, cur_lo = -1, cur_hi = -1;
  for (const auto& [lo, hi] : pieces) {
    if (lo > cur_hi) {
      covered += cur_hi - cur_lo;
      cur_lo = lo;
      cur_hi = hi;
    } else {
      cur_hi = std::max(cur_hi, hi);
    }
  }
  covered += cur_hi - cur_lo;
  return std::min(covered, L);
}

std::vector<cv::Point2d> sample_ellipse(const Ellipse2D& e, double step_px) {
  const int n = std::max(16, static_cast<int>(std::ceil(ellipse_perimeter(e) / step_px)));
  const double ca = std::cos(e.angle), sa = std::sin(e.angle);
  std::vector<cv::Point2d> pts(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double t = 2 * kPi * k / n;
    const double x = e.semi_major * std::cos(t), y = e.semi_minor * std::sin(t);
    pts[static_cast<std::size_t>(k)] = e.centre + cv::Point2d(ca * x - sa * y, sa * x + ca * y);
  }
  return pts;
}

Eigen::Vector3d eig(const cv::Vec3d& v) { return {v[0], v[1], v[2]}; }
cv::Vec3d cvv(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

// ---- Conics ------------------------------------------------------------------

cv::Point2d conic_centre(const Conic& q) {
  const double den = q.b * q.b - q.a * q.c;
  return {(q.c * q.d - q.b * q.f) / den, (q.a * q.f - q.b * q.d) / den};
}

Conic conic_from_ellipse(const Ellipse2D& e) {
  const double ca = std::cos(e.angle), sa = std::sin(e.angle);
  const double ia = 1 / (e.semi_major * e.semi_major), ib = 1 / (e.semi_minor * e.semi_minor);
  // Q = R diag(ia, ib) R^T
  Conic q;
  q.a = ca * ca * ia + sa * sa * ib;
  q.b = ca * sa * (ia - ib);
  q.c = sa * sa * ia + ca * ca * ib;
  const double x0 = e.centre.x, y0 = e.centre.y;
  q.d = -(q.a * x0 + q.b * y0);
  q.f = -(q.b * x0 + q.c * y0);
  q.g = q.a * x0 * x0 + 2 * q.b * x0 * y0 + q.c * y0 * y0 - 1;
  return q;
}

std::optional<Ellipse2D> ellipse_from_conic(const Conic& q0) {
  if (!finite(q0)) return std::nullopt;
  // Scale so that the quadratic part has unit norm (keeps the arithmetic well conditioned).
  const double scale = std::sqrt(q0.a * q0.a + 2 * q0.b * q0.b + q0.c * q0.c);
  if (!(scale > 0)) return std::nullopt;
  Conic q = q0;
  for (double* v : {&q.a, &q.b, &q.c, &q.d, &q.f, &q.g}) *v /= scale;
  if (q.b * q.b - q.a * q.c >= 0) return std::nullopt;
  const cv::Point2d c = conic_centre(q);
  if (!std::isfinite(c.x) || !std::isfinite(c.y)) return std::nullopt;
  // At the centre the linear terms vanish: x^T M x + g' = 0.
  const double g_centre = q.d * c.x + q.f * c.y + q.g;
  Eigen::Matrix2d M;
  M << q.a, q.b, q.b, q.c;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(M);
  const Eigen::Vector2d lambda = es.eigenvalues() / -g_centre;  // ascending in |.| when same sign
  if (!(lambda(0) > 0 && lambda(1) > 0)) return std::nullopt;
  // The smaller eigenvalue of M / -g' is 1 / A^2 (the major axis).
  const int major = lambda(0) <= lambda(1) ? 0 : 1;
  Ellipse2D e;
  e.centre = c;
  e.semi_major = 1 / std::sqrt(lambda(major));
  e.semi_minor = 1 / std::sqrt(lambda(1 - major));
  const Eigen::Vector2d axis = es.eigenvectors().col(major);
  e.angle = reduce_orientation(std::atan2(axis.y(), axis.x()));
  if (!std::isfinite(e.semi_major) || !std::isfinite(e.semi_minor)) return std::nullopt;
  return e;
}

Ellipse2D ellipse_from_rotated_rect(const cv::RotatedRect& r) {
  Ellipse2D e;
  e.centre = cv::Point2d(r.center.x, r.center.y);
  const double w = r.size.width / 2.0, h = r.size.height / 2.0;
  const double angle = r.angle * kPi / 180.0;
  if (w >= h) {
    e.semi_major = w;
    e.semi_minor = h;
    e.angle = reduce_orientation(angle);
  } else {
    e.semi_major = h;
    e.semi_minor = w;
    e.angle = reduce_orientation(angle + kPi / 2);
  }
  return e;
}

Conic conic_from_rotated_rect(const cv::RotatedRect& r) { return conic_from_ellipse(ellipse_from_rotated_rect(r)); }

Conic conic_through_five_points(const std::array<cv::Point2d, 5>& pts) {
  cv::Point2d mean(0, 0);
  for (const auto& p : pts) mean += p;
  mean *= 0.2;
  double spread = 0;
  for (const auto& p : pts) spread += cv::norm(p - mean);
  const double s = spread > 0 ? spread / 5 : 1;
  Eigen::Matrix<double, 5, 6> A;
  for (int i = 0; i < 5; ++i) {
    const double x = (pts[static_cast<std::size_t>(i)].x - mean.x) / s, y = (pts[static_cast<std::size_t>(i)].y - mean.y) / s;
    A.row(i) << x * x, x * y, y * y, x, y, 1;
  }
  const Eigen::JacobiSVD<Eigen::Matrix<double, 5, 6>> svd(A, Eigen::ComputeFullV);
  const Eigen::Matrix<double, 6, 1> v = svd.matrixV().col(5);
  // Normalised conic matrix, then back to pixels: C = T^T C' T with x' = T x.
  Eigen::Matrix3d Cn;
  Cn << v(0), v(1) / 2, v(3) / 2, v(1) / 2, v(2), v(4) / 2, v(3) / 2, v(4) / 2, v(5);
  Eigen::Matrix3d T;
  T << 1 / s, 0, -mean.x / s, 0, 1 / s, -mean.y / s, 0, 0, 1;
  const Eigen::Matrix3d C = T.transpose() * Cn * T;
  return {C(0, 0), C(0, 1), C(1, 1), C(0, 2), C(1, 2), C(2, 2)};
}

EllipsePoint closest_point_on_ellipse(const Ellipse2D& e, const cv::Point2d& p) {
  const double ca = std::cos(e.angle), sa = std::sin(e.angle);
  const cv::Point2d d = p - e.centre;
  const double lx = ca * d.x + sa * d.y, ly = -sa * d.x + ca * d.y;
  const double A = e.semi_major, B = std::min(e.semi_minor, e.semi_major);
  double x0 = 0, x1 = 0;
  eberly_closest(A, B, std::abs(lx), std::abs(ly), x0, x1);
  x0 = std::copysign(x0, lx);
  x1 = std::copysign(x1, ly);
  EllipsePoint out;
  out.point = e.centre + cv::Point2d(ca * x0 - sa * x1, sa * x0 + ca * x1);
  out.distance = std::hypot(lx - x0, ly - x1);
  // Tangent ⟂ gradient (x0 / A^2, x1 / B^2) in the ellipse frame.
  const double tx = -x1 / (B * B), ty = x0 / (A * A);
  out.tangent_orientation = reduce_orientation(std::atan2(sa * tx + ca * ty, ca * tx - sa * ty));
  out.anomaly = std::atan2(x1 / B, x0 / A);
  return out;
}

double ellipse_perimeter(const Ellipse2D& e) {
  const double a = e.semi_major, b = e.semi_minor;
  const double h = (a - b) * (a - b) / ((a + b) * (a + b));
  return kPi * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
}

// ---- Significance ----------------------------------------------------------------

PrimitiveGrid::PrimitiveGrid(const std::vector<Primitive2D>& prims, double cell_px) : prims_(&prims), cell_(cell_px) {
  if (prims.empty()) {
    cell_start_ = {0};
    return;
  }
  double minx = prims[0].position.x, miny = prims[0].position.y, maxx = minx, maxy = miny;
  for (const auto& p : prims) {
    minx = std::min(minx, p.position.x);
    miny = std::min(miny, p.position.y);
    maxx = std::max(maxx, p.position.x);
    maxy = std::max(maxy, p.position.y);
  }
  origin_ = {minx, miny};
  cols_ = static_cast<int>((maxx - minx) / cell_) + 1;
  rows_ = static_cast<int>((maxy - miny) / cell_) + 1;
  const std::size_t n_cells = static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_);
  std::vector<int> cell_of(prims.size());
  cell_start_.assign(n_cells + 1, 0);
  for (std::size_t i = 0; i < prims.size(); ++i) {
    const int cx = static_cast<int>((prims[i].position.x - minx) / cell_);
    const int cy = static_cast<int>((prims[i].position.y - miny) / cell_);
    cell_of[i] = cy * cols_ + cx;
    ++cell_start_[static_cast<std::size_t>(cell_of[i]) + 1];
  }
  std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
  cell_items_.resize(prims.size());
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < prims.size(); ++i)
    cell_items_[static_cast<std::size_t>(fill[static_cast<std::size_t>(cell_of[i])]++)] = static_cast<int>(i);
  stamp_.assign(n_cells, 0);
}

std::vector<int> PrimitiveGrid::cells_near(const std::vector<cv::Point2d>& pts, double radius) const {
  std::vector<int> cells;
  if (cols_ == 0) return cells;
  if (++stamp_value_ == std::numeric_limits<int>::max()) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    stamp_value_ = 1;
  }
  for (const auto& p : pts) {
    const int x0 = std::max(0, static_cast<int>(std::floor((p.x - radius - origin_.x) / cell_)));
    const int x1 = std::min(cols_ - 1, static_cast<int>(std::floor((p.x + radius - origin_.x) / cell_)));
    const int y0 = std::max(0, static_cast<int>(std::floor((p.y - radius - origin_.y) / cell_)));
    const int y1 = std::min(rows_ - 1, static_cast<int>(std::floor((p.y + radius - origin_.y) / cell_)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const int k = y * cols_ + x;
        if (stamp_[static_cast<std::size_t>(k)] != stamp_value_) {
          stamp_[static_cast<std::size_t>(k)] = stamp_value_;
          cells.push_back(k);
        }
      }
  }
  return cells;
}

double ellipse_significance(const Ellipse2D& e, const PrimitiveGrid& grid, const SignificanceParams& p) {
  const double perimeter = ellipse_perimeter(e);
  if (!(perimeter > 0) || !std::isfinite(perimeter)) return 0;
  // Samples at most half a cell apart, each looking a cell's half-diagonal
  // further than α1: every primitive within α1 of the curve is visited.
  const double step = 4.0;
  const std::vector<cv::Point2d> samples = sample_ellipse(e, step);
  const ArcLength arc(e);
  std::vector<std::pair<double, double>> arcs;
  const auto& prims = grid.primitives();
  grid.for_each_near(samples, p.max_distance_px + step, [&](int i) {
    const Primitive2D& prim = prims[static_cast<std::size_t>(i)];
    const EllipsePoint q = closest_point_on_ellipse(e, prim.position);
    if (q.distance > p.max_distance_px) return;                                              // eq. (2)
    if (orientation_difference(q.tangent_orientation, prim.orientation) > p.max_angle) return;  // eq. (3)
    const double s = arc.at(q.anomaly) / arc.total() * perimeter;
    arcs.push_back({s - p.patch_diameter_px / 2, s + p.patch_diameter_px / 2});
  });
  if (arcs.empty()) return 0;
  return union_length(arcs, perimeter) / perimeter;
}

double ellipse_significance(const Ellipse2D& e, const std::vector<Primitive2D>& prims, const SignificanceParams& p) {
  const PrimitiveGrid grid(prims);
  return ellipse_significance(e, grid, p);
}

// ---- 2D contours ------------------------------------------------------------------

std::vector<Contour2D> contours_2d(const std::vector<Primitive2D>& prims, const Links& links0, const CircleParams& p) {
  const std::size_t n = prims.size();
  std::vector<std::vector<int>> adj(n);
  for (std::size_t i = 0; i < n && i < links0.size(); ++i)
    for (int j : links0[i])
      if (j >= 0 && static_cast<std::size_t>(j) < n && j != static_cast<int>(i) &&
          orientation_difference(prims[i].orientation, prims[static_cast<std::size_t>(j)].orientation) <=
              p.max_link_turn)
        adj[i].push_back(j);
  auto remove_link = [&](int i, int j) {
    auto& a = adj[static_cast<std::size_t>(i)];
    a.erase(std::remove(a.begin(), a.end(), j), a.end());
    auto& b = adj[static_cast<std::size_t>(j)];
    b.erase(std::remove(b.begin(), b.end(), i), b.end());
  };
  // Junctions: keep the pair of links that continue each other best.
  for (std::size_t i = 0; i < n; ++i) {
    if (adj[i].size() <= 2) continue;
    const auto& a = adj[i];
    double best = 2;
    std::pair<int, int> keep{a[0], a[1]};
    for (std::size_t x = 0; x < a.size(); ++x)
      for (std::size_t y = x + 1; y < a.size(); ++y) {
        const cv::Point2d u = prims[static_cast<std::size_t>(a[x])].position - prims[i].position;
        const cv::Point2d v = prims[static_cast<std::size_t>(a[y])].position - prims[i].position;
        const double cosine = u.dot(v) / (cv::norm(u) * cv::norm(v) + 1e-12);
        if (cosine < best) {
          best = cosine;
          keep = {a[x], a[y]};
        }
      }
    const std::vector<int> old = a;
    for (int j : old)
      if (j != keep.first && j != keep.second) remove_link(static_cast<int>(i), j);
  }
  // Walk the chains (degree <= 2 now): open ones from their ends, then cycles.
  std::vector<char> visited(n, 0);
  std::vector<std::vector<int>> chains;
  auto walk = [&](int start) {
    std::vector<int> chain{start};
    visited[static_cast<std::size_t>(start)] = 1;
    int prev = -1, cur = start;
    for (;;) {
      int next = -1;
      for (int j : adj[static_cast<std::size_t>(cur)])
        if (j != prev && !visited[static_cast<std::size_t>(j)]) {
          next = j;
          break;
        }
      if (next < 0) break;
      visited[static_cast<std::size_t>(next)] = 1;
      chain.push_back(next);
      prev = cur;
      cur = next;
    }
    chains.push_back(std::move(chain));
  };
  for (std::size_t i = 0; i < n; ++i)
    if (!visited[i] && adj[i].size() <= 1) walk(static_cast<int>(i));
  for (std::size_t i = 0; i < n; ++i)
    if (!visited[i]) walk(static_cast<int>(i));

  std::vector<Contour2D> out;
  auto pos = [&](int i) { return prims[static_cast<std::size_t>(i)].position; };
  for (const auto& chain : chains) {
    const std::size_t m = chain.size();
    if (static_cast<int>(m) < p.min_contour_primitives) continue;
    // Sharp turns of the path itself (successive link directions).
    std::vector<char> cut_after(m, 0);
    for (std::size_t k = 1; k + 1 < m; ++k) {
      const cv::Point2d u = pos(chain[k]) - pos(chain[k - 1]), v = pos(chain[k + 1]) - pos(chain[k]);
      const double cosine = u.dot(v) / (cv::norm(u) * cv::norm(v) + 1e-12);
      if (cosine < std::cos(p.max_link_turn)) cut_after[k] = 1;  // k ends one piece, k+1 starts the next
    }
    // Straight runs: windows of W primitives within the tolerance of their TLS line.
    std::vector<char> straight(m, 0);
    const std::size_t W = static_cast<std::size_t>(std::max(3, p.straight_run_primitives));
    for (std::size_t s = 0; s + W <= m; ++s) {
      cv::Point2d mean(0, 0);
      for (std::size_t k = s; k < s + W; ++k) mean += pos(chain[k]);
      mean *= 1.0 / static_cast<double>(W);
      double sxx = 0, sxy = 0, syy = 0;
      for (std::size_t k = s; k < s + W; ++k) {
        const cv::Point2d d = pos(chain[k]) - mean;
        sxx += d.x * d.x;
        sxy += d.x * d.y;
        syy += d.y * d.y;
      }
      const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
      const cv::Point2d normal(-std::sin(theta), std::cos(theta));
      double worst = 0;
      for (std::size_t k = s; k < s + W; ++k) worst = std::max(worst, std::abs((pos(chain[k]) - mean).dot(normal)));
      if (worst <= p.straight_tolerance_px)
        for (std::size_t k = s; k < s + W; ++k) straight[k] = 1;
    }
    std::vector<int> piece;
    auto flush = [&]() {
      if (static_cast<int>(piece.size()) >= p.min_contour_primitives) out.push_back({piece});
      piece.clear();
    };
    for (std::size_t k = 0; k < m; ++k) {
      if (straight[k]) {
        flush();
        continue;
      }
      piece.push_back(chain[k]);
      if (cut_after[k]) flush();
    }
    flush();
  }
  return out;
}

std::vector<std::vector<int>> merge_contours(const std::vector<Contour2D>& contours,
                                             const std::vector<Primitive2D>& prims, const CircleParams& p) {
  const std::size_t n = contours.size();
  const std::size_t limit = static_cast<std::size_t>(std::max(0, p.max_hypotheses));
  std::vector<std::vector<int>> out;
  for (std::size_t i = 0; i < n && out.size() < limit; ++i) out.push_back({static_cast<int>(i)});
  auto end_distance = [&](const Contour2D& a, const Contour2D& b) {
    double best = std::numeric_limits<double>::infinity();
    for (int x : {a.front(), a.back()})
      for (int y : {b.front(), b.back()})
        best = std::min(best, cv::norm(prims[static_cast<std::size_t>(x)].position -
                                       prims[static_cast<std::size_t>(y)].position));
    return best;
  };
  std::vector<std::vector<int>> adj(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (end_distance(contours[i], contours[j]) <= p.merge_distance_px) {
        adj[i].push_back(static_cast<int>(j));
        adj[j].push_back(static_cast<int>(i));
      }
  // Chains of 2..max_merged contours, breadth first so that shorter ones come
  // first; each set once (a path and its reverse, or two paths over one set).
  std::set<std::vector<int>> seen;
  std::vector<std::vector<int>> frontier;
  for (std::size_t i = 0; i < n; ++i) frontier.push_back({static_cast<int>(i)});
  for (int length = 2; length <= p.max_merged && out.size() < limit; ++length) {
    std::vector<std::vector<int>> next;
    for (const auto& path : frontier) {
      for (int j : adj[static_cast<std::size_t>(path.back())]) {
        if (std::find(path.begin(), path.end(), j) != path.end()) continue;
        std::vector<int> grown = path;
        grown.push_back(j);
        std::vector<int> key = grown;
        std::sort(key.begin(), key.end());
        if (!seen.insert(key).second) continue;
        if (out.size() < limit) out.push_back(key);
        next.push_back(std::move(grown));
      }
    }
    frontier = std::move(next);
  }
  return out;
}

std::optional<Ellipse2D> fit_ellipse(const std::vector<cv::Point2d>& pts, const CircleParams& p) {
  if (pts.size() < 5) return std::nullopt;
  std::vector<cv::Point2f> f;
  f.reserve(pts.size());
  for (const auto& q : pts) f.emplace_back(static_cast<float>(q.x), static_cast<float>(q.y));
  cv::RotatedRect r;
  try {
    r = cv::fitEllipseDirect(f);
  } catch (const cv::Exception&) {
    return std::nullopt;
  }
  const Ellipse2D e = ellipse_from_rotated_rect(r);
  if (!std::isfinite(e.centre.x) || !std::isfinite(e.centre.y) || !std::isfinite(e.semi_major) ||
      !std::isfinite(e.semi_minor) || !std::isfinite(e.angle))
    return std::nullopt;
  if (e.semi_minor < p.min_semi_axis_px || e.semi_major > p.max_semi_axis_px) return std::nullopt;
  double sum2 = 0;
  for (const auto& q : pts) sum2 += std::pow(closest_point_on_ellipse(e, q).distance, 2);
  if (std::sqrt(sum2 / static_cast<double>(pts.size())) > p.max_fit_rms_px) return std::nullopt;
  return e;
}

// ---- 3D ------------------------------------------------------------------------------------

std::optional<Plane3D> fit_plane(const std::vector<const Primitive3D*>& points, const cv::Vec3d& towards,
                                 const CircleParams& p) {
  const std::size_t n = points.size();
  if (static_cast<int>(n) < p.min_plane_points) return std::nullopt;
  const double floor2 = p.plane_sigma_floor * p.plane_sigma_floor;
  std::vector<double> w(n);
  std::vector<char> inlier(n, 1);
  for (std::size_t i = 0; i < n; ++i) w[i] = 1 / (points[i]->position_covariance.trace() / 3 + floor2);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();
  for (int pass = 0; pass < std::max(1, p.plane_fit_passes); ++pass) {
    double W = 0;
    centroid.setZero();
    for (std::size_t i = 0; i < n; ++i)
      if (inlier[i]) {
        centroid += w[i] * points[i]->position;
        W += w[i];
      }
    int count = static_cast<int>(std::count(inlier.begin(), inlier.end(), 1));
    if (count < p.min_plane_points || !(W > 0)) return std::nullopt;
    centroid /= W;
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < n; ++i)
      if (inlier[i]) {
        const Eigen::Vector3d d = points[i]->position - centroid;
        S += w[i] * d * d.transpose();
      }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S / W);
    normal = es.eigenvectors().col(0);
    extents = es.eigenvalues().cwiseMax(0).cwiseSqrt();
    // Weights from the variance along the normal; residuals against it.
    for (std::size_t i = 0; i < n; ++i) {
      const double var = normal.dot(points[i]->position_covariance * normal) + floor2;
      w[i] = 1 / var;
      const double r = std::abs(normal.dot(points[i]->position - centroid));
      inlier[i] = r <= std::max(p.plane_outlier_sigmas * std::sqrt(var), p.plane_outlier_floor);
    }
  }
  if (!(extents(1) >= p.min_plane_aspect * extents(2))) return std::nullopt;
  Plane3D plane;
  plane.point = cvv(centroid);
  if (normal.dot(eig(towards) - centroid) < 0) normal = -normal;
  plane.normal = cvv(normal.normalized());
  plane.inliers = static_cast<int>(std::count(inlier.begin(), inlier.end(), 1));
  return plane;
}

std::optional<cv::Vec3d> intersect_ray_with_plane(const render::CameraModel& cam, const cv::Point2d& px,
                                                  const Plane3D& plane) {
  const cv::Vec3d ray_cam = cam.K.inv() * cv::Vec3d(px.x, px.y, 1);
  const cv::Vec3d dir = cam.R_base_cam * ray_cam;
  const double denom = plane.normal.dot(dir);
  if (std::abs(denom) < 1e-9 * cv::norm(dir)) return std::nullopt;
  const double s = plane.normal.dot(plane.point - cam.t_base_cam) / denom;
  if (!(s > 0)) return std::nullopt;
  return cam.t_base_cam + s * dir;
}

std::optional<Circle3D> circle_on_plane(const Ellipse2D& e, const std::vector<cv::Point2d>& contour_pts,
                                        const Plane3D& plane, const render::CameraModel& cam, int centre_iterations) {
  auto centre = intersect_ray_with_plane(cam, e.centre, plane);
  if (!centre) return std::nullopt;
  // The projection of a circle's centre is not the centre of its projected
  // ellipse (perspective moves it towards the nearer half). Move the image
  // point until the plane circle of the current radius projects to an
  // ellipse centred where e is: a fixed point reached in 2-3 steps.
  auto median_radius = [&](const cv::Vec3d& c) {
    std::vector<double> radii;
    radii.reserve(contour_pts.size());
    for (const auto& q : contour_pts)
      if (const auto X = intersect_ray_with_plane(cam, q, plane)) radii.push_back(cv::norm(*X - c));
    if (radii.empty()) return -1.0;
    std::nth_element(radii.begin(), radii.begin() + static_cast<std::ptrdiff_t>(radii.size() / 2), radii.end());
    return radii[radii.size() / 2];
  };
  cv::Point2d image_point = e.centre;
  for (int it = 0; it < centre_iterations; ++it) {
    Circle3D trial;
    trial.centre = *centre;
    trial.normal = plane.normal;
    trial.radius = median_radius(*centre);
    if (!(trial.radius > 0)) break;
    cv::Vec3d ref(1, 0, 0);
    if (std::abs(trial.normal.dot(ref)) > 0.9) ref = cv::Vec3d(0, 1, 0);
    trial.u = ref - ref.dot(trial.normal) * trial.normal;
    trial.u /= cv::norm(trial.u);
    const auto q = project_circle(trial, cam);
    if (!q) break;
    const cv::Point2d shift = conic_centre(*q) - e.centre;
    image_point -= shift;
    const auto moved = intersect_ray_with_plane(cam, image_point, plane);
    if (!moved) break;
    centre = moved;
    if (cv::norm(shift) < 0.01) break;
  }
  Circle3D c;
  c.centre = *centre;
  c.normal = plane.normal;
  c.radius = median_radius(*centre);
  if (!(c.radius > 0)) return std::nullopt;
  cv::Vec3d ref(1, 0, 0);
  if (std::abs(c.normal.dot(ref)) > 0.9) ref = cv::Vec3d(0, 1, 0);
  const cv::Vec3d u = ref - ref.dot(c.normal) * c.normal;
  c.u = u / cv::norm(u);
  return c;
}

std::optional<Conic> project_circle(const Circle3D& circle, const render::CameraModel& cam) {
  std::array<cv::Point2d, 5> pts;
  for (int k = 0; k < 5; ++k) {
    const cv::Vec3d X = circle.point_at(80.0 * k * kPi / 180.0);
    if (render::to_camera(cam, X)[2] <= 0) return std::nullopt;
    pts[static_cast<std::size_t>(k)] = render::project(cam, X);
  }
  const Conic q = conic_through_five_points(pts);
  if (!ellipse_from_conic(q)) return std::nullopt;
  return q;
}

// ---- The detector --------------------------------------------------------------------------

namespace {

struct Hypothesis {
  Ellipse2D ellipse;
  std::vector<int> primitives;  // the merged contour's left primitives
  double significance = 0;
};

double similarity_cost(const Ellipse2D& x, const Ellipse2D& y, const CircleParams& p) {
  const double dc = cv::norm(x.centre - y.centre);
  const double px = ellipse_perimeter(x), py = ellipse_perimeter(y);
  const double dp = std::abs(px - py) / std::max(px, py);
  const double roundness = std::min(1 - x.semi_minor / x.semi_major, 1 - y.semi_minor / y.semi_major);
  const double w = std::min(1.0, roundness / p.round_eccentricity);
  const double dtheta = orientation_difference(x.angle, y.angle);
  const double a = dc / p.similar_centre_px, b = dp / p.similar_perimeter, c = w * dtheta / p.similar_angle;
  return a * a + b * b + c * c;
}

}  // namespace

std::vector<DetectedCircle> detect_circles(const SceneRepresentation& scene, const render::StereoCalibration& calib,
                                           const CircleParams& p, CircleTimings* timings) {
  CircleTimings t;
  const auto start = Clock::now();
  const auto& prims = scene.left;

  auto stage = Clock::now();
  const std::vector<Contour2D> contours = contours_2d(prims, scene.left_links, p);
  t.contours = static_cast<int>(contours.size());
  t.contours_ms = ms_since(stage);

  // §2.1: merged contours and their ellipses.
  stage = Clock::now();
  const std::vector<std::vector<int>> merged = merge_contours(contours, prims, p);
  t.merged = static_cast<int>(merged.size());
  std::vector<Hypothesis> hypotheses;
  for (const auto& set : merged) {
    Hypothesis h;
    for (int c : set)
      h.primitives.insert(h.primitives.end(), contours[static_cast<std::size_t>(c)].primitives.begin(),
                          contours[static_cast<std::size_t>(c)].primitives.end());
    std::vector<cv::Point2d> pts;
    pts.reserve(h.primitives.size());
    for (int i : h.primitives) pts.push_back(prims[static_cast<std::size_t>(i)].position);
    if (const auto e = fit_ellipse(pts, p)) {
      h.ellipse = *e;
      hypotheses.push_back(std::move(h));
    }
  }
  t.fitted = static_cast<int>(hypotheses.size());
  t.hypotheses_ms = ms_since(stage);

  // §2.2: significance over all the left primitives.
  stage = Clock::now();
  const PrimitiveGrid grid(prims);
  std::vector<Hypothesis> verified;
  for (auto& h : hypotheses) {
    h.significance = ellipse_significance(h.ellipse, grid, p.significance);
    if (h.significance > p.min_significance) verified.push_back(std::move(h));
  }
  t.verified = static_cast<int>(verified.size());
  t.verify_ms = ms_since(stage);

  // §2.3: 3D circles on the planes of the contained 3D contours.
  stage = Clock::now();
  std::vector<int> owner_of_left(prims.size(), -1);  // left index -> 3D primitive index
  for (std::size_t k = 0; k < scene.primitives.size(); ++k) {
    const int li = scene.primitives[k].left_index;
    if (li >= 0 && static_cast<std::size_t>(li) < prims.size()) owner_of_left[static_cast<std::size_t>(li)] = static_cast<int>(k);
  }
  const cv::Vec3d camera_centre = calib.left.t_base_cam;
  std::vector<char> in_set(prims.size(), 0);
  std::vector<DetectedCircle> candidates;
  for (const auto& h : verified) {
    for (int i : h.primitives) in_set[static_cast<std::size_t>(i)] = 1;
    std::vector<const Primitive3D*> points;
    for (const auto& contour : scene.contours) {
      int inside = 0;
      for (int k : contour.primitives) {
        const int li = scene.primitives[static_cast<std::size_t>(k)].left_index;
        if (li >= 0 && static_cast<std::size_t>(li) < prims.size() && in_set[static_cast<std::size_t>(li)]) ++inside;
      }
      if (contour.primitives.empty() ||
          inside < p.min_contour_containment * static_cast<double>(contour.primitives.size()))
        continue;
      for (int k : contour.primitives) {
        const int li = scene.primitives[static_cast<std::size_t>(k)].left_index;
        if (li >= 0 && static_cast<std::size_t>(li) < prims.size() && in_set[static_cast<std::size_t>(li)])
          points.push_back(&scene.primitives[static_cast<std::size_t>(k)]);
      }
    }
    for (int i : h.primitives) in_set[static_cast<std::size_t>(i)] = 0;
    const auto plane = fit_plane(points, camera_centre, p);
    if (!plane) continue;
    std::vector<cv::Point2d> pts;
    for (int i : h.primitives) pts.push_back(prims[static_cast<std::size_t>(i)].position);
    const auto circle = circle_on_plane(h.ellipse, pts, *plane, calib.left, p.centre_iterations);
    if (!circle) continue;
    const auto projected = project_circle(*circle, calib.left);
    if (!projected) continue;
    DetectedCircle d;
    d.circle = *circle;
    d.ellipse = h.ellipse;
    d.projected = *projected;
    d.projected_ellipse = *ellipse_from_conic(*projected);
    d.significance_2d = h.significance;
    d.contour_primitives = h.primitives;
    candidates.push_back(std::move(d));
  }
  t.with_3d = static_cast<int>(candidates.size());
  t.circles_3d_ms = ms_since(stage);

  // §2.4: groups of similar ellipses (greedy, most significant 2D hypothesis
  // first as each group's reference), the best projected circle of each.
  stage = Clock::now();
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const DetectedCircle& a, const DetectedCircle& b) { return a.significance_2d > b.significance_2d; });
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    bool placed = false;
    for (auto& g : groups)
      if (similarity_cost(candidates[g.front()].ellipse, candidates[i].ellipse, p) <= 1) {
        g.push_back(i);
        placed = true;
        break;
      }
    if (!placed) groups.push_back({i});
  }
  t.groups = static_cast<int>(groups.size());
  std::vector<DetectedCircle> out;
  for (const auto& g : groups) {
    std::size_t best = g.front();
    for (std::size_t i : g) {
      auto& c = candidates[i];
      c.significance_projected = ellipse_significance(c.projected_ellipse, grid, p.significance);
      if (c.significance_projected > candidates[best].significance_projected) best = i;
    }
    if (candidates[best].significance_projected < p.min_projected_significance) continue;
    DetectedCircle d = candidates[best];
    d.group_size = static_cast<int>(g.size());
    out.push_back(std::move(d));
  }
  std::stable_sort(out.begin(), out.end(), [](const DetectedCircle& a, const DetectedCircle& b) {
    return a.significance_projected > b.significance_projected;
  });
  t.selection_ms = ms_since(stage);
  t.total_ms = ms_since(start);
  if (timings) *timings = t;
  return out;
}

void draw_circles(cv::Mat& bgr, const std::vector<DetectedCircle>& detections, const render::StereoCalibration& calib) {
  constexpr int kShift = 4;
  constexpr double kScale = 1 << kShift;
  for (const auto& d : detections) {
    std::vector<cv::Point> poly;
    bool visible = true;
    for (int k = 0; k < 72 && visible; ++k) {
      const cv::Vec3d X = d.circle.point_at(2 * kPi * k / 72);
      if (render::to_camera(calib.left, X)[2] <= 0) {
        visible = false;
        break;
      }
      const cv::Point2d q = render::project(calib.left, X);
      poly.emplace_back(cvRound(q.x * kScale), cvRound(q.y * kScale));
    }
    if (!visible) continue;
    cv::polylines(bgr, std::vector<std::vector<cv::Point>>{poly}, true, cv::Scalar(255, 255, 255), 2, cv::LINE_AA,
                  kShift);
  }
}

}  // namespace oac::vision
