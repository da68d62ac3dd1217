#include "vision/stereo.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/numeric.hpp"

namespace oac::vision {

namespace {

Eigen::Matrix3d eigen(const cv::Matx33d& m) {
  Eigen::Matrix3d e;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) e(r, c) = m(r, c);
  return e;
}
Eigen::Vector3d eigen(const cv::Vec3d& v) { return {v[0], v[1], v[2]}; }
Eigen::Vector2d eigen(const cv::Point2d& p) { return {p.x, p.y}; }

Eigen::Vector2d direction(double orientation) { return {std::cos(orientation), std::sin(orientation)}; }
Eigen::Vector2d left_normal_of(double orientation) { return {std::sin(orientation), -std::cos(orientation)}; }

// One camera in the base frame, for ray computations.
struct Camera {
  Eigen::Matrix3d K_inv, R_base_cam;  // R: camera -> base
  Eigen::Vector3d centre;
  double focal = 1;
  explicit Camera(const render::CameraModel& cam)
      : K_inv(eigen(cam.K).inverse()), R_base_cam(eigen(cam.R_base_cam)), centre(eigen(cam.t_base_cam)),
        focal(std::min(cam.K(0, 0), cam.K(1, 1))) {}
  // Direction (not unit) of the ray through pixel p, scaled so that its
  // component along the optical axis is 1.
  Eigen::Vector3d ray(const Eigen::Vector2d& p) const { return R_base_cam * (K_inv * Eigen::Vector3d(p.x(), p.y(), 1)); }
  double depth(const Eigen::Vector3d& x) const { return R_base_cam.col(2).dot(x - centre); }
};

// The point nearest both rays c1 + s d1 and c2 + t d2 (midpoint method); the
// rays of a correspondence on its epipolar line meet, so this is their
// intersection. Returns false for parallel rays.
bool triangulate_rays(const Eigen::Vector3d& c1, const Eigen::Vector3d& d1, const Eigen::Vector3d& c2,
                      const Eigen::Vector3d& d2, Eigen::Vector3d& x) {
  const Eigen::Vector3d w = c1 - c2;
  const double a = d1.dot(d1), b = d1.dot(d2), c = d2.dot(d2), d = d1.dot(w), e = d2.dot(w);
  const double den = a * c - b * b;
  if (den <= 1e-14 * a * c) return false;
  const double s = (b * e - c * d) / den, t = (a * e - b * d) / den;
  x = 0.5 * (c1 + s * d1 + c2 + t * d2);
  return true;
}

// The rig's epipolar geometry: F for pixel tests and the angle of an
// epipolar plane about the baseline for indexing.
struct Rig {
  Camera left, right;
  Eigen::Matrix3d F;
  Eigen::Vector3d e1, e2;  // orthonormal, perpendicular to the baseline
  explicit Rig(const render::StereoCalibration& calib)
      : left(calib.left), right(calib.right), F(eigen(fundamental_matrix(calib))) {
    const Eigen::Vector3d b = (right.centre - left.centre).normalized();
    Eigen::Vector3d axis = left.R_base_cam.col(2);
    e1 = (axis - axis.dot(b) * b).normalized();
    e2 = b.cross(e1);
  }
  // Every epipolar plane contains the baseline; the half-plane holding a ray
  // is fixed by the angle of the ray's component perpendicular to it. e1
  // points along the optical axis, so rays in view stay far from the ±pi wrap.
  double plane_angle(const Eigen::Vector3d& ray) const { return std::atan2(ray.dot(e2), ray.dot(e1)); }
  double perpendicular_norm(const Eigen::Vector3d& ray) const { return std::hypot(ray.dot(e1), ray.dot(e2)); }
  // Epipolar line in the right image of a left pixel, normalised so that
  // l·(u, v, 1) is the signed distance in pixels.
  Eigen::Vector3d epipolar_line(const Eigen::Vector2d& left_px) const {
    Eigen::Vector3d l = F * Eigen::Vector3d(left_px.x(), left_px.y(), 1);
    return l / std::hypot(l.x(), l.y());
  }
};

// The correspondence point on epipolar line `l` of the right line through q
// along t: the intersection when the two cross at a usable angle, else the
// foot of q on l. `sin_angle` receives |sin| of the angle between them.
Eigen::Vector2d correspondence_point(const Eigen::Vector3d& l, const Eigen::Vector2d& q, const Eigen::Vector2d& t,
                                     double min_sin, double& sin_angle) {
  const double signed_distance = l.x() * q.x() + l.y() * q.y() + l.z();
  const double rate = l.x() * t.x() + l.y() * t.y();  // d(signed distance)/ds along t
  sin_angle = std::abs(rate);
  if (sin_angle >= min_sin) return q - (signed_distance / rate) * t;
  return q - signed_distance * Eigen::Vector2d(l.x(), l.y());
}

// The normal (base frame) of the plane through a camera centre and the image
// line through p along t.
Eigen::Vector3d line_plane_normal(const Camera& cam, const Eigen::Vector2d& p, const Eigen::Vector2d& t) {
  return cam.ray(p).cross(cam.ray(p + t)).normalized();
}

// Θ from the two back-projected planes ([A] §4); false when they (nearly)
// coincide, which happens for an edge along the epipolar line.
bool plane_intersection(const Eigen::Vector3d& n_left, const Eigen::Vector3d& n_right, Eigen::Vector3d& theta) {
  const Eigen::Vector3d d = n_left.cross(n_right);
  if (d.norm() < 1e-9) return false;
  theta = d.normalized();
  return true;
}

double line_angle_3d(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized()))));
}

}  // namespace

