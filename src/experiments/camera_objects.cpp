#include "experiments/camera_objects.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "experiments/session.hpp"
#include "experiments/trial_rendering.hpp"
#include "grasp/point_cloud.hpp"
#include "render/stereo_renderer.hpp"

namespace oac::experiments {

using harness::ParamKind;

CloudInput cloud_input_from(const std::string& name) {
  if (name == "camera") return CloudInput::camera;
  if (name == "camera_oracle") return CloudInput::camera_oracle;
  throw std::invalid_argument("unknown camera input '" + name + "'");
}

std::vector<harness::ParamDecl> camera_path_param_decls() {
  const vision::DenseStereoParams st;
  const vision::SegmentationParams sg;
  return {
      {"stereo_downscale", ParamKind::Integer, static_cast<double>(st.downscale),
       "", "dense stereo: the pair is matched at 1/n of its size (docs/boxes.md)", "ours", 1.0, 8.0, {}},
      {"sgbm_block_size", ParamKind::Integer, static_cast<double>(st.block_size),
       "px", "dense stereo: StereoSGBM's matched window (odd, at the matched scale)", "ours", 1.0, 21.0, {}},
      {"sgbm_uniqueness", ParamKind::Integer, static_cast<double>(st.uniqueness_ratio),
       "%", "dense stereo: StereoSGBM's uniqueness ratio", "ours", 0.0, 100.0, {}},
      {"stereo_min_depth", ParamKind::Number, st.min_depth,
       "m", "nearest depth searched (sets the disparity range)",
       "ours", 0.1, 5.0, {}},
      {"stereo_max_depth", ParamKind::Number, st.max_depth, "m", "farthest depth searched", "ours", 0.2, 10.0, {}},
      {"plane_band", ParamKind::Number, sg.plane.inlier_distance,
       "m", "RANSAC inlier band of the support plane",
       "ours", 0.0005, 0.05, {}},
      {"min_height", ParamKind::Number, sg.min_height,
       "m", "height above the fitted plane below which points belong to it",
       "ours", 0.0, 0.1, {}},
      {"cluster_voxel", ParamKind::Number, sg.clusters.voxel_size,
       "m", "voxel edge of the connected-component clustering",
       "ours", 0.001, 0.1, {}},
      {"outlier_radius", ParamKind::Number, sg.outlier_radius,
       "m", "radius of the per-cluster outlier filter",
       "ours", 0.0005, 0.05, {}},
      {"outlier_min_neighbours", ParamKind::Integer, static_cast<double>(sg.outlier_min_neighbours),
       "", "a cluster point needs this many others within outlier_radius (0: no filter)", "ours", 0.0, 1000.0, {}},
      {"max_disparity_gradient", ParamKind::Number, st.max_disparity_gradient,
       "px/px", "dense stereo: a steeper disparity (a depth edge) drops the pixel (0: keep all)",
       "ours", 0.0, 10.0, {}},
      {"min_texture", ParamKind::Number, st.min_texture,
       "", "dense stereo: texture validation, the grey-level std. dev. a pixel's window needs (0: off)",
       "ours", 0.0, 100.0, {}},
      {"cluster_min_points", ParamKind::Integer, static_cast<double>(sg.clusters.min_points),
       "", "clusters with fewer points are dropped as noise", "ours", 1.0, 100000.0, {}},
  };
}

CameraPathSettings camera_path_settings(const harness::Params& p) {
  CameraPathSettings s;
  s.input = cloud_input_from(p.str("input"));
  s.stereo.downscale = p.integer("stereo_downscale");
  s.stereo.block_size = p.integer("sgbm_block_size");
  if (s.stereo.block_size % 2 == 0) throw std::invalid_argument("sgbm_block_size must be odd");
  s.stereo.uniqueness_ratio = p.integer("sgbm_uniqueness");
  s.stereo.min_depth = p.num("stereo_min_depth");
  s.stereo.max_depth = p.num("stereo_max_depth");
  s.oracle_stride = s.stereo.downscale;
  s.segmentation.plane.inlier_distance = p.num("plane_band");
  s.segmentation.min_height = p.num("min_height");
  s.segmentation.clusters.voxel_size = p.num("cluster_voxel");
  s.segmentation.outlier_radius = p.num("outlier_radius");
  s.segmentation.outlier_min_neighbours = p.integer("outlier_min_neighbours");
  s.stereo.max_disparity_gradient = p.num("max_disparity_gradient");
  s.stereo.min_texture = p.num("min_texture");
  s.segmentation.clusters.min_points = static_cast<std::size_t>(p.integer("cluster_min_points"));
  return s;
}

CameraObjects perceive_objects(harness::TrialContext& ctx, const CameraPathSettings& s) {
  CameraObjects out;
  auto& renderer = trial_renderer(ctx);
  const render::StereoFrame frame = renderer.render(ctx.data);
  const render::StereoCalibration calib = renderer.calibration(ctx.data);
  out.left = frame.left.clone();
  out.cloud = s.input == CloudInput::camera ? vision::dense_stereo_cloud(frame, calib, s.stereo)
                                            : vision::depth_buffer_cloud(frame, calib.left, s.oracle_stride, s.stereo.max_depth);
  out.cloud_ms = out.cloud.ms;
  const auto t0 = std::chrono::steady_clock::now();
  vision::SegmentationParams seg = s.segmentation;
  seg.plane.seed = stream_seed(ctx.seed, label_hash("support_plane"));
  out.scene = vision::segment_objects(out.cloud.points, seg);
  out.segment_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::vector<TrueObject> true_objects(const harness::TrialContext& ctx) {
  std::vector<TrueObject> out;
  const auto& wc = ctx.workcell;
  for (std::size_t i = 0; i < wc.objects.size(); ++i) {
    const int body = wc.object_body[i];
    const grasp::TriangleMesh mesh = grasp::body_surface(ctx.model(), ctx.data, body);
    const Eigen::Isometry3d pose = body_pose(ctx.data, body);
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

nlohmann::json box_json(const grasp::OrientedBox& b) {
  return {{"centre", {b.center.x(), b.center.y(), b.center.z()}},
          {"half_extents", {b.half_extents.x(), b.half_extents.y(), b.half_extents.z()}},
          {"axes", {{b.rotation(0, 0), b.rotation(1, 0), b.rotation(2, 0)},
                    {b.rotation(0, 1), b.rotation(1, 1), b.rotation(2, 1)},
                    {b.rotation(0, 2), b.rotation(1, 2), b.rotation(2, 2)}}}};
}

// The left image with each cluster's points in its colour and its leaf boxes'
// edges: the analogue of [C] Fig. 5(j).
cv::Mat cluster_picture(const cv::Mat& left, const render::CameraModel& cam,
                        const std::vector<std::vector<Eigen::Vector3d>>& clusters, const std::vector<grasp::BoxTree>& trees) {
  cv::Mat img = left.clone();
  static const cv::Scalar palette[] = {{60, 60, 255}, {60, 255, 60}, {255, 80, 80}, {0, 255, 255}, {255, 0, 255}, {255, 255, 0}};
  auto px = [&](const Eigen::Vector3d& p) { return render::project(cam, cv::Vec3d(p.x(), p.y(), p.z())); };
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    const cv::Scalar colour = palette[c % 6];
    for (const auto& p : clusters[c]) cv::circle(img, px(p), 1, colour, cv::FILLED);
    for (int leaf : trees[c].leaves()) {
      const auto k = trees[c].nodes[static_cast<std::size_t>(leaf)].box.corners();
      for (int i = 0; i < 8; ++i)
        for (int j = i + 1; j < 8; ++j)
          if (__builtin_popcount(static_cast<unsigned>(i ^ j)) == 1) cv::line(img, px(k[i]), px(k[j]), {255, 255, 255}, 1, cv::LINE_AA);
    }
  }
  return img;
}

}  // namespace oac::experiments
