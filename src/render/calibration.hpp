#pragma once
// The calibration of the simulated Bumblebee2: what a perfectly calibrated
// real rig would give, in OpenCV's conventions, computed from the model.
//
// Conventions (docs/rendering.md):
// - pixels: OpenCV's, (0,0) is the centre of the top-left pixel, u right, v down;
// - camera frame: OpenCV's, x right, y down, z forward (MuJoCo's camera looks
//   along its -Z with Y up, so R_cv = R_mujoco * diag(1,-1,-1));
// - the robot base frame is MuJoCo's world frame;
// - R_base_cam has the camera axes as columns (camera -> base), t_base_cam is
//   the optical centre in the base frame: p_base = R_base_cam p_cam + t_base_cam;
// - R, T map left-camera coordinates to right-camera ones, x_right = R x_left + T,
//   as cv::stereoCalibrate returns and cv::stereoRectify takes.
#include <mujoco/mujoco.h>

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace oac::render {

struct CameraModel {
  cv::Matx33d K = cv::Matx33d::eye();
  cv::Matx<double, 1, 5> D = cv::Matx<double, 1, 5>::zeros();  // k1 k2 p1 p2 k3: a renderer has none
  cv::Matx33d R_base_cam = cv::Matx33d::eye();
  cv::Vec3d t_base_cam{0, 0, 0};
};

struct StereoCalibration {
  cv::Size image_size;
  double fovy_deg = 0;      // MuJoCo's vertical field of view of both cameras
  CameraModel left, right;
  cv::Matx33d R = cv::Matx33d::eye();  // left -> right
  cv::Vec3d T{0, 0, 0};
  double baseline = 0;      // |T|, m
};

// Intrinsics of a MuJoCo camera of vertical field of view `fovy_deg` rendered
// into a width x height viewport: fx = fy = (height/2) / tan(fovy/2),
// cx = (width-1)/2, cy = (height-1)/2.
cv::Matx33d mujoco_intrinsics(double fovy_deg, int width, int height);

// The pose of MuJoCo camera `cam_id` in the world frame, in OpenCV's camera
// convention, from d->cam_xpos / d->cam_xmat (run mj_kinematics and
// mj_camlight, or mj_forward, first).
void camera_pose(const mjData* d, int cam_id, cv::Matx33d& R_base_cam, cv::Vec3d& t_base_cam);

// The calibration of the two cameras `<rig>_left` and `<rig>_right` for a
// width x height image. Throws std::invalid_argument when a camera is missing
// or the two do not share one fovy.
StereoCalibration stereo_calibration(const mjModel* m, const mjData* d, const std::string& rig, int width,
                                     int height);

// x_right = R x_left + T from the two camera poses.
void relative_pose(const CameraModel& left, const CameraModel& right, cv::Matx33d& R, cv::Vec3d& T);

// 3x4 matrix taking homogeneous base-frame points to homogeneous pixels:
// K [R_base_cam^T | -R_base_cam^T t_base_cam].
cv::Matx34d projection_matrix(const CameraModel& cam);

// A base-frame point in camera coordinates (OpenCV convention, z = depth).
cv::Vec3d to_camera(const CameraModel& cam, const cv::Vec3d& p_base);

// The pixel a base-frame point projects to (no distortion). The point must lie
// in front of the camera (z > 0), else std::domain_error.
cv::Point2d project(const CameraModel& cam, const cv::Vec3d& p_base);

// The base-frame point seen at `left_px` in the left and `right_px` in the
// right image (cv::triangulatePoints with both projection matrices).
cv::Vec3d triangulate(const StereoCalibration& calib, const cv::Point2d& left_px, const cv::Point2d& right_px);
std::vector<cv::Vec3d> triangulate(const StereoCalibration& calib, const std::vector<cv::Point2d>& left_px,
                                   const std::vector<cv::Point2d>& right_px);

// OpenCV FileStorage (YAML when the file name ends in .yaml/.yml) with the keys
// image_width, image_height, K1, D1, K2, D2, R, T, baseline, R_base_left,
// t_base_left, R_base_right, t_base_right, fovy_deg.
void save_calibration(const StereoCalibration& calib, const std::filesystem::path& file);
// Throws std::runtime_error naming the file and the key that is missing or malformed.
StereoCalibration load_calibration(const std::filesystem::path& file);

}  // namespace oac::render