cv::Matx33d fundamental_matrix(const render::StereoCalibration& calib) {
  const cv::Vec3d& T = calib.T;
  const cv::Matx33d T_cross(0, -T[2], T[1], T[2], 0, -T[0], -T[1], T[0], 0);
  return calib.right.K.inv().t() * T_cross * calib.R * calib.left.K.inv();
}

double stereo_similarity(const Primitive2D& a, const Primitive2D& b, const StereoParams& params) {
  double difference = std::abs(a.orientation - b.orientation);  // both in [0, pi)
  const bool flipped = difference > kPi / 2;
  if (flipped) difference = kPi - difference;
  if (difference > params.max_orientation_difference) return 0;
  const double s_orientation = 1.0 - difference / params.max_orientation_difference;

  // Seen along a's direction, b's sides and the sign of its phase swap when
  // its t points the other way (primitives.hpp conventions).
  const double phase_b = flipped ? -b.phase : b.phase;
  const double s_phase = 0.5 * (1.0 + std::cos(a.phase - phase_b));

  const Colour& bl = flipped ? b.colour_right : b.colour_left;
  const Colour& br = flipped ? b.colour_left : b.colour_right;
  const double d_colour = (cv::norm(a.colour_left - bl) + cv::norm(a.colour_middle - b.colour_middle) +
                           cv::norm(a.colour_right - br)) /
                          (3.0 * std::sqrt(3.0));
  const double s_colour = std::max(0.0, 1.0 - d_colour);

  const double weights = params.weight_orientation + params.weight_phase + params.weight_colour;
  if (weights <= 0) return 0;
  return (params.weight_orientation * s_orientation + params.weight_phase * s_phase +
          params.weight_colour * s_colour) /
         weights;
}

std::vector<StereoMatch> match_stereo(const std::vector<Primitive2D>& left, const std::vector<Primitive2D>& right,
                                      const render::StereoCalibration& calib, const StereoParams& params) {
  const Rig rig(calib);
  // Right primitives sorted by the angle of their epipolar plane.
  std::vector<std::pair<double, int>> index(right.size());
  for (std::size_t j = 0; j < right.size(); ++j)
    index[j] = {rig.plane_angle(rig.right.ray(eigen(right[j].position))), static_cast<int>(j)};
  std::sort(index.begin(), index.end());

  const double min_sin = std::sin(params.min_intersection_angle);
  const double reach_px = std::max(params.epipolar_band_px, params.along_edge_px);

  // The best candidate of each left primitive: highest similarity, less a
  // small preference for the right sample nearest the correspondence point
  // (its line is a local model of the edge).
  std::vector<StereoMatch> best(left.size());
  std::vector<double> best_rank(left.size(), -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < left.size(); ++i) {
    const Eigen::Vector2d p = eigen(left[i].position);
    const Eigen::Vector3d ray_left = rig.left.ray(p);
    const double angle = rig.plane_angle(ray_left);
    // A pixel offset δ across the epipolar line turns the plane by at most
    // δ / (f |ray⊥|); 1.5 covers the right camera's slightly different ray.
    const double tolerance = 1.5 * reach_px / (rig.right.focal * rig.perpendicular_norm(ray_left));
    const Eigen::Vector3d l = rig.epipolar_line(p);
    auto it = std::lower_bound(index.begin(), index.end(), std::make_pair(angle - tolerance, -1));
    for (; it != index.end() && it->first <= angle + tolerance; ++it) {
      const int j = it->second;
      const Eigen::Vector2d q = eigen(right[j].position);
      const double distance = std::abs(l.x() * q.x() + l.y() * q.y() + l.z());
      if (distance > reach_px) continue;
      const Eigen::Vector2d t = direction(right[j].orientation);
      double sin_angle = 0;
      const Eigen::Vector2d x = correspondence_point(l, q, t, min_sin, sin_angle);
      // Where the right line crosses the epipolar line at a usable angle the
      // crossing is the correspondence point, and it must lie within
      // along_edge_px of the sample: farther on, the sample's line is an
      // extrapolation of the edge, not a measurement of it (on a curved edge
      // a few degrees from the rows it misplaces the point by pixels of
      // disparity). Else the foot of the sample is, within the band.
      const bool within_band = distance <= params.epipolar_band_px;
      const bool crosses_nearby = sin_angle > 0 && distance / sin_angle <= params.along_edge_px;
      if (sin_angle >= min_sin ? !crosses_nearby : !within_band) continue;
      Eigen::Vector3d X;
      if (!triangulate_rays(rig.left.centre, ray_left, rig.right.centre, rig.right.ray(x), X)) continue;
      const double z_left = rig.left.depth(X);
      if (z_left < params.min_depth || z_left > params.max_depth || rig.right.depth(X) <= 0) continue;
      const double similarity = stereo_similarity(left[i], right[j], params);
      if (similarity < params.min_similarity) continue;
      const double rank = similarity - 0.02 * (x - q).norm() / params.along_edge_px;
      if (rank > best_rank[i]) {
        best_rank[i] = rank;
        best[i] = {static_cast<int>(i), j, left[i].position, cv::Point2d(x.x(), x.y()), similarity};
      }
    }
  }

  std::vector<int> chosen;
  for (std::size_t i = 0; i < left.size(); ++i)
    if (best[i].right >= 0) chosen.push_back(static_cast<int>(i));
  if (params.left_right_consistency) {
    // Uniqueness in the right image: left primitives sampled along one edge
    // may share a right primitive (its line holds all their correspondence
    // points, a sample spacing apart), but two that claim the same place on
    // it conflict; the more similar one keeps it.
    std::stable_sort(chosen.begin(), chosen.end(), [&](int a, int b) {
      return best[a].right != best[b].right ? best[a].right < best[b].right : best[a].similarity > best[b].similarity;
    });
    std::vector<int> kept;
    std::size_t group_start = 0;
    for (std::size_t k = 0; k < chosen.size(); ++k) {
      if (k > 0 && best[chosen[k]].right != best[chosen[k - 1]].right) group_start = kept.size();
      const StereoMatch& m = best[chosen[k]];
      bool conflict = false;
      for (std::size_t g = group_start; g < kept.size() && !conflict; ++g)
        conflict = cv::norm(best[kept[g]].right_point - m.right_point) < params.conflict_distance_px;
      if (!conflict) kept.push_back(chosen[k]);
    }
    chosen.swap(kept);
    std::sort(chosen.begin(), chosen.end());
  }
  std::vector<StereoMatch> matches;
  matches.reserve(chosen.size());
  for (int i : chosen) matches.push_back(best[i]);
  return matches;
}

