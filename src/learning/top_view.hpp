#pragma once
// A single top-down camera's colour and depth (the poking world needs one view,
// and StereoRenderer would draw two). Same conventions as StereoRenderer:
// BGR top-down rows, depth in metres along the optical axis; one OSMesa
// context per thread (render::thread_offscreen_context).
#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "render/gl_context.hpp"

namespace oac::learning {

class TopViewRenderer {
 public:
  TopViewRenderer(const mjModel* m, const std::string& camera, int width, int height);
  ~TopViewRenderer();
  TopViewRenderer(const TopViewRenderer&) = delete;
  TopViewRenderer& operator=(const TopViewRenderer&) = delete;
  // `d` must have current kinematics (mj_forward).
  void render(mjData* d, cv::Mat& bgr, cv::Mat& depth);

 private:
  const mjModel* model_;
  int camera_, width_, height_;
  std::shared_ptr<render::OffscreenContext> context_;
  mjvOption option_;
  mjvScene scene_;
  mjrContext gl_;
  mjvCamera cam_;
  std::vector<unsigned char> rgb_;
  std::vector<float> depth_;
};

}  // namespace oac::learning
