#include "render/calibration.hpp"

#include <cmath>
#include <stdexcept>

#include <opencv2/calib3d.hpp>

namespace oac::render {

cv::Matx33d mujoco_intrinsics(double fovy_deg, int width, int height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("mujoco_intrinsics: image size must be positive");
  if (!(fovy_deg > 0 && fovy_deg < 180)) throw std::invalid_argument("mujoco_intrinsics: fovy must be in (0, 180)");
  // mjr_render sets glFrustum(-hw, hw, -top, top, near, far) with
  // top = near tan(fovy/2) and hw = top * width/height, so both focal lengths
  // are (height/2)/tan(fovy/2) pixels and the optical axis meets the window at
  // GL coordinate (width/2, height/2): pixel centres sit at half-integers in GL
  // and at integers in OpenCV, hence the -1/2.
  const double focal = 0.5 * height / std::tan(0.5 * fovy_deg * M_PI / 180.0);
  return {focal, 0, 0.5 * (width - 1), 0, focal, 0.5 * (height - 1), 0, 0, 1};
}

void camera_pose(const mjData* d, int cam_id, cv::Matx33d& R_base_cam, cv::Vec3d& t_base_cam) {
  const mjtNum* xmat = d->cam_xmat + 9 * cam_id;  // row-major, columns = camera axes in world
  const mjtNum* xpos = d->cam_xpos + 3 * cam_id;
  const cv::Matx33d R_mujoco(xmat[0], xmat[1], xmat[2], xmat[3], xmat[4], xmat[5], xmat[6], xmat[7], xmat[8]);
  R_base_cam = R_mujoco * cv::Matx33d(1, 0, 0, 0, -1, 0, 0, 0, -1);
  t_base_cam = cv::Vec3d(xpos[0], xpos[1], xpos[2]);
}

void relative_pose(const CameraModel& left, const CameraModel& right, cv::Matx33d& R, cv::Vec3d& T) {
  // x_l = Rl^T (p - tl), x_r = Rr^T (p - tr) => x_r = Rr^T Rl x_l + Rr^T (tl - tr)
  R = right.R_base_cam.t() * left.R_base_cam;
  T = right.R_base_cam.t() * (left.t_base_cam - right.t_base_cam);
}

StereoCalibration stereo_calibration(const mjModel* m, const mjData* d, const std::string& rig, int width,
                                     int height) {
  const std::string left_name = rig + "_left", right_name = rig + "_right";
  const int left_id = mj_name2id(m, mjOBJ_CAMERA, left_name.c_str());
  const int right_id = mj_name2id(m, mjOBJ_CAMERA, right_name.c_str());
  if (left_id < 0 || right_id < 0)
    throw std::invalid_argument("stereo rig '" + rig + "': the model has no camera named '" +
                                (left_id < 0 ? left_name : right_name) + "'");
  const double fovy = m->cam_fovy[left_id];
  if (std::abs(m->cam_fovy[right_id] - fovy) > 1e-9)
    throw std::invalid_argument("stereo rig '" + rig + "': the two cameras have different fovy");

  StereoCalibration calib;
  calib.image_size = cv::Size(width, height);
  calib.fovy_deg = fovy;
  calib.left.K = calib.right.K = mujoco_intrinsics(fovy, width, height);
  camera_pose(d, left_id, calib.left.R_base_cam, calib.left.t_base_cam);
  camera_pose(d, right_id, calib.right.R_base_cam, calib.right.t_base_cam);
  relative_pose(calib.left, calib.right, calib.R, calib.T);
  calib.baseline = cv::norm(calib.T);
  return calib;
}

cv::Matx34d projection_matrix(const CameraModel& cam) {
  const cv::Matx33d R_cam_base = cam.R_base_cam.t();
  const cv::Vec3d t = -(R_cam_base * cam.t_base_cam);
  const cv::Matx34d extrinsic(R_cam_base(0, 0), R_cam_base(0, 1), R_cam_base(0, 2), t[0],  //
                              R_cam_base(1, 0), R_cam_base(1, 1), R_cam_base(1, 2), t[1],  //
                              R_cam_base(2, 0), R_cam_base(2, 1), R_cam_base(2, 2), t[2]);
  return cam.K * extrinsic;
}

cv::Vec3d to_camera(const CameraModel& cam, const cv::Vec3d& p_base) {
  return cam.R_base_cam.t() * (p_base - cam.t_base_cam);
}

cv::Point2d project(const CameraModel& cam, const cv::Vec3d& p_base) {
  const cv::Vec3d p = to_camera(cam, p_base);
  if (!(p[2] > 0)) throw std::domain_error("project: the point is not in front of the camera");
  const cv::Vec3d h = cam.K * cv::Vec3d(p[0] / p[2], p[1] / p[2], 1.0);
  return {h[0], h[1]};
}

std::vector<cv::Vec3d> triangulate(const StereoCalibration& calib, const std::vector<cv::Point2d>& left_px,
                                   const std::vector<cv::Point2d>& right_px) {
  if (left_px.size() != right_px.size())
    throw std::invalid_argument("triangulate: left and right point lists differ in length");
  if (left_px.empty()) return {};
  cv::Mat homogeneous;  // 4 x N
  cv::triangulatePoints(cv::Mat(projection_matrix(calib.left)), cv::Mat(projection_matrix(calib.right)),
                        cv::Mat(left_px).reshape(1).t(), cv::Mat(right_px).reshape(1).t(), homogeneous);
  homogeneous.convertTo(homogeneous, CV_64F);
  std::vector<cv::Vec3d> points(left_px.size());
  for (int i = 0; i < homogeneous.cols; ++i) {
    const double w = homogeneous.at<double>(3, i);
    points[i] = cv::Vec3d(homogeneous.at<double>(0, i), homogeneous.at<double>(1, i), homogeneous.at<double>(2, i)) / w;
  }
  return points;
}

cv::Vec3d triangulate(const StereoCalibration& calib, const cv::Point2d& left_px, const cv::Point2d& right_px) {
  return triangulate(calib, std::vector<cv::Point2d>{left_px}, std::vector<cv::Point2d>{right_px}).front();
}

void save_calibration(const StereoCalibration& calib, const std::filesystem::path& file) {
  cv::FileStorage fs(file.string(), cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw std::runtime_error("cannot write calibration file " + file.string());
  fs.writeComment("oacbench simulated Bumblebee2 stereo calibration (docs/rendering.md)");
  fs << "image_width" << calib.image_size.width << "image_height" << calib.image_size.height;
  fs << "K1" << cv::Mat(calib.left.K) << "D1" << cv::Mat(calib.left.D);
  fs << "K2" << cv::Mat(calib.right.K) << "D2" << cv::Mat(calib.right.D);
  fs << "R" << cv::Mat(calib.R) << "T" << cv::Mat(calib.T);
  fs << "baseline" << calib.baseline;
  fs << "R_base_left" << cv::Mat(calib.left.R_base_cam) << "t_base_left" << cv::Mat(calib.left.t_base_cam);
  fs << "R_base_right" << cv::Mat(calib.right.R_base_cam) << "t_base_right" << cv::Mat(calib.right.t_base_cam);
  fs << "fovy_deg" << calib.fovy_deg;
}

namespace {

template <int Rows, int Cols>
cv::Matx<double, Rows, Cols> read_matrix(const cv::FileStorage& fs, const char* key, const std::string& file) {
  cv::Mat value;
  fs[key] >> value;
  if (value.empty() || value.total() != static_cast<std::size_t>(Rows * Cols))
    throw std::runtime_error(file + ": calibration key '" + std::string(key) + "' missing or not a " +
                             std::to_string(Rows) + "x" + std::to_string(Cols) + " matrix");
  value.convertTo(value, CV_64F);
  return cv::Matx<double, Rows, Cols>(value.reshape(1, Rows));
}

double read_number(const cv::FileStorage& fs, const char* key, const std::string& file) {
  const cv::FileNode node = fs[key];
  if (!node.isReal() && !node.isInt())
    throw std::runtime_error(file + ": calibration key '" + std::string(key) + "' missing or not a number");
  return static_cast<double>(node);
}

}  // namespace

StereoCalibration load_calibration(const std::filesystem::path& file) {
  const std::string name = file.string();
  if (!std::filesystem::is_regular_file(file)) throw std::runtime_error("no calibration file " + name);
  cv::FileStorage fs(name, cv::FileStorage::READ);
  if (!fs.isOpened()) throw std::runtime_error("cannot read calibration file " + name);
  StereoCalibration calib;
  calib.image_size = cv::Size(static_cast<int>(read_number(fs, "image_width", name)),
                              static_cast<int>(read_number(fs, "image_height", name)));
  calib.left.K = read_matrix<3, 3>(fs, "K1", name);
  calib.left.D = read_matrix<1, 5>(fs, "D1", name);
  calib.right.K = read_matrix<3, 3>(fs, "K2", name);
  calib.right.D = read_matrix<1, 5>(fs, "D2", name);
  calib.R = read_matrix<3, 3>(fs, "R", name);
  calib.T = cv::Vec3d(read_matrix<3, 1>(fs, "T", name).val);
  calib.baseline = read_number(fs, "baseline", name);
  calib.left.R_base_cam = read_matrix<3, 3>(fs, "R_base_left", name);
  calib.left.t_base_cam = cv::Vec3d(read_matrix<3, 1>(fs, "t_base_left", name).val);
  calib.right.R_base_cam = read_matrix<3, 3>(fs, "R_base_right", name);
  calib.right.t_base_cam = cv::Vec3d(read_matrix<3, 1>(fs, "t_base_right", name).val);
  calib.fovy_deg = read_number(fs, "fovy_deg", name);
  return calib;
}

}  // namespace oac::render