namespace {

Primitive3D reconstruct_on_rig(const Rig& rig, const StereoMatch& match, const std::vector<Primitive2D>& left,
                               const std::vector<Primitive2D>& right, const StereoParams& params) {
  const Primitive2D& pl = left.at(match.left);
  const Primitive2D& pr = right.at(match.right);
  const Eigen::Vector2d p = eigen(match.left_point), q_right = eigen(pr.position);
  const Eigen::Vector2d t_left = direction(pl.orientation), t_right = direction(pr.orientation);

  Primitive3D out;
  out.left_index = match.left;
  out.right_index = match.right;
  out.match_similarity = match.similarity;
  out.phase = pl.phase;
  out.colour_left = pl.colour_left;
  out.colour_middle = pl.colour_middle;
  out.colour_right = pl.colour_right;
  if (!triangulate_rays(rig.left.centre, rig.left.ray(p), rig.right.centre, rig.right.ray(eigen(match.right_point)),
                        out.position))
    out.position = rig.left.centre + rig.left.ray(p);

  // Position covariance: J diag(σ², σ²) J^T for the across-edge offsets of
  // the left point and of the right line; Λ(left point, right line) is the
  // right line crossed with the epipolar line, triangulated. The intersection
  // is used even where matching took the foot point, so an edge along the
  // epipolar line gets the σ / sin(angle) depth uncertainty it really has.
  auto point_from = [&](const Eigen::Vector2d& left_px, const Eigen::Vector2d& right_line_point, Eigen::Vector3d& X) {
    double sin_angle = 0;
    const Eigen::Vector2d x = correspondence_point(rig.epipolar_line(left_px), right_line_point, t_right, 1e-9, sin_angle);
    return triangulate_rays(rig.left.centre, rig.left.ray(left_px), rig.right.centre, rig.right.ray(x), X);
  };
  const double sigma = params.position_sigma_px;
  const double h = 1e-3;  // px: a finite-difference step well inside the linear range
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  Eigen::Vector3d base, moved;
  if (point_from(p, q_right, base)) {
    if (point_from(p + h * left_normal_of(pl.orientation), q_right, moved)) {
      const Eigen::Vector3d column = (moved - base) * (sigma / h);
      covariance += column * column.transpose();
    }
    if (point_from(p, q_right + h * left_normal_of(pr.orientation), moved)) {
      const Eigen::Vector3d column = (moved - base) * (sigma / h);
      covariance += column * column.transpose();
    }
  }
  out.position_covariance = covariance;

  // Θ: the planes through each camera centre and its 2D line.
  const Eigen::Vector2d q = eigen(match.right_point);
  const Eigen::Vector3d n_left = line_plane_normal(rig.left, p, t_left);
  const Eigen::Vector3d n_right = line_plane_normal(rig.right, q, t_right);
  Eigen::Vector3d theta;
  if (plane_intersection(n_left, n_right, theta)) {
    out.orientation = theta;
    // Angular uncertainty: how far Θ turns when either 2D orientation turns
    // by σ_θ. When the two planes nearly coincide (an edge along the epipolar
    // line) a small turn swings Θ anywhere in them.
    const double s = params.orientation_sigma;
    double variance = 0;
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector3d nl = side == 0 ? line_plane_normal(rig.left, p, direction(pl.orientation + s)) : n_left;
      const Eigen::Vector3d nr = side == 1 ? line_plane_normal(rig.right, q, direction(pr.orientation + s)) : n_right;
      Eigen::Vector3d turned;
      const double delta = plane_intersection(nl, nr, turned) ? line_angle_3d(theta, turned) : kPi / 2;
      variance += delta * delta;
    }
    out.orientation_uncertainty = std::min(kPi / 2, std::sqrt(variance));
  } else {
    // No intersection: the direction in the left plane perpendicular to the
    // viewing ray (the fronto-parallel guess), and no confidence in it.
    out.orientation = n_left.cross(rig.left.ray(p)).normalized();
    out.orientation_uncertainty = kPi / 2;
  }
  return out;
}

}  // namespace

