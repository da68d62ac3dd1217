#include "vision/perceive.hpp"

#include <stdexcept>

#include <chrono>

namespace oac::vision {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

SceneRepresentation perceive(const render::StereoFrame& frame, const render::StereoCalibration& calib,
                             const PerceptionParams& params, PerceptionTimings* timings) {
  if (params.mode == PerceptionMode::oracle_edges)
    throw std::invalid_argument("perceive: oracle_edges reads the simulator; call oracle_edge_representation");
  PerceptionTimings t;
  const auto start = Clock::now();
  const bool stereo = params.mode == PerceptionMode::stereo;
  SceneRepresentation scene;

  auto stage = Clock::now();
  scene.left = extract_primitives(frame.left, params.primitives);
  t.extract_left_ms = ms_since(stage);
  if (stereo) {
    stage = Clock::now();
    scene.right = extract_primitives(frame.right, params.primitives);
    t.extract_right_ms = ms_since(stage);
  }

  stage = Clock::now();
  scene.left_links = link_primitives(scene.left, params.links_2d);
  if (stereo) scene.right_links = link_primitives(scene.right, params.links_2d);
  t.link_2d_ms = ms_since(stage);

  stage = Clock::now();
  scene.primitives = stereo ? reconstruct_stereo(scene.left, scene.right, calib, params.stereo)
                            : reconstruct_with_depth(scene.left, frame.left_depth, calib, params.depth);
  t.reconstruct_ms = ms_since(stage);

  stage = Clock::now();
  // The longer right reach of Link3DParams only where an edge runs near the
  // epipolar line (the near-epipolar angle of the smoothing).
  const std::vector<char> near_epipolar =
      stereo ? near_epipolar_flags(scene.primitives, scene.left, calib, params.smoothing.epipolar_max_angle)
             : std::vector<char>(scene.primitives.size(), 0);
  scene.links_3d =
      link_primitives_3d(scene.primitives, scene.left_links, scene.right_links, params.links_3d, near_epipolar);
  cut_sharp_turns(scene.links_3d, scene.primitives, scene.left, params.max_contour_turn);
  t.link_3d_ms = ms_since(stage);

  if (stereo && params.smooth) {
    stage = Clock::now();
    // The near-epipolar fit's stretch grows along links of its own right
    // reach (SmoothingParams::epipolar_right_link_hops); the contours keep
    // the 3D links above, since longer links there merged contours and cost
    // the reflex grasps (docs/vision.md).
    Links fit_links;
    const bool longer_reach = params.smoothing.epipolar_max_angle > 0 &&
                              params.smoothing.epipolar_right_link_hops != params.links_3d.right_link_hops;
    if (longer_reach) {
      Link3DParams reach = params.links_3d;
      reach.right_link_hops = params.smoothing.epipolar_right_link_hops;
      fit_links = link_primitives_3d(scene.primitives, scene.left_links, scene.right_links, reach, near_epipolar);
      cut_sharp_turns(fit_links, scene.primitives, scene.left, params.max_contour_turn);
    }
    smooth_along_links(scene.primitives, scene.links_3d, scene.left, calib, params.smoothing,
                       longer_reach ? &fit_links : nullptr);
    t.smooth_ms = ms_since(stage);
  }

  stage = Clock::now();
  scene.contours = contours_3d(scene.primitives, scene.links_3d, scene.left, params.min_contour_size);
  t.contours_ms = ms_since(stage);

  t.total_ms = ms_since(start);
  if (timings) *timings = t;
  return scene;
}

}  // namespace oac::vision
