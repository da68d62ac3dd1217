#include "vision/draw.hpp"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "vision/relations.hpp"

namespace oac::vision {

namespace {

// cv::line and cv::circle take fixed-point coordinates with this many
// fractional bits, so sub-pixel positions are drawn where they are.
constexpr int kShift = 4;
constexpr double kScale = 1 << kShift;

cv::Point fixed(const cv::Point2d& p) { return {cvRound(p.x * kScale), cvRound(p.y * kScale)}; }

cv::Scalar bgr_of(const Colour& rgb) { return {255.0 * rgb[2], 255.0 * rgb[1], 255.0 * rgb[0]}; }

// Length (px) of a drawn primitive and the offset of its side strips: about
// the 5 px spacing, so neighbouring primitives along an edge just touch.
constexpr double kHalfLength = 2.5;
constexpr double kSideOffset = 1.0;
constexpr double kBackgroundContrast = 0.45;

}  // namespace

cv::Mat draw_primitives(const cv::Mat& bgr, const std::vector<Primitive2D>& prims, const Links* links) {
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("draw_primitives: need a BGR CV_8UC3 image");
  // The image dimmed to grey, so the primitives' colours stand out.
  cv::Mat grey, out;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::cvtColor(grey, out, cv::COLOR_GRAY2BGR);
  out.convertTo(out, -1, kBackgroundContrast, 0);
  if (links) {
    for (std::size_t i = 0; i < links->size() && i < prims.size(); ++i)
      for (int j : (*links)[i])
        if (static_cast<std::size_t>(j) > i && static_cast<std::size_t>(j) < prims.size())
          cv::line(out, fixed(prims[i].position), fixed(prims[static_cast<std::size_t>(j)].position),
                   cv::Scalar(0, 255, 255), 1, cv::LINE_AA, kShift);
  }
  for (const Primitive2D& p : prims) {
    const cv::Point2d t(std::cos(p.orientation), std::sin(p.orientation));
    const cv::Point2d n = left_normal(p.orientation);
    const cv::Point2d a = p.position - kHalfLength * t, b = p.position + kHalfLength * t;
    // Each side a strip of two 1 px lines, the edge itself in the middle colour.
    for (double offset : {kSideOffset, kSideOffset + 1}) {
      cv::line(out, fixed(a + offset * n), fixed(b + offset * n), bgr_of(p.colour_left), 1, cv::LINE_8, kShift);
      cv::line(out, fixed(a - offset * n), fixed(b - offset * n), bgr_of(p.colour_right), 1, cv::LINE_8, kShift);
    }
    cv::line(out, fixed(a), fixed(b), bgr_of(p.colour_middle), 1, cv::LINE_8, kShift);
  }
  return out;
}

void draw_contour(cv::Mat& img, const std::vector<cv::Point2d>& pts, cv::Scalar colour) {
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    cv::line(img, fixed(pts[i]), fixed(pts[i + 1]), colour, 2, cv::LINE_AA, kShift);
  for (const auto& p : pts) cv::circle(img, fixed(p), static_cast<int>(2 * kScale), colour, cv::FILLED, cv::LINE_AA, kShift);
}

void draw_grasp(cv::Mat& img, const std::vector<cv::Point2d>& finger_tips_and_tcp, cv::Scalar colour,
                const std::string& label) {
  if (finger_tips_and_tcp.size() < 2) return;
  const cv::Point2d& tip1 = finger_tips_and_tcp[0];
  const cv::Point2d& tip2 = finger_tips_and_tcp[1];
  const cv::Point2d middle = 0.5 * (tip1 + tip2);
  cv::line(img, fixed(tip1), fixed(tip2), colour, 2, cv::LINE_AA, kShift);
  for (const auto& tip : {tip1, tip2}) cv::circle(img, fixed(tip), static_cast<int>(5 * kScale), colour, 2, cv::LINE_AA, kShift);
  cv::Point2d anchor = middle;
  if (finger_tips_and_tcp.size() >= 3) {
    anchor = finger_tips_and_tcp[2];
    cv::line(img, fixed(anchor), fixed(middle), colour, 1, cv::LINE_AA, kShift);
    cv::drawMarker(img, cv::Point(cvRound(anchor.x), cvRound(anchor.y)), colour, cv::MARKER_CROSS, 8, 1, cv::LINE_AA);
  }
  if (!label.empty())
    cv::putText(img, label, cv::Point(cvRound(anchor.x) + 6, cvRound(anchor.y) - 6), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                colour, 1, cv::LINE_AA);
}

}  // namespace oac::vision