Primitive3D reconstruct_match(const StereoMatch& match, const std::vector<Primitive2D>& left,
                              const std::vector<Primitive2D>& right, const render::StereoCalibration& calib,
                              const StereoParams& params) {
  return reconstruct_on_rig(Rig(calib), match, left, right, params);
}

std::vector<Primitive3D> reconstruct_stereo(const std::vector<Primitive2D>& left,
                                            const std::vector<Primitive2D>& right,
                                            const render::StereoCalibration& calib, const StereoParams& params) {
  const std::vector<StereoMatch> matches = match_stereo(left, right, calib, params);
  std::vector<Primitive3D> out;
  out.reserve(matches.size());
  const Rig rig(calib);
  for (const StereoMatch& m : matches) out.push_back(reconstruct_on_rig(rig, m, left, right, params));
  return out;
}

std::vector<Primitive3D> reconstruct_with_depth(const std::vector<Primitive2D>& left, const cv::Mat& left_depth,
                                                const render::StereoCalibration& calib, const DepthParams& params) {
  CV_Assert(left_depth.type() == CV_32FC1);
  const Camera cam(calib.left);
  const int bins = static_cast<int>(std::floor(params.half_length_px));
  const double reach = params.half_length_px + params.half_width_px;
  std::vector<Primitive3D> out;
  std::vector<double> bin_depth(2 * bins + 1);
  std::vector<Eigen::Vector2d> bin_pixel(2 * bins + 1);
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < left.size(); ++i) {
    const Primitive2D& prim = left[i];
    const Eigen::Vector2d p = eigen(prim.position), t = direction(prim.orientation),
                          n = left_normal_of(prim.orientation);
    std::fill(bin_depth.begin(), bin_depth.end(), std::numeric_limits<double>::infinity());
    const int u0 = std::max(0, static_cast<int>(std::floor(p.x() - reach)));
    const int u1 = std::min(left_depth.cols - 1, static_cast<int>(std::ceil(p.x() + reach)));
    const int v0 = std::max(0, static_cast<int>(std::floor(p.y() - reach)));
    const int v1 = std::min(left_depth.rows - 1, static_cast<int>(std::ceil(p.y() + reach)));
    // In each step along the line, the nearest surface within the strip.
    for (int v = v0; v <= v1; ++v) {
      const float* row = left_depth.ptr<float>(v);
      for (int u = u0; u <= u1; ++u) {
        const double z = row[u];
        if (!(z >= params.min_depth && z <= params.max_depth)) continue;
        const Eigen::Vector2d d = Eigen::Vector2d(u, v) - p;
        const double along = d.dot(t), across = d.dot(n);
        if (std::abs(across) > params.half_width_px) continue;
        const int bin = static_cast<int>(std::lround(along));
        if (bin < -bins || bin > bins) continue;
        if (z < bin_depth[bin + bins]) {
          bin_depth[bin + bins] = z;
          bin_pixel[bin + bins] = Eigen::Vector2d(u, v);
        }
      }
    }
    points.clear();
    for (int b = 0; b < 2 * bins + 1; ++b)
      if (std::isfinite(bin_depth[b])) points.push_back(cam.centre + bin_depth[b] * cam.ray(bin_pixel[b]));
    if (static_cast<int>(points.size()) < params.min_points) continue;

    // 3D line fit (centroid and principal axis) on the largest consensus set
    // of a line through two of the points: a bin whose strip missed the near
    // surface (a staircase silhouette at 45 deg) must not pull the line.
    std::size_t best_count = 0;
    std::vector<char> inlier(points.size(), 0), best_inlier;
    for (std::size_t a = 0; a < points.size(); ++a)
      for (std::size_t b = a + 1; b < points.size(); ++b) {
        const Eigen::Vector3d d = points[b] - points[a];
        if (d.norm() < 1e-9) continue;
        const Eigen::Vector3d unit = d.normalized();
        std::size_t count = 0;
        for (std::size_t k = 0; k < points.size(); ++k) {
          const Eigen::Vector3d v = points[k] - points[a];
          inlier[k] = (v - v.dot(unit) * unit).norm() <= params.outlier_distance;
          count += inlier[k];
        }
        if (count > best_count) {
          best_count = count;
          best_inlier = inlier;
        }
      }
    if (static_cast<int>(best_count) < params.min_points) continue;
    std::size_t kept = 0;
    for (std::size_t k = 0; k < points.size(); ++k)
      if (best_inlier[k]) points[kept++] = points[k];
    points.resize(kept);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& x : points) centroid += x;
    centroid /= static_cast<double>(points.size());
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const auto& x : points) scatter += (x - centroid) * (x - centroid).transpose();
    const Eigen::Vector3d axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(2);
    auto distance_to_line = [&](const Eigen::Vector3d& x) {
      const Eigen::Vector3d d = x - centroid;
      return (d - d.dot(axis) * axis).norm();
    };

    // Λ: the fitted line's point nearest the ray through the primitive.
    const Eigen::Vector3d ray = cam.ray(p).normalized();
    const double cross = axis.cross(ray).norm();
    if (cross < 1e-3) continue;  // the edge points at the camera
    const Eigen::Vector3d w = centroid - cam.centre;
    const double b = axis.dot(ray), e = axis.dot(w), f = ray.dot(w);
    const double s = (b * f - e) / (1 - b * b);  // along the axis from the centroid
    double residual = 0, extent = 0;
    for (const auto& x : points) {
      residual += std::pow(distance_to_line(x), 2);
      extent = std::max(extent, std::abs((x - centroid).dot(axis)));
    }
    residual = std::sqrt(residual / static_cast<double>(points.size()));

    Primitive3D prim3;
    prim3.position = centroid + s * axis;
    prim3.orientation = axis;
    prim3.phase = prim.phase;
    prim3.colour_left = prim.colour_left;
    prim3.colour_middle = prim.colour_middle;
    prim3.colour_right = prim.colour_right;
    prim3.left_index = static_cast<int>(i);
    // A floor of 0.5 mm: the pixel grid's own spacing at ~1 m.
    const double sigma = std::max(residual, 0.0005);
    prim3.position_covariance = sigma * sigma * Eigen::Matrix3d::Identity();
    prim3.orientation_uncertainty = std::atan2(sigma, std::max(extent, 1e-6));
    out.push_back(prim3);
  }
  return out;
}

