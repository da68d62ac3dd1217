#include "strategies/cycle_views.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "vision/draw.hpp"

namespace oac::strategies {

std::vector<Eigen::Vector3d> perceived_contour_points(const vision::SceneRepresentation& scene,
                                                      const grasp::RegionOfInterest& roi) {
  std::vector<Eigen::Vector3d> points;
  for (const auto& contour : scene.contours)
    for (int i : contour.primitives)
      if (roi.contains(scene.primitives[i].position)) points.push_back(scene.primitives[i].position);
  return points;
}

cv::Point2d project_or_nan(const render::CameraModel& cam, const Eigen::Vector3d& p) {
  const cv::Vec3d q(p.x(), p.y(), p.z());
  if (render::to_camera(cam, q)[2] <= 0) return {std::nan(""), std::nan("")};
  return render::project(cam, q);
}

void draw_hypotheses(cv::Mat& img, const render::CameraModel& cam, const std::vector<grasp::GraspHypothesis>& chosen,
                     cv::Scalar colour) {
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    const auto& g = chosen[i];
    const Eigen::Vector3d x = g.tcp.linear().col(0), c = g.tcp.translation();
    const double half = std::max(g.initial_opening, 0.01) / 2;
    vision::draw_grasp(img,
                       {project_or_nan(cam, c + half * x), project_or_nan(cam, c - half * x),
                        project_or_nan(cam, c - 0.04 * g.tcp.linear().col(2))},
                       colour, std::to_string(i + 1) + " " + g.label);
  }
}

}  // namespace oac::strategies
