#include "render/image_io.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <opencv2/core/persistence.hpp>
#include <opencv2/imgcodecs.hpp>

namespace oac::render {

cv::Mat depth_to_millimetres(const cv::Mat& depth_m) {
  if (depth_m.type() != CV_32FC1) throw std::invalid_argument("depth_to_millimetres: expected a CV_32FC1 depth map");
  cv::Mat mm(depth_m.size(), CV_16UC1);
  for (int row = 0; row < depth_m.rows; ++row) {
    const float* in = depth_m.ptr<float>(row);
    auto* out = mm.ptr<std::uint16_t>(row);
    for (int col = 0; col < depth_m.cols; ++col) {
      const double z = in[col];
      const double mm = std::isfinite(z) && z > 0 ? std::round(z * 1000.0) : 0.0;
      out[col] = mm <= 65535.0 ? static_cast<std::uint16_t>(mm) : 0;
    }
  }
  return mm;
}

cv::Mat depth_from_millimetres(const cv::Mat& depth_mm) {
  if (depth_mm.type() != CV_16UC1)
    throw std::invalid_argument("depth_from_millimetres: expected a CV_16UC1 depth map");
  cv::Mat metres;
  depth_mm.convertTo(metres, CV_32FC1, 1e-3);
  return metres;
}

namespace {
void write_png(const cv::Mat& image, const std::filesystem::path& file) {
  if (!cv::imwrite(file.string(), image)) throw std::runtime_error("cannot write image " + file.string());
}
}  // namespace

void save_color_png(const cv::Mat& bgr, const std::filesystem::path& file) {
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("save_color_png: expected a CV_8UC3 BGR image");
  write_png(bgr, file);
}

void save_depth_png(const cv::Mat& depth_m, const std::filesystem::path& file) {
  write_png(depth_to_millimetres(depth_m), file);
}

cv::Mat load_depth_png(const std::filesystem::path& file) {
  const cv::Mat mm = cv::imread(file.string(), cv::IMREAD_ANYDEPTH);
  if (mm.empty()) throw std::runtime_error("cannot read depth image " + file.string());
  if (mm.type() != CV_16UC1) throw std::runtime_error(file.string() + ": not a 16-bit single-channel depth PNG");
  return depth_from_millimetres(mm);
}

void save_depth_metric(const cv::Mat& depth_m, const std::filesystem::path& file) {
  if (depth_m.type() != CV_32FC1) throw std::invalid_argument("save_depth_metric: expected a CV_32FC1 depth map");
  try {
    cv::FileStorage fs(file.string(), cv::FileStorage::WRITE_BASE64);
    if (!fs.isOpened()) throw std::runtime_error("cannot write depth file " + file.string());
    fs << "depth" << depth_m;
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write depth file " + file.string() + ": " + e.what());
  }
}

cv::Mat load_depth_metric(const std::filesystem::path& file) {
  cv::Mat depth;
  try {
    cv::FileStorage fs(file.string(), cv::FileStorage::READ);
    if (!fs.isOpened()) throw std::runtime_error("cannot read depth file " + file.string());
    const cv::FileNode node = fs["depth"];
    if (node.empty()) throw std::runtime_error(file.string() + ": no key 'depth'");
    node >> depth;
  } catch (const cv::Exception& e) {
    throw std::runtime_error(file.string() + ": not an OpenCV FileStorage depth file: " + e.what());
  }
  if (depth.type() != CV_32FC1) throw std::runtime_error(file.string() + ": 'depth' is not a CV_32FC1 matrix");
  return depth;
}

void save_stereo_frame(const StereoFrame& frame, const std::filesystem::path& dir, const std::string& stem) {
  std::filesystem::create_directories(dir);
  save_color_png(frame.left, dir / (stem + "_left.png"));
  save_color_png(frame.right, dir / (stem + "_right.png"));
  save_depth_png(frame.left_depth, dir / (stem + "_left_depth.png"));
  save_depth_png(frame.right_depth, dir / (stem + "_right_depth.png"));
}

}  // namespace oac::render