Links link_primitives_3d(const std::vector<Primitive3D>& primitives, const Links& left_links, const Links& right_links,
                         const Link3DParams& params, const std::vector<char>& near_epipolar) {
  auto flagged = [&](int k) {
    return near_epipolar.empty() || (k < static_cast<int>(near_epipolar.size()) && near_epipolar[k]);
  };
  const int n = static_cast<int>(primitives.size());
  int max_left = -1;
  for (const auto& p : primitives) max_left = std::max(max_left, p.left_index);
  std::vector<int> from_left(static_cast<std::size_t>(max_left + 1), -1);
  for (int i = 0; i < n; ++i)
    if (primitives[i].left_index >= 0) from_left[primitives[i].left_index] = i;

  auto linked = [](const Links& links, int a, int b) {
    if (a < 0 || b < 0 || a >= static_cast<int>(links.size())) return false;
    return std::binary_search(links[a].begin(), links[a].end(), b);
  };
  // Right primitives joined by a chain of at most right_link_hops links
  // (a small breadth-first walk: each primitive has at most two links).
  std::vector<int> ring, next_ring, seen;
  auto linked_within = [&](int a, int b) {
    if (a == b) return true;
    if (a < 0 || b < 0 || a >= static_cast<int>(right_links.size())) return false;
    ring.assign(1, a);
    seen.assign(1, a);
    for (int hop = 1; hop <= params.right_link_hops && !ring.empty(); ++hop) {
      next_ring.clear();
      for (int k : ring) {
        if (k >= static_cast<int>(right_links.size())) continue;
        for (int j : right_links[k]) {
          if (j == b) return true;
          if (std::find(seen.begin(), seen.end(), j) != seen.end()) continue;
          seen.push_back(j);
          next_ring.push_back(j);
        }
      }
      ring.swap(next_ring);
    }
    return false;
  };

  Links out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Primitive3D& a = primitives[i];
    if (a.left_index < 0 || a.left_index >= static_cast<int>(left_links.size())) continue;
    for (int left_j : left_links[a.left_index]) {
      if (left_j > max_left) continue;
      const int j = from_left[left_j];
      if (j <= i) continue;  // each pair once; symmetric below
      const Primitive3D& b = primitives[j];
      bool keep;
      if (a.right_index >= 0 && b.right_index >= 0) {
        // thesis §4.4; two left primitives of one edge may share a right
        // primitive (match_stereo), which links them on the right trivially.
        keep = params.right_link_hops <= 1 || !flagged(i) || !flagged(j)
                   ? a.right_index == b.right_index || linked(right_links, a.right_index, b.right_index)
                   : linked_within(a.right_index, b.right_index);
      } else {
        keep = (a.position - b.position).norm() <= params.max_distance &&
               line_angle_3d(a.orientation, b.orientation) <= params.max_angle;
      }
      if (keep) {
        out[i].push_back(j);
        out[j].push_back(i);
      }
    }
  }
  for (auto& l : out) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  return out;
}

