#include "render/stereo_renderer.hpp"

#include <algorithm>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace oac::render {

double depth_from_buffer(double d, double near, double far) { return near / (1.0 - d * (1.0 - near / far)); }

namespace {

int find_camera(const mjModel* m, const std::string& name, const std::string& rig) {
  const int id = mj_name2id(m, mjOBJ_CAMERA, name.c_str());
  if (id < 0)
    throw std::invalid_argument("stereo rig '" + rig + "': the model has no camera named '" + name +
                                "' (the rig body must hold <rig>_left and <rig>_right)");
  return id;
}

}  // namespace

StereoRenderer::StereoRenderer(const mjModel* m, std::string rig, int width, int height, RenderOptions options,
                               std::shared_ptr<OffscreenContext> context)
    : model_(m), rig_(std::move(rig)), width_(width), height_(height) {
  if (!m) throw std::invalid_argument("StereoRenderer: null model");
  if (width <= 0 || height <= 0) throw std::invalid_argument("StereoRenderer: image size must be positive");
  camera_id_[0] = find_camera(m, rig_ + "_left", rig_);
  camera_id_[1] = find_camera(m, rig_ + "_right", rig_);
  if (m->cam_fovy[camera_id_[0]] != m->cam_fovy[camera_id_[1]])
    throw std::invalid_argument("stereo rig '" + rig_ + "': the two cameras have different fovy");
  if (m->vis.global.offwidth < width || m->vis.global.offheight < height)
    throw std::runtime_error("stereo rig '" + rig_ + "': the model's off-screen buffer is " +
                             std::to_string(m->vis.global.offwidth) + "x" + std::to_string(m->vis.global.offheight) +
                             ", smaller than the requested " + std::to_string(width) + "x" + std::to_string(height) +
                             " (set <visual><global offwidth offheight/>)");

  context_ = context ? std::move(context) : thread_offscreen_context();
  context_->make_current();

  mjv_defaultOption(&option_);
  // A camera sees geoms only: sites are frames and markers for the code.
  std::fill(std::begin(option_.sitegroup), std::end(option_.sitegroup), 0);

  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_FIXED;

  mjv_defaultScene(&scene_);
  mjv_makeScene(m, &scene_, 1000 + 2 * m->ngeom);
  scene_.flags[mjRND_SHADOW] = options.shadows;
  scene_.flags[mjRND_REFLECTION] = options.reflections;
  scene_.flags[mjRND_SKYBOX] = options.skybox;

  mjr_defaultContext(&gl_);
  mjr_makeContext(m, &gl_, mjFONTSCALE_50);
  // MuJoCo sizes its off-screen buffer from the model, but a driver may give less.
  if (gl_.offWidth < width || gl_.offHeight < height) {
    const std::string got = std::to_string(gl_.offWidth) + "x" + std::to_string(gl_.offHeight);
    mjr_freeContext(&gl_);
    mjv_freeScene(&scene_);
    throw std::runtime_error("stereo rig '" + rig_ + "': the off-screen buffer is " + got + ", smaller than the requested " +
                             std::to_string(width) + "x" + std::to_string(height));
  }
  rgb_buffer_.resize(static_cast<std::size_t>(width) * height * 3);
  depth_buffer_.resize(static_cast<std::size_t>(width) * height);
}

StereoRenderer::~StereoRenderer() {
  // GL objects can only be freed in their context; from a foreign thread they
  // go when the context itself is destroyed.
  try {
    context_->make_current();
    mjr_freeContext(&gl_);
  } catch (const std::exception&) {
  }
  mjv_freeScene(&scene_);
}

StereoFrame StereoRenderer::render(mjData* d) {
  StereoFrame frame;
  render(d, frame);
  return frame;
}

void StereoRenderer::render(mjData* d, StereoFrame& frame) {
  context_->make_current();
  // Another renderer in this thread may have bound its own framebuffer.
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_);
  render_camera(d, camera_id_[0], frame.left, frame.left_depth);
  render_camera(d, camera_id_[1], frame.right, frame.right_depth);
  frame.time = d->time;
}

void StereoRenderer::render_camera(mjData* d, int camera, cv::Mat& bgr, cv::Mat& depth) {
  camera_.fixedcamid = camera;
  mjv_updateScene(model_, d, &option_, nullptr, &camera_, mjCAT_STATIC | mjCAT_DYNAMIC, &scene_);
  // The clip planes MuJoCo really used (m->vis.map.znear/zfar times m->stat.extent).
  near_ = scene_.camera[0].frustum_near;
  far_ = scene_.camera[0].frustum_far;

  const mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scene_, &gl_);
  mjr_readPixels(rgb_buffer_.data(), depth_buffer_.data(), viewport, &gl_);

  // OpenGL rows run bottom-up; images run top-down.
  const cv::Mat rgb_bottom_up(height_, width_, CV_8UC3, rgb_buffer_.data());
  bgr.create(height_, width_, CV_8UC3);
  cv::flip(rgb_bottom_up, bgr, 0);
  cv::cvtColor(bgr, bgr, cv::COLOR_RGB2BGR);

  depth.create(height_, width_, CV_32FC1);
  const double near = near_, far = far_;
  const double scale = 1.0 - near / far;
  for (int row = 0; row < height_; ++row) {
    const float* in = depth_buffer_.data() + static_cast<std::size_t>(height_ - 1 - row) * width_;
    float* out = depth.ptr<float>(row);
    for (int col = 0; col < width_; ++col) {
      // d = 1 is the cleared buffer: no surface in front of the far plane.
      out[col] = in[col] >= 1.0f ? 0.0f : static_cast<float>(near / (1.0 - in[col] * scale));
    }
  }
}

StereoCalibration StereoRenderer::calibration(const mjData* d) const {
  return stereo_calibration(model_, d, rig_, width_, height_);
}

}  // namespace oac::render
