#pragma once
// One perception pass of the early cognitive vision system ([A] §4, thesis
// ch. 4): 2D primitives and links in each image, 3D primitives, 3D links and
// ordered contours.
#include <array>

#include "core/choices.hpp"
#include "render/calibration.hpp"
#include "render/stereo_renderer.hpp"
#include "vision/primitives.hpp"
#include "vision/primitives2d.hpp"
#include "vision/stereo.hpp"

namespace oac::vision {

enum class PerceptionMode {
  stereo,        // the robot's own: 3D from stereo correspondences
  oracle_depth,  // 2D primitives from the left image, 3D from the true left depth buffer
  oracle_edges,  // 3D primitives sampled from the true object edges (vision/oracle_edges.hpp; perceive() refuses it)
};
inline constexpr std::array<Choice<PerceptionMode>, 3> kPerceptionModeNames{{{"stereo", PerceptionMode::stereo},
                                                                             {"oracle_depth", PerceptionMode::oracle_depth},
                                                                             {"oracle_edges", PerceptionMode::oracle_edges}}};

struct PerceptionParams {
  PerceptionMode mode = PerceptionMode::stereo;
  PrimitiveParams primitives;
  LinkParams links_2d;
  StereoParams stereo;
  DepthParams depth;
  Link3DParams links_3d;
  // Smoothing along the 3D links (thesis §5.2, [PWK06]) in stereo mode. Not
  // in oracle_depth, whose 3D comes from the true depth buffer as it is.
  bool smooth = true;
  SmoothingParams smoothing;
  // Links turning more than this in the left image are cut before contours
  // are formed (cut_sharp_turns; ours, the source gives no number).
  double max_contour_turn = 35.0 * CV_PI / 180.0;
  int min_contour_size = 3;  // thesis §4.4 / §5.2: a 3D contour holds at least three primitives
};

// Wall-clock time of each stage, ms. In oracle_depth mode the right image is
// not processed (its stages are 0 and SceneRepresentation::right is empty).
struct PerceptionTimings {
  double extract_left_ms = 0, extract_right_ms = 0;
  double link_2d_ms = 0;
  double reconstruct_ms = 0;  // matching + reconstruction, or the depth-buffer reconstruction
  double link_3d_ms = 0;
  double smooth_ms = 0;
  double contours_ms = 0;
  double total_ms = 0;
};

SceneRepresentation perceive(const render::StereoFrame& frame, const render::StereoCalibration& calib,
                             const PerceptionParams& params = {}, PerceptionTimings* timings = nullptr);

}  // namespace oac::vision
