#pragma once
// Pictures of the perception results on an image (as the thesis's WandererX
// figures): primitives with their side colours, links, contours and grasps.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/primitives.hpp"

namespace oac::vision {

// `bgr` (CV_8UC3) dimmed to grey, with each primitive drawn as a short segment
// along its orientation: a strip in its left colour on its left side, in its
// right colour on its right side, and its middle colour on the edge. Links,
// when given, as thin yellow lines between the linked positions.
cv::Mat draw_primitives(const cv::Mat& bgr, const std::vector<Primitive2D>& prims, const Links* links = nullptr);

// A polyline through `pts` (pixels, e.g. projected 3D contour points) with a
// dot at each point; `colour` is BGR.
void draw_contour(cv::Mat& img, const std::vector<cv::Point2d>& pts, cv::Scalar colour);

// A grasp seen from the camera: `finger_tips_and_tcp` = {tip 1, tip 2} or
// {tip 1, tip 2, TCP} in pixels. Draws the closing line between the tips, a
// circle at each tip, a line from the TCP to the tips' midpoint and `label`
// (may be empty) next to the TCP (or the midpoint). Fewer than 2 points: nothing.
void draw_grasp(cv::Mat& img, const std::vector<cv::Point2d>& finger_tips_and_tcp, cv::Scalar colour,
                const std::string& label);

}  // namespace oac::vision