namespace {

// The angle (rad, in [0, pi/2]) between the left image line of `prim` and the
// left epipolar line through its position: the image of the left ray's point
// at unit depth moved along the baseline.
double epipolar_angle_left(const Camera& cam, const Eigen::Matrix3d& K, const Eigen::Vector3d& baseline,
                           const Primitive2D& prim) {
  const Eigen::Vector2d p = eigen(prim.position);
  const Eigen::Vector3d x = cam.ray(p), moved = x + 1e-3 * baseline.normalized();
  const Eigen::Vector3d q = K * (cam.R_base_cam.transpose() * moved);
  const Eigen::Vector2d e = (Eigen::Vector2d(q.x() / q.z(), q.y() / q.z()) - p).normalized();
  const double c = std::abs(e.dot(direction(prim.orientation)));
  return std::acos(std::min(1.0, c));
}

// The near-epipolar refinement of SmoothingParams for primitive `i`: grows
// the neighbourhood along the links over a straight stretch of the left
// image, fits 1/z = a + b s (s: pixels along the fitted 2D line from the
// primitive) by weighted least squares, and writes Θ, Λ and the
// uncertainties. False (nothing written) when the fit has too few points.
bool refine_near_epipolar(int i, std::vector<Primitive3D>& primitives, const std::vector<Eigen::Vector3d>& original,
                          const std::vector<Eigen::Matrix3d>& original_covariance, const Links& links_3d,
                          const std::vector<Primitive2D>& left, const Camera& cam, const SmoothingParams& params) {
  const int n = static_cast<int>(primitives.size());
  auto left_of = [&](int k) -> const Primitive2D* {
    const int l = primitives[k].left_index;
    return l >= 0 && l < static_cast<int>(left.size()) ? &left[l] : nullptr;
  };
  const Primitive2D* start = left_of(i);
  if (!start || primitives[i].right_index < 0) return false;
  const Eigen::Vector2d p0 = eigen(start->position);

  // The 2D line of the stretch: through the centroid of its left positions
  // along their principal axis (the start primitive's own line until there
  // are enough points).
  std::vector<int> members{i};
  Eigen::Vector2d centroid = p0, axis = direction(start->orientation);
  auto refit_2d = [&]() {
    if (members.size() < 3) return;
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (int k : members) c += eigen(left_of(k)->position);
    c /= static_cast<double>(members.size());
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (int k : members) {
      const Eigen::Vector2d d = eigen(left_of(k)->position) - c;
      scatter += d * d.transpose();
    }
    centroid = c;
    axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scatter).eigenvectors().col(1);
  };
  auto off_line_px = [&](const Eigen::Vector2d& q) {
    const Eigen::Vector2d d = q - centroid;
    return std::abs(d.x() * axis.y() - d.y() * axis.x());
  };
  std::vector<char> in(static_cast<std::size_t>(n), 0);
  in[i] = 1;
  std::vector<int> frontier{i}, next;
  for (int depth = 1; depth <= params.epipolar_hops && !frontier.empty(); ++depth) {
    next.clear();
    for (int k : frontier)
      for (int j : links_3d[k]) {
        if (j < 0 || j >= n || in[j]) continue;
        const Primitive2D* other = left_of(j);
        if (!other || primitives[j].right_index < 0) continue;
        double turn = std::abs(other->orientation - start->orientation);
        turn = std::min(turn, kPi - turn);
        if (turn > params.max_turn || off_line_px(eigen(other->position)) > params.straightness_px) continue;
        in[j] = 1;
        next.push_back(j);
      }
    members.insert(members.end(), next.begin(), next.end());
    refit_2d();
    frontier.swap(next);
  }
  if (static_cast<int>(members.size()) < params.epipolar_min_points) return false;
  refit_2d();

  // Inverse depth along the image of a 3D line is affine in the image
  // position (the line lies in a plane not through the centre, and 1/z is
  // affine in (u, v) on a plane).
  const Eigen::Vector3d optical_axis = cam.R_base_cam.col(2);
  struct Sample {
    double s, w, weight;
    int right;
  };
  std::vector<Sample> samples;
  for (int k : members) {
    const double z = optical_axis.dot(original[k] - cam.centre);
    if (z <= 0) continue;
    const double var_z = std::max(optical_axis.dot(original_covariance[k] * optical_axis), 1e-10);
    const double sigma_w = std::sqrt(var_z) / (z * z);
    samples.push_back({(eigen(left_of(k)->position) - p0).dot(axis), 1 / z, 1 / (sigma_w * sigma_w),
                       primitives[k].right_index});
  }
  double a = 0, b = 0, chi2 = 0;
  Eigen::Matrix2d normal_inverse;
  auto fit = [&]() {
    Eigen::Matrix2d N = Eigen::Matrix2d::Zero();
    Eigen::Vector2d r = Eigen::Vector2d::Zero();
    for (const Sample& x : samples) {
      N += x.weight * Eigen::Matrix2d{{1, x.s}, {x.s, x.s * x.s}};
      r += x.weight * Eigen::Vector2d(x.w, x.s * x.w);
    }
    if (std::abs(N.determinant()) < 1e-12 * N(0, 0) * N(1, 1)) return false;
    normal_inverse = N.inverse();
    const Eigen::Vector2d ab = normal_inverse * r;
    a = ab.x();
    b = ab.y();
    chi2 = 0;
    for (const Sample& x : samples) chi2 += x.weight * std::pow(x.w - a - b * x.s, 2);
    return true;
  };
  if (static_cast<int>(samples.size()) < params.epipolar_min_points || !fit()) return false;
  // Mismatches: normalised residuals far beyond a robust scale.
  std::vector<double> normalised;
  for (const Sample& x : samples) normalised.push_back(std::abs(x.w - a - b * x.s) * std::sqrt(x.weight));
  std::vector<double> sorted = normalised;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double limit = params.epipolar_outlier_sigmas * std::max(1.0, 1.4826 * sorted[sorted.size() / 2]);
  std::size_t kept = 0;
  for (std::size_t k = 0; k < samples.size(); ++k)
    if (normalised[k] <= limit) samples[kept++] = samples[k];
  samples.resize(kept);
  if (static_cast<int>(samples.size()) < params.epipolar_min_points || !fit() || a <= 0) return false;

  // Honest uncertainty: the fit's covariance, inflated when the residuals
  // exceed what the carried uncertainties predict, and by the left
  // primitives per distinct right primitive (their errors are shared).
  std::vector<int> rights;
  for (const Sample& x : samples) rights.push_back(x.right);
  std::sort(rights.begin(), rights.end());
  const double distinct = static_cast<double>(std::unique(rights.begin(), rights.end()) - rights.begin());
  const double count = static_cast<double>(samples.size());
  const double inflation = std::max(1.0, chi2 / std::max(1.0, count - 2)) * count / std::max(1.0, distinct);
  const Eigen::Matrix2d covariance = normal_inverse * inflation;

