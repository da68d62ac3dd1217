#pragma once
// Dense stereo on the rendered Bumblebee2 pair, the input of [C] Fig. 5(j)
// ("an incomplete, sparse and noisy, automatically pre-segmented stereo
// disparity point cloud"): rectification with the rig's calibration, OpenCV's
// semi-global block matching (StereoSGBM), and the disparities reprojected to
// 3D points in the robot base frame. The `oracle` counterpart back-projects
// the true left depth buffer instead (docs/boxes.md, "The camera path").
#include <Eigen/Core>

#include <vector>

#include <opencv2/core.hpp>

#include "render/calibration.hpp"
#include "render/stereo_renderer.hpp"

namespace oac::vision {

// StereoSGBM's parameters and the ones around it. The reasons for each value
// are in docs/boxes.md ("Dense stereo").
struct DenseStereoParams {
  // The pair is matched at 1/downscale of its size (INTER_AREA), as the
  // Bumblebee2's own dense stereo usually ran below full resolution; it also
  // cuts SGBM's W x H x D cost by downscale^3.
  int downscale = 2;
  // Depth range searched (m along the optical axis): sets minDisparity and
  // numDisparities from f B / Z at the matched scale.
  double min_depth = 0.55, max_depth = 2.5;
  int block_size = 5;               // odd; matched window (px at the matched scale)
  int p1_per_pixel = 8;             // P1 = p1_per_pixel * channels * block_size^2 (OpenCV's suggestion)
  int p2_per_pixel = 32;            // P2 = p2_per_pixel * channels * block_size^2 (OpenCV's suggestion)
  int uniqueness_ratio = 10;        // % margin of the best cost over the second best
  int speckle_window = 100;         // px: disparity blobs smaller than this are removed ...
  int speckle_range = 2;            // ... when their disparity varies by at most this (px)
  int disp12_max_diff = 1;          // px: left-right consistency check
  int pre_filter_cap = 63;
  int mode = 0;                     // cv::StereoSGBM::MODE_SGBM (5 paths); MODE_HH = 1 uses 8
  bool colour = true;               // match the BGR images (3 channels) rather than grey
  // Pixels where the disparity changes faster than this (px per px, central
  // differences along u and v) lie on a depth edge that SGBM's smoothness
  // has ramped over a few pixels; their points float between the object and
  // the background ("mixed pixels") and are dropped. 0: keep all.
  double max_disparity_gradient = 0.5;
  // Texture validation (as the Bumblebee2's Triclops library offers): a
  // pixel whose grey-level standard deviation over a texture_window square
  // is below this has nothing to match, and SGBM's smoothness only guesses
  // its disparity from around it (uniform faces, shadows); 0: keep all.
  double min_texture = 4.0;
  int texture_window = 7;
  int pixel_stride = 1;             // keep every n-th valid pixel (rows and columns) at the matched scale
};

struct DenseCloud {
  std::vector<Eigen::Vector3d> points;       // base frame, m
  std::vector<cv::Vec3b> colours;            // BGR of the left (rectified) pixel
  cv::Mat disparity;                         // CV_32F at the matched scale (rectified left), < min: invalid
  int min_disparity = 0, num_disparities = 0;
  double valid_fraction = 0;                 // share of pixels with a disparity
  double ms = 0;                             // wall time of rectify + match + reproject
};

// Rectifies the pair with cv::stereoRectify (CALIB_ZERO_DISPARITY, alpha 0),
// matches with StereoSGBM, and reprojects with the rectification's Q; points
// come back from the rectified left frame through R1^T to the left camera and
// through the left camera's pose to the base frame. Depths outside
// [min_depth, max_depth] are dropped.
DenseCloud dense_stereo_cloud(const render::StereoFrame& frame, const render::StereoCalibration& calib,
                              const DenseStereoParams& params = {});

// oracle: every `pixel_stride`-th pixel of the true left depth buffer (0 = no
// surface) back-projected with the left intrinsics to the base frame. Exact up
// to the depth buffer's float precision; complete wherever the camera sees.
DenseCloud depth_buffer_cloud(const render::StereoFrame& frame, const render::CameraModel& left, int pixel_stride = 2,
                              double max_depth = 2.5);

}  // namespace oac::vision
