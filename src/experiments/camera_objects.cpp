#include "experiments/camera_objects.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "skills/session.hpp"
#include "skills/trial_rendering.hpp"
#include "grasp/point_cloud.hpp"
#include "render/stereo_renderer.hpp"

namespace oac::experiments {

strategies::CameraObjects perceive_objects(harness::TrialContext& ctx, const strategies::CameraPathSettings& s) {
  auto& renderer = skills::trial_renderer(ctx);
  const render::StereoFrame frame = renderer.render(ctx.data);
  return strategies::perceive_objects(frame, renderer.calibration(ctx.data), s,
                                      stream_seed(ctx.seed, label_hash("support_plane")));
}

std::vector<TrueObject> true_objects(const harness::TrialContext& ctx) {
  std::vector<TrueObject> out;
  const auto& wc = ctx.workcell;
  for (std::size_t i = 0; i < wc.objects.size(); ++i) {
    const int body = wc.object_body[i];
    const grasp::TriangleMesh mesh = grasp::body_surface(ctx.model(), ctx.data, body);
    const Eigen::Isometry3d pose = skills::body_pose(ctx.data, body);
    TrueObject t;
    t.name = wc.objects[i].name;
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const auto& p : grasp::sample_surface(mesh, 3000, 7 + i)) {
      t.surface.push_back(pose * p);
      lo = lo.cwiseMin(t.surface.back());
      hi = hi.cwiseMax(t.surface.back());
    }
    t.centre = (lo + hi) / 2;
    out.push_back(std::move(t));
  }
  return out;
}

nlohmann::json SceneScore::to_json() const {
  nlohmann::json cl = nlohmann::json::array();
  for (const auto& c : clusters)
    cl.push_back({{"object", c.object}, {"distance_to_surface_mm", c.distance_to_surface * 1e3},
                  {"centre_error_mm", c.centre_error * 1e3}});
  return {{"clusters", cl},        {"objects", objects},   {"objects_found", objects_found},
          {"split_objects", split_objects}, {"merged_clusters", merged_clusters}, {"spurious_clusters", spurious_clusters}};
}

SceneScore score_clusters(const std::vector<std::vector<Eigen::Vector3d>>& clusters,
                          const std::vector<grasp::OrientedBox>& root_boxes, const std::vector<TrueObject>& truth,
                          const vision::WorkspaceBox& workspace, double spurious_distance) {
  SceneScore score;
  std::vector<int> clusters_of(truth.size(), 0);
  for (const auto& t : truth)
    if (workspace.contains(t.centre)) ++score.objects;
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    // Nearest object per point (brute force over the samples: a few thousand each).
    std::vector<int> votes(truth.size(), 0);
    std::vector<std::vector<double>> dist(truth.size());
    for (const auto& p : clusters[c]) {
      int best = -1;
      double best_d = std::numeric_limits<double>::infinity();
      for (std::size_t o = 0; o < truth.size(); ++o) {
        double d2 = std::numeric_limits<double>::infinity();
        for (const auto& q : truth[o].surface) d2 = std::min(d2, (p - q).squaredNorm());
        dist[o].push_back(std::sqrt(d2));
        if (d2 < best_d) best_d = d2, best = static_cast<int>(o);
      }
      if (best >= 0 && std::sqrt(best_d) < spurious_distance) ++votes[best];
    }
    ClusterScore cs;
    const auto top = std::max_element(votes.begin(), votes.end());
    int holders = 0;
    for (int v : votes)
      if (v > static_cast<int>(0.1 * static_cast<double>(clusters[c].size()))) ++holders;
    if (holders > 1) ++score.merged_clusters;
    if (top == votes.end() || *top == 0 || *top < static_cast<int>(0.5 * static_cast<double>(clusters[c].size()))) {
      ++score.spurious_clusters;
    } else {
      cs.object = static_cast<int>(top - votes.begin());
      auto d = dist[cs.object];
      std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
      cs.distance_to_surface = d[d.size() / 2];
      if (c < root_boxes.size()) cs.centre_error = (root_boxes[c].center - truth[cs.object].centre).norm();
      ++clusters_of[cs.object];
    }
    score.clusters.push_back(cs);
  }
  for (int n : clusters_of) {
    if (n > 0) ++score.objects_found;
    if (n > 1) ++score.split_objects;
  }
  return score;
}

}  // namespace oac::experiments