  const Eigen::Vector3d r0 = cam.ray(p0), dr = cam.ray(p0 + axis) - r0;  // ray(p0 + s axis) = r0 + s dr
  auto theta_of = [&](double a_, double b_) { return (dr / a_ - r0 * (b_ / (a_ * a_))).normalized(); };
  const Eigen::Vector3d theta = theta_of(a, b);
  Eigen::Matrix<double, 3, 2> J;
  const double ha = 1e-3 * std::sqrt(covariance(0, 0)), hb = 1e-3 * std::sqrt(covariance(1, 1));
  Eigen::Vector3d da = theta_of(a + ha, b), db = theta_of(a, b + hb);
  if (da.dot(theta) < 0) da = -da;
  if (db.dot(theta) < 0) db = -db;
  J.col(0) = ha > 0 ? Eigen::Vector3d((da - theta) / ha) : Eigen::Vector3d::Zero();
  J.col(1) = hb > 0 ? Eigen::Vector3d((db - theta) / hb) : Eigen::Vector3d::Zero();
  const double angle_variance = (J * covariance * J.transpose()).trace();

  const double z = 1 / a;
  const double sigma_z = std::sqrt(covariance(0, 0)) * z * z;
  const Eigen::Vector3d unit_ray = r0.normalized();
  const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - unit_ray * unit_ray.transpose();
  Primitive3D& out = primitives[i];
  out.position = cam.centre + z * r0;
  out.orientation = theta;
  out.orientation_uncertainty = std::min(kPi / 2, std::sqrt(angle_variance));
  out.position_covariance = sigma_z * sigma_z * r0 * r0.transpose() + across * original_covariance[i] * across;
  return true;
}

}  // namespace

void smooth_along_links(std::vector<Primitive3D>& primitives, const Links& links_3d,
                        const std::vector<Primitive2D>& left, const render::StereoCalibration& calib,
                        const SmoothingParams& params, const Links* near_epipolar_links) {
  const Links& fit_links =
      near_epipolar_links && near_epipolar_links->size() == primitives.size() ? *near_epipolar_links : links_3d;
  const Camera cam(calib.left);
  const Eigen::Matrix3d K = eigen(calib.left.K);
  const Eigen::Vector3d baseline = eigen(calib.right.t_base_cam) - eigen(calib.left.t_base_cam);
  const int n = static_cast<int>(primitives.size());
  std::vector<Eigen::Vector3d> original(static_cast<std::size_t>(n));
  std::vector<Eigen::Matrix3d> original_covariance(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    original[i] = primitives[i].position;
    original_covariance[i] = primitives[i].position_covariance;
  }
  auto left_of = [&](int i) -> const Primitive2D* {
    const int l = primitives[i].left_index;
    return l >= 0 && l < static_cast<int>(left.size()) ? &left[l] : nullptr;
  };

  std::vector<int> hop(static_cast<std::size_t>(n), -1), visited, frontier, next, rights;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i) {
    const Primitive2D* start = left_of(i);
    if (!start || i >= static_cast<int>(links_3d.size())) continue;
    if (params.epipolar_max_angle > 0 && baseline.norm() > 0 &&
        epipolar_angle_left(cam, K, baseline, *start) < params.epipolar_max_angle &&
        refine_near_epipolar(i, primitives, original, original_covariance, fit_links, left, cam, params))
      continue;
    // Breadth-first over the links, `hops` deep, not past a corner.
    visited.assign(1, i);
    hop[i] = 0;
    frontier.assign(1, i);
    for (int depth = 1; depth <= params.hops && !frontier.empty(); ++depth) {
      next.clear();
      for (int k : frontier)
        for (int j : links_3d[k]) {
          if (j < 0 || j >= n || hop[j] >= 0) continue;
          const Primitive2D* other = left_of(j);
          if (!other) continue;
          double turn = std::abs(other->orientation - start->orientation);
          turn = std::min(turn, kPi - turn);
          if (turn > params.max_turn) continue;
          hop[j] = depth;
          visited.push_back(j);
          next.push_back(j);
        }
      frontier.swap(next);
    }
    for (int j : visited) hop[j] = -1;
    if (static_cast<int>(visited.size()) < params.min_points) continue;

    Eigen::Vector3d centroid, axis;
    auto fit = [&]() {
      centroid = Eigen::Vector3d::Zero();
      for (const auto& x : points) centroid += x;
      centroid /= static_cast<double>(points.size());
      Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
      for (const auto& x : points) scatter += (x - centroid) * (x - centroid).transpose();
      axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(2);
    };
    auto off_line = [&](const Eigen::Vector3d& x) {
      const Eigen::Vector3d d = x - centroid;
      return (d - d.dot(axis) * axis).norm();
    };
    points.clear();
    for (int j : visited) points.push_back(original[j]);
    fit();
    std::erase_if(visited, [&](int j) { return off_line(original[j]) > params.outlier_distance; });
    if (static_cast<int>(visited.size()) < params.min_points) continue;
    points.clear();
    for (int j : visited) points.push_back(original[j]);
    fit();

    const Eigen::Vector3d ray = cam.ray(eigen(start->position)).normalized();
    const double b = axis.dot(ray);
    if (1 - b * b < 1e-6) continue;  // the fitted line points at the camera
    const Eigen::Vector3d w = centroid - cam.centre;
    const double s = (b * ray.dot(w) - axis.dot(w)) / (1 - b * b);
    // The slope error two ways, the larger kept: from the scatter about the
    // line, and from the covariance the positions carry (the error of a
    // least-squares slope, sum s^2 var_across / (sum s^2)^2), inflated by
    // the neighbours per distinct right primitive. The scatter alone is not
    // enough near the epipolar line: there neighbours share right samples
    // and their depth errors move together, so a short, smooth but wrong
    // stretch looks certain (measured on the rendered yaw70_tall box, edges
    // under 1 deg from the rows: 0.2 deg stated against 0.7-89 deg errors).
    double residual2 = 0, spread2 = 0, carried2 = 0;
    const Eigen::Matrix3d across_axis = Eigen::Matrix3d::Identity() - axis * axis.transpose();
    rights.clear();
    for (int j : visited) {
      const Eigen::Vector3d& x = original[j];
      const double along = (x - centroid).dot(axis);
      residual2 += std::pow(off_line(x), 2);
      spread2 += along * along;
      carried2 += along * along * (across_axis * original_covariance[j] * across_axis).trace();
      if (primitives[j].right_index >= 0) rights.push_back(primitives[j].right_index);
    }
    std::sort(rights.begin(), rights.end());
    const double distinct_rights =
        std::max<double>(1, static_cast<double>(std::unique(rights.begin(), rights.end()) - rights.begin()));
    const double shared = std::max(1.0, static_cast<double>(rights.size()) / distinct_rights);
    const double dof = std::max<double>(1, static_cast<double>(visited.size()) - 2);
    spread2 = std::max(spread2, 1e-12);
    const double from_scatter = std::atan(std::sqrt(residual2 / dof) / std::sqrt(spread2));
    const double from_carried = std::atan(std::sqrt(shared * carried2) / spread2);
    primitives[i].orientation = axis;
    primitives[i].position = centroid + s * axis;
    primitives[i].orientation_uncertainty = std::max(from_scatter, from_carried);
  }
}

