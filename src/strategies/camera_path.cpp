#include "strategies/camera_path.hpp"

#include <opencv2/imgproc.hpp>

#include <chrono>

namespace oac::strategies {

CameraObjects perceive_objects(const render::StereoFrame& frame, const render::StereoCalibration& calib,
                               const CameraPathSettings& s, std::uint64_t plane_seed) {
  CameraObjects out;
  out.left = frame.left.clone();
  out.cloud = s.input == CloudInput::camera ? vision::dense_stereo_cloud(frame, calib, s.stereo)
                                            : vision::depth_buffer_cloud(frame, calib.left, s.stereo.downscale, s.stereo.max_depth);
  out.cloud_ms = out.cloud.ms;
  const auto t0 = std::chrono::steady_clock::now();
  vision::SegmentationParams seg = s.segmentation;
  seg.plane.seed = plane_seed;
  out.scene = vision::segment_objects(out.cloud.points, seg);
  out.segment_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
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

}  // namespace oac::strategies
