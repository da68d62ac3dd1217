#pragma once
// Off-screen rendering of the simulated Bumblebee2: colour and metric depth of
// both cameras of a stereo rig, from one mjData.
//
// The scene assembler writes the rig as a body `<rig>` holding the cameras
// `<rig>_left` (x = -baseline/2 in the rig frame) and `<rig>_right`
// (x = +baseline/2), and sets <visual><global offwidth offheight/> to at least
// the image size.
#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "render/calibration.hpp"
#include "render/gl_context.hpp"

namespace oac::render {

struct StereoFrame {
  cv::Mat left, right;              // CV_8UC3, BGR (cv::imwrite-ready), row 0 at the top
  cv::Mat left_depth, right_depth;  // CV_32FC1, metres along the optical axis; 0 where no surface
  double time = 0;                  // mjData::time of the rendered state, s
};

// What MuJoCo draws. The defaults are MuJoCo's own (mjv_defaultOption and the
// scene flags of mjv_defaultScene).
struct RenderOptions {
  bool shadows = true;
  bool reflections = true;
  bool skybox = true;
};

// MuJoCo's depth buffer value d in [0, 1] as metres along the optical axis, for
// the frustum MuJoCo 2.2.2 sets (glFrustum with near = znear * extent,
// far = zfar * extent): z = near / (1 - d (1 - near/far)).
double depth_from_buffer(double d, double near, double far);

class StereoRenderer {
 public:
  // Finds the rig's cameras, makes `context` (the calling thread's when null)
  // current and uploads the model to it. Throws std::invalid_argument when a
  // camera is missing and std::runtime_error when the model's off-screen
  // buffer (offwidth x offheight) is smaller than width x height.
  StereoRenderer(const mjModel* m, std::string rig = "bumblebee2", int width = 1024, int height = 768,
                 RenderOptions options = {}, std::shared_ptr<OffscreenContext> context = nullptr);
  ~StereoRenderer();
  StereoRenderer(const StereoRenderer&) = delete;
  StereoRenderer& operator=(const StereoRenderer&) = delete;

  // Renders both cameras for the state in `d`, whose kinematics must be current
  // (mj_forward, or mj_kinematics + mj_camlight). Only the thread that created
  // the renderer may call it (std::logic_error otherwise). The overload taking
  // a frame reuses its images when they have the right size and type.
  StereoFrame render(mjData* d);
  void render(mjData* d, StereoFrame& frame);

  // The calibration for the current camera poses in `d`.
  StereoCalibration calibration(const mjData* d) const;

  const std::string& rig() const { return rig_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int left_camera_id() const { return camera_id_[0]; }
  int right_camera_id() const { return camera_id_[1]; }
  // Near and far clip distances (m) MuJoCo used for the last frame.
  double near_clip() const { return near_; }
  double far_clip() const { return far_; }

 private:
  void render_camera(mjData* d, int camera, cv::Mat& bgr, cv::Mat& depth);

  const mjModel* model_;
  std::string rig_;
  int width_, height_;
  int camera_id_[2];
  std::shared_ptr<OffscreenContext> context_;
  mjvOption option_;
  mjvScene scene_;
  mjrContext gl_;
  mjvCamera camera_;
  double near_ = 0, far_ = 0;
  std::vector<unsigned char> rgb_buffer_;  // bottom-up RGB as glReadPixels gives it
  std::vector<float> depth_buffer_;
};

}  // namespace oac::render
