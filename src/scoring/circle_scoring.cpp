#include "scoring/circle_scoring.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <Eigen/Geometry>

namespace oac::scoring {

namespace {

Eigen::Vector3d to_eigen(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

// Whether the camera sees the base-frame point: its depth matches the depth
// buffer within `tolerance` at its pixel or a neighbour (a thin rim edge
// falls between pixels).
bool seen(const render::CameraModel& cam, const cv::Mat& depth, const Eigen::Vector3d& p, double tolerance) {
  const cv::Vec3d q(p.x(), p.y(), p.z());
  const double z = render::to_camera(cam, q)[2];
  if (z <= 0) return false;
  const cv::Point2d px = render::project(cam, q);
  const int u = static_cast<int>(std::lround(px.x)), v = static_cast<int>(std::lround(px.y));
  for (int dv = -1; dv <= 1; ++dv)
    for (int du = -1; du <= 1; ++du) {
      const int x = u + du, y = v + dv;
      if (x < 0 || y < 0 || x >= depth.cols || y >= depth.rows) continue;
      if (std::abs(depth.at<float>(y, x) - z) < tolerance) return true;
    }
  return false;
}

}  // namespace

std::vector<TrueCircle> true_circles(const sim::Workcell& wc, const mjData* d, const render::StereoCalibration& calib,
                                     const cv::Mat& left_depth) {
  std::vector<TrueCircle> out;
  for (std::size_t i = 0; i < wc.objects.size(); ++i) {
    const auto* type = sim::find_object_type(wc.objects[i].type);
    if (!type || !type->circles) continue;
    const int body = wc.object_body[i];
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * body);
    const Eigen::Map<const Eigen::Vector3d> origin(d->xpos + 3 * body);
    for (const auto& c : type->circles(wc.objects[i])) {
      TrueCircle t;
      t.object = wc.objects[i].name;
      t.name = c.name;
      t.centre = origin + R * to_eigen(c.centre);
      t.normal = (R * to_eigen(c.normal)).normalized();
      t.outer_radius = c.outer_radius;
      t.inner_radius = c.inner_radius;
      t.brim = c.brim;
      t.tilt_deg = std::acos(std::clamp(t.normal.z(), -1.0, 1.0)) * 180 / M_PI;
      if (!left_depth.empty()) {
        const Eigen::Vector3d u = t.normal.unitOrthogonal(), w = t.normal.cross(u);
        constexpr int kSamples = 72;
        int visible = 0;
        for (int k = 0; k < kSamples; ++k) {
          const double a = 2 * M_PI * k / kSamples;
          visible += seen(calib.left, left_depth, t.centre + t.outer_radius * (std::cos(a) * u + std::sin(a) * w), 0.008);
        }
        t.visible_fraction = static_cast<double>(visible) / kSamples;
      }
      out.push_back(std::move(t));
    }
  }
  return out;
}

CircleScore score_circles(const std::vector<TrueCircle>& truth, const std::vector<CircleEstimate>& detections,
                          const CircleMatchParams& p) {
  CircleScore s;
  s.detections.assign(detections.size(), {});
  s.detection_of_truth.assign(truth.size(), -1);
  auto errors = [&](const TrueCircle& t, const CircleEstimate& e) {
    CircleMatch m;
    m.centre_error = (t.centre - e.centre).norm();
    m.radius_error = std::min(std::abs(e.radius - t.outer_radius), std::abs(e.radius - t.inner_radius));
    const double c = std::abs(t.normal.dot(e.normal.normalized()));
    m.normal_error_deg = std::acos(std::clamp(c, 0.0, 1.0)) * 180 / M_PI;
    return m;
  };
  // Every admissible (truth, detection) pair, closest centres first.
  std::vector<std::tuple<double, std::size_t, std::size_t>> candidates;
  for (std::size_t ti = 0; ti < truth.size(); ++ti)
    for (std::size_t di = 0; di < detections.size(); ++di) {
      const auto m = errors(truth[ti], detections[di]);
      if (m.centre_error <= p.max_centre_distance && m.radius_error <= p.max_radius_difference &&
          m.normal_error_deg <= p.max_normal_angle_deg)
        candidates.emplace_back(m.centre_error, di, ti);
    }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });
  for (const auto& [distance, di, ti] : candidates) {
    if (s.detections[di].truth >= 0 || s.detection_of_truth[ti] >= 0) continue;
    s.detections[di] = errors(truth[ti], detections[di]);
    s.detections[di].truth = static_cast<int>(ti);
    s.detection_of_truth[ti] = static_cast<int>(di);
  }
  for (std::size_t ti = 0; ti < truth.size(); ++ti)
    if (truth[ti].brim && truth[ti].visible_fraction >= p.min_visible_fraction) {
      ++s.visible_brims;
      if (s.detection_of_truth[ti] >= 0) ++s.detected_brims;
    }
  std::vector<bool> admissible(detections.size(), false);
  for (const auto& c : candidates) admissible[std::get<1>(c)] = true;
  for (std::size_t di = 0; di < detections.size(); ++di)
    if (s.detections[di].truth < 0) (admissible[di] ? s.duplicates : s.false_circles) += 1;
  return s;
}

}  // namespace oac::scoring
