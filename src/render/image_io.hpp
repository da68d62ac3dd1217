#pragma once
// Writing and reading rendered frames: colour as 8-bit RGB PNG, depth as
// 16-bit single-channel PNG in millimetres, where 0 means no depth (no surface
// before the far plane, or farther than 65.535 m).
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "render/stereo_renderer.hpp"

namespace oac::render {

// Largest depth a 16-bit millimetre PNG holds, m.
inline constexpr double kMaxPngDepth = 65.535;

// Metric depth (CV_32FC1, m; 0 = none) as CV_16UC1 millimetres, rounded to
// the nearest millimetre; 0 for no depth and for depth beyond kMaxPngDepth.
cv::Mat depth_to_millimetres(const cv::Mat& depth_m);
// The inverse: CV_16UC1 millimetres to CV_32FC1 metres (0 stays 0).
cv::Mat depth_from_millimetres(const cv::Mat& depth_mm);

// A BGR image (CV_8UC3) to a PNG, which holds it as RGB. Throws
// std::runtime_error when the file cannot be written.
void save_color_png(const cv::Mat& bgr, const std::filesystem::path& file);
void save_depth_png(const cv::Mat& depth_m, const std::filesystem::path& file);
// CV_32FC1 metres from a 16-bit millimetre PNG. Throws std::runtime_error
// when the file is missing or not a 16-bit single-channel image.
cv::Mat load_depth_png(const std::filesystem::path& file);

// Metric depth (CV_32FC1, m; 0 = none) in full float precision as an OpenCV
// FileStorage YAML file with one key, `depth`, its data in base64. A name
// ending in .gz is gzipped (FileStorage does both ways): a 1024x768 map of
// the cell takes about 0.45 MB and 35 ms so, against 4.7 MB as plain base64
// and 0.66 MB and 150 ms as gzipped text. Throws std::runtime_error when the
// file cannot be written.
void save_depth_metric(const cv::Mat& depth_m, const std::filesystem::path& file);
// The inverse. Throws std::runtime_error naming the file when it is missing,
// has no `depth`, or `depth` is not CV_32FC1.
cv::Mat load_depth_metric(const std::filesystem::path& file);

// Writes <stem>_left.png, <stem>_right.png, <stem>_left_depth.png and
// <stem>_right_depth.png into `dir` (created if missing).
void save_stereo_frame(const StereoFrame& frame, const std::filesystem::path& dir, const std::string& stem);

}  // namespace oac::render
