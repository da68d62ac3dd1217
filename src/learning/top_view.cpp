#include "learning/top_view.hpp"

#include <algorithm>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace oac::learning {

TopViewRenderer::TopViewRenderer(const mjModel* m, const std::string& camera, int width, int height)
    : model_(m), width_(width), height_(height) {
  camera_ = mj_name2id(m, mjOBJ_CAMERA, camera.c_str());
  if (camera_ < 0) throw std::invalid_argument("top view: no camera named '" + camera + "'");
  context_ = render::thread_offscreen_context();
  context_->make_current();
  mjv_defaultOption(&option_);
  std::fill(std::begin(option_.sitegroup), std::end(option_.sitegroup), 0);
  mjv_defaultCamera(&cam_);
  cam_.type = mjCAMERA_FIXED;
  cam_.fixedcamid = camera_;
  mjv_defaultScene(&scene_);
  mjv_makeScene(m, &scene_, 200 + 2 * m->ngeom);
  // Flat, shadow-free images: the outline is what is measured.
  scene_.flags[mjRND_SHADOW] = 0;
  scene_.flags[mjRND_REFLECTION] = 0;
  scene_.flags[mjRND_SKYBOX] = 0;
  mjr_defaultContext(&gl_);
  mjr_makeContext(m, &gl_, mjFONTSCALE_50);
  if (gl_.offWidth < width || gl_.offHeight < height) {
    mjr_freeContext(&gl_);
    mjv_freeScene(&scene_);
    throw std::runtime_error("top view: the off-screen buffer is smaller than the image");
  }
  rgb_.resize(static_cast<std::size_t>(width) * height * 3);
  depth_.resize(static_cast<std::size_t>(width) * height);
}

TopViewRenderer::~TopViewRenderer() {
  try {
    context_->make_current();
    mjr_freeContext(&gl_);
  } catch (const std::exception&) {
  }
  mjv_freeScene(&scene_);
}

void TopViewRenderer::render(mjData* d, cv::Mat& bgr, cv::Mat& depth) {
  context_->make_current();
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_);
  mjv_updateScene(model_, d, &option_, nullptr, &cam_, mjCAT_STATIC | mjCAT_DYNAMIC, &scene_);
  const double near = scene_.camera[0].frustum_near, far = scene_.camera[0].frustum_far;
  const mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scene_, &gl_);
  mjr_readPixels(rgb_.data(), depth_.data(), viewport, &gl_);
  const cv::Mat rgb_bottom_up(height_, width_, CV_8UC3, rgb_.data());
  bgr.create(height_, width_, CV_8UC3);
  cv::flip(rgb_bottom_up, bgr, 0);
  cv::cvtColor(bgr, bgr, cv::COLOR_RGB2BGR);
  depth.create(height_, width_, CV_32FC1);
  const double scale = 1.0 - near / far;
  for (int row = 0; row < height_; ++row) {
    const float* in = depth_.data() + static_cast<std::size_t>(height_ - 1 - row) * width_;
    float* out = depth.ptr<float>(row);
    for (int col = 0; col < width_; ++col)
      out[col] = in[col] >= 1.0f ? 0.0f : static_cast<float>(near / (1.0 - in[col] * scale));
  }
}

}  // namespace oac::learning
