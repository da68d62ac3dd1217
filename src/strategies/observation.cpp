#include "strategies/observation.hpp"

namespace oac::strategies {

Eigen::Isometry3d Observation::left_camera_pose() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = calibration.left.R_base_cam(r, c);
    T.translation()[r] = calibration.left.t_base_cam[r];
  }
  return T;
}

render::StereoFrame Observation::stereo_frame() const {
  render::StereoFrame frame;
  frame.left = left;
  frame.right = right;
  frame.time = image_time;
  if (oracle) {
    frame.left_depth = oracle->left_depth;
    frame.right_depth = oracle->right_depth;
  }
  return frame;
}

}  // namespace oac::strategies