std::vector<char> near_epipolar_flags(const std::vector<Primitive3D>& primitives, const std::vector<Primitive2D>& left,
                                      const render::StereoCalibration& calib, double max_angle) {
  const Camera cam(calib.left);
  const Eigen::Matrix3d K = eigen(calib.left.K);
  const Eigen::Vector3d baseline = eigen(calib.right.t_base_cam) - eigen(calib.left.t_base_cam);
  std::vector<char> flags(primitives.size(), 0);
  if (baseline.norm() <= 0) return flags;
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    const int l = primitives[i].left_index;
    if (l >= 0 && l < static_cast<int>(left.size()))
      flags[i] = epipolar_angle_left(cam, K, baseline, left[l]) < max_angle;
  }
  return flags;
}

std::vector<int> order_contour(const std::vector<int>& members, const std::vector<cv::Point2d>& centres) {
  std::vector<int> order = members;
  if (order.size() < 3) return order;
  auto sort_from = [&](int e0) {
    const cv::Point2d c0 = centres.at(e0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      const cv::Point2d da = centres.at(a) - c0, db = centres.at(b) - c0;
      return da.dot(da) < db.dot(db);
    });
  };
  sort_from(order.front());  // thesis §4.4 step 1: semi-ordered, the farthest element last
  sort_from(order.back());   // step 2: again from that end
  return order;
}

void cut_sharp_turns(Links& links, const std::vector<Primitive3D>& primitives, const std::vector<Primitive2D>& left,
                     double max_turn) {
  auto orientation = [&](int i) {
    const int l = primitives[i].left_index;
    return l >= 0 && l < static_cast<int>(left.size()) ? left[l].orientation : std::nan("");
  };
  for (int i = 0; i < static_cast<int>(links.size()); ++i) {
    auto& l = links[i];
    l.erase(std::remove_if(l.begin(), l.end(),
                           [&](int j) {
                             const double a = orientation(i), b = orientation(j);
                             if (std::isnan(a) || std::isnan(b)) return false;
                             return std::abs(std::remainder(a - b, CV_PI)) > max_turn;
                           }),
            l.end());
  }
}

std::vector<Contour3D> contours_3d(const std::vector<Primitive3D>& primitives, const Links& links,
                                   const std::vector<Primitive2D>& left, int min_size) {
  const int n = static_cast<int>(primitives.size());
  std::vector<cv::Point2d> centres(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int l = primitives[i].left_index;
    centres[i] = l >= 0 && l < static_cast<int>(left.size()) ? left[l].position : cv::Point2d(0, 0);
  }
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  std::vector<Contour3D> contours;
  std::vector<int> stack, members;
  for (int start = 0; start < n; ++start) {
    if (seen[start]) continue;
    members.clear();
    stack.assign(1, start);
    seen[start] = 1;
    while (!stack.empty()) {  // transitivity (thesis §4.4): a connected component
      const int k = stack.back();
      stack.pop_back();
      members.push_back(k);
      if (k >= static_cast<int>(links.size())) continue;
      for (int j : links[k])
        if (j >= 0 && j < n && !seen[j]) {
          seen[j] = 1;
          stack.push_back(j);
        }
    }
    if (static_cast<int>(members.size()) < min_size) continue;
    std::sort(members.begin(), members.end());
    contours.push_back({order_contour(members, centres)});
  }
  return contours;
}

}  // namespace oac::vision
