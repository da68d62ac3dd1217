#pragma once
// The camera path of [C] Fig. 5(j) (docs/boxes.md, "The camera path"): a
// dense cloud from the stereo pair (StereoSGBM, or the true depth buffer in
// the `camera_oracle` input, an oracle mode), the support plane removed and
// the rest clustered per object; the box-face strategy and the experiments
// of [C] run it on the pair they were given.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/choices.hpp"
#include "grasp/box_decomposition.hpp"
#include "harness/experiment.hpp"
#include "render/calibration.hpp"
#include "render/stereo_renderer.hpp"
#include "vision/dense_stereo.hpp"
#include "vision/point_segmentation.hpp"

namespace oac::strategies {

// `camera`: dense stereo on the rendered pair; `camera_oracle`: the true left depth buffer.
enum class CloudInput { camera, camera_oracle };
inline constexpr std::array<Choice<CloudInput>, 2> kCloudInputNames{
    {{"camera", CloudInput::camera}, {"camera_oracle", CloudInput::camera_oracle}}};

// The camera path's settings; its parameters, which every camera-path
// experiment declares (names in docs/boxes.md), are those of `visit`, all but
// `input`, which each experiment declares with its own choices. The defaults
// are the vision library's.
struct CameraPathSettings {
  CloudInput input = CloudInput::camera;
  vision::DenseStereoParams stereo;  // the depth buffer is sampled every stereo.downscale px, the stereo cloud's density
  vision::SegmentationParams segmentation;

  template <class Visitor>
  void visit(Visitor& v) {
    v("stereo_downscale", stereo.downscale,
      {.meaning = "dense stereo: the pair is matched at 1/n of its size (docs/boxes.md)", .source = "ours", .min = 1.0,
       .max = 8.0});
    v("sgbm_block_size", stereo.block_size,
      {.unit = "px", .meaning = "dense stereo: StereoSGBM's matched window (odd, at the matched scale)",
       .source = "ours", .min = 1.0, .max = 21.0});
    v("sgbm_uniqueness", stereo.uniqueness_ratio,
      {.unit = "%", .meaning = "dense stereo: StereoSGBM's uniqueness ratio", .source = "ours", .min = 0.0,
       .max = 100.0});
    v("stereo_min_depth", stereo.min_depth,
      {.unit = "m", .meaning = "nearest depth searched (sets the disparity range)", .source = "ours", .min = 0.1,
       .max = 5.0});
    v("stereo_max_depth", stereo.max_depth,
      {.unit = "m", .meaning = "farthest depth searched", .source = "ours", .min = 0.2, .max = 10.0});
    v("plane_band", segmentation.plane.inlier_distance,
      {.unit = "m", .meaning = "RANSAC inlier band of the support plane", .source = "ours", .min = 0.0005,
       .max = 0.05});
    v("min_height", segmentation.min_height,
      {.unit = "m", .meaning = "height above the fitted plane below which points belong to it", .source = "ours",
       .min = 0.0, .max = 0.1});
    v("cluster_voxel", segmentation.clusters.voxel_size,
      {.unit = "m", .meaning = "voxel edge of the connected-component clustering", .source = "ours", .min = 0.001,
       .max = 0.1});
    v("outlier_radius", segmentation.outlier_radius,
      {.unit = "m", .meaning = "radius of the per-cluster outlier filter", .source = "ours", .min = 0.0005,
       .max = 0.05});
    v("outlier_min_neighbours", segmentation.outlier_min_neighbours,
      {.meaning = "a cluster point needs this many others within outlier_radius (0: no filter)", .source = "ours",
       .min = 0.0, .max = 1000.0});
    v("max_disparity_gradient", stereo.max_disparity_gradient,
      {.unit = "px/px", .meaning = "dense stereo: a steeper disparity (a depth edge) drops the pixel (0: keep all)",
       .source = "ours", .min = 0.0, .max = 10.0});
    v("min_texture", stereo.min_texture,
      {.meaning = "dense stereo: texture validation, the grey-level std. dev. a pixel's window needs (0: off)",
       .source = "ours", .min = 0.0, .max = 100.0});
    v("cluster_min_points", segmentation.clusters.min_points,
      {.meaning = "clusters with fewer points are dropped as noise", .source = "ours", .min = 1.0, .max = 100000.0});
  }

  // StereoSGBM needs an odd window (a file with an even one is bad input);
  // dense stereo's nearest depth searched must lie before its farthest.
  void check(std::vector<harness::ParamProblem>& problems) const {
    if (stereo.block_size % 2 == 0) problems.push_back({"sgbm_block_size", "StereoSGBM needs an odd window"});
    if (input == CloudInput::camera && stereo.min_depth >= stereo.max_depth)
      problems.push_back({"stereo_min_depth", "must be less than stereo_max_depth"});
  }
};

struct CameraObjects {
  vision::DenseCloud cloud;
  vision::SegmentedScene scene;
  double cloud_ms = 0, segment_ms = 0;   // wall time
  cv::Mat left;                          // the left image it saw (BGR)
};

// Runs the path on a rendered pair (`frame`'s depth buffers are read only
// under camera_oracle); `plane_seed` seeds the support plane's RANSAC.
CameraObjects perceive_objects(const render::StereoFrame& frame, const render::StereoCalibration& calib,
                               const CameraPathSettings& s, std::uint64_t plane_seed);

// A box as JSON: centre, half extents, axes (rows are the box axes).
nlohmann::json box_json(const grasp::OrientedBox& b);

// The left image with each cluster's points in its colour and its leaf boxes'
// edges: the analogue of [C] Fig. 5(j).
cv::Mat cluster_picture(const cv::Mat& left, const render::CameraModel& cam,
                        const std::vector<std::vector<Eigen::Vector3d>>& clusters, const std::vector<grasp::BoxTree>& trees);

}  // namespace oac::strategies
