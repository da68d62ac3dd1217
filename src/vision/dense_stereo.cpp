#include "vision/dense_stereo.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace oac::vision {

namespace {

// Intrinsics of an image shrunk by `s`: pixel centres at integers (OpenCV), so
// the principal point maps as (c + 1/2) / s - 1/2.
cv::Matx33d scaled_intrinsics(const cv::Matx33d& K, double s) {
  cv::Matx33d k = K;
  k(0, 0) /= s;
  k(1, 1) /= s;
  k(0, 2) = (K(0, 2) + 0.5) / s - 0.5;
  k(1, 2) = (K(1, 2) + 0.5) / s - 0.5;
  return k;
}

Eigen::Vector3d to_base(const render::CameraModel& cam, const cv::Vec3d& p_cam) {
  const cv::Vec3d b = cam.R_base_cam * p_cam + cam.t_base_cam;
  return {b[0], b[1], b[2]};
}

}  // namespace

DenseCloud dense_stereo_cloud(const render::StereoFrame& frame, const render::StereoCalibration& calib,
                              const DenseStereoParams& params) {
  if (frame.left.empty() || frame.right.empty()) throw std::invalid_argument("dense_stereo_cloud: empty images");
  if (params.downscale < 1 || params.block_size < 1 || params.block_size % 2 == 0 || params.pixel_stride < 1)
    throw std::invalid_argument("dense_stereo_cloud: downscale, pixel_stride >= 1 and an odd block_size needed");
  if (!(params.min_depth > 0 && params.max_depth > params.min_depth))
    throw std::invalid_argument("dense_stereo_cloud: 0 < min_depth < max_depth needed");
  const auto t0 = std::chrono::steady_clock::now();
  const double s = params.downscale;
  cv::Mat left = frame.left, right = frame.right;
  if (params.downscale > 1) {
    const cv::Size small(frame.left.cols / params.downscale, frame.left.rows / params.downscale);
    cv::resize(frame.left, left, small, 0, 0, cv::INTER_AREA);
    cv::resize(frame.right, right, small, 0, 0, cv::INTER_AREA);
  }
  const cv::Size size = left.size();
  const cv::Matx33d K1 = scaled_intrinsics(calib.left.K, s), K2 = scaled_intrinsics(calib.right.K, s);

  // Rectification from the calibration (for the simulated parallel rig it is
  // close to the identity, but a rotated or verged rig is handled the same way).
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(cv::Mat(K1), cv::Mat(calib.left.D), cv::Mat(K2), cv::Mat(calib.right.D), size, cv::Mat(calib.R),
                    cv::Mat(calib.T), R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0, size);
  cv::Mat map1x, map1y, map2x, map2y, left_rect, right_rect;
  cv::initUndistortRectifyMap(cv::Mat(K1), cv::Mat(calib.left.D), R1, P1, size, CV_32FC1, map1x, map1y);
  cv::initUndistortRectifyMap(cv::Mat(K2), cv::Mat(calib.right.D), R2, P2, size, CV_32FC1, map2x, map2y);
  cv::remap(left, left_rect, map1x, map1y, cv::INTER_LINEAR);
  cv::remap(right, right_rect, map2x, map2y, cv::INTER_LINEAR);

  // Disparity range from the depth range: d = f B / Z (f of the rectified pair).
  const double f = P1.at<double>(0, 0);
  const double baseline = std::abs(P2.at<double>(0, 3)) / P2.at<double>(0, 0);
  DenseCloud out;
  out.min_disparity = static_cast<int>(std::floor(f * baseline / params.max_depth));
  const int d_max = static_cast<int>(std::ceil(f * baseline / params.min_depth));
  out.num_disparities = ((d_max - out.min_disparity + 15) / 16) * 16;

  cv::Mat left_match = left_rect, right_match = right_rect;
  if (!params.colour) {
    cv::cvtColor(left_rect, left_match, cv::COLOR_BGR2GRAY);
    cv::cvtColor(right_rect, right_match, cv::COLOR_BGR2GRAY);
  }
  const int channels = left_match.channels();
  const int area = params.block_size * params.block_size;
  auto sgbm = cv::StereoSGBM::create(out.min_disparity, out.num_disparities, params.block_size,
                                     params.p1_per_pixel * channels * area, params.p2_per_pixel * channels * area,
                                     params.disp12_max_diff, params.pre_filter_cap, params.uniqueness_ratio,
                                     params.speckle_window, params.speckle_range, params.mode);
  cv::Mat disparity16;
  sgbm->compute(left_match, right_match, disparity16);
  disparity16.convertTo(out.disparity, CV_32F, 1.0 / 16.0);

  cv::Mat texture;
  if (params.min_texture > 0) {
    cv::Mat grey, grey_f, mean, mean_sq;
    if (left_rect.channels() == 3) cv::cvtColor(left_rect, grey, cv::COLOR_BGR2GRAY);
    else grey = left_rect;
    grey.convertTo(grey_f, CV_32F);
    const cv::Size w(params.texture_window, params.texture_window);
    cv::blur(grey_f, mean, w);
    cv::blur(grey_f.mul(grey_f), mean_sq, w);
    texture = mean_sq - mean.mul(mean);  // variance
  }
  const double min_variance = params.min_texture * params.min_texture;

  // Reproject: [X Y Z W]^T = Q [u v d 1]^T in the rectified left frame, then
  // R1^T into the left camera frame and the camera pose into the base frame.
  const cv::Matx44d Qm(Q);
  const cv::Matx33d R1t = cv::Matx33d(R1).t();
  std::size_t valid = 0;
  const cv::Mat& disp = out.disparity;
  auto is_valid = [&](int v, int u) {
    const float d = disp.at<float>(v, u);
    return d >= out.min_disparity && d > 0;
  };
  // On a depth edge: a neighbour missing, or the central difference too steep.
  auto on_edge = [&](int v, int u) {
    if (params.max_disparity_gradient <= 0) return false;
    if (v == 0 || u == 0 || v + 1 == disp.rows || u + 1 == disp.cols) return true;
    if (!is_valid(v, u - 1) || !is_valid(v, u + 1) || !is_valid(v - 1, u) || !is_valid(v + 1, u)) return true;
    const double gu = 0.5 * (disp.at<float>(v, u + 1) - disp.at<float>(v, u - 1));
    const double gv = 0.5 * (disp.at<float>(v + 1, u) - disp.at<float>(v - 1, u));
    return std::abs(gu) > params.max_disparity_gradient || std::abs(gv) > params.max_disparity_gradient;
  };
  for (int v = 0; v < out.disparity.rows; ++v) {
    const float* row = out.disparity.ptr<float>(v);
    for (int u = 0; u < out.disparity.cols; ++u) {
      const float d = row[u];
      if (!(d >= out.min_disparity) || d <= 0) continue;
      ++valid;
      if (v % params.pixel_stride != 0 || u % params.pixel_stride != 0) continue;
      if (on_edge(v, u)) continue;
      if (!texture.empty() && texture.at<float>(v, u) < min_variance) continue;
      const cv::Vec4d h = Qm * cv::Vec4d(u, v, d, 1.0);
      const cv::Vec3d p_rect(h[0] / h[3], h[1] / h[3], h[2] / h[3]);
      if (p_rect[2] < params.min_depth || p_rect[2] > params.max_depth) continue;
      // The rectified left camera shares the left camera's centre; scale does
      // not change metric coordinates.
      out.points.push_back(to_base(calib.left, R1t * p_rect));
      out.colours.push_back(left_rect.at<cv::Vec3b>(v, u));
    }
  }
  out.valid_fraction = static_cast<double>(valid) / static_cast<double>(out.disparity.total());
  out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

DenseCloud depth_buffer_cloud(const render::StereoFrame& frame, const render::CameraModel& left, int pixel_stride,
                              double max_depth) {
  if (frame.left_depth.empty() || frame.left_depth.type() != CV_32FC1)
    throw std::invalid_argument("depth_buffer_cloud: no CV_32F left depth buffer");
  if (pixel_stride < 1) throw std::invalid_argument("depth_buffer_cloud: pixel_stride >= 1 needed");
  const auto t0 = std::chrono::steady_clock::now();
  DenseCloud out;
  const double fx = left.K(0, 0), fy = left.K(1, 1), cx = left.K(0, 2), cy = left.K(1, 2);
  std::size_t valid = 0;
  for (int v = 0; v < frame.left_depth.rows; ++v) {
    const float* row = frame.left_depth.ptr<float>(v);
    for (int u = 0; u < frame.left_depth.cols; ++u) {
      const double z = row[u];
      if (!(z > 0) || z > max_depth) continue;
      ++valid;
      if (v % pixel_stride != 0 || u % pixel_stride != 0) continue;
      out.points.push_back(to_base(left, cv::Vec3d((u - cx) / fx * z, (v - cy) / fy * z, z)));
      out.colours.push_back(frame.left.empty() ? cv::Vec3b() : frame.left.at<cv::Vec3b>(v, u));
    }
  }
  out.valid_fraction = static_cast<double>(valid) / static_cast<double>(frame.left_depth.total());
  out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace oac::vision
