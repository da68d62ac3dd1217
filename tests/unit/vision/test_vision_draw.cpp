// The perception pictures: primitives drawn with their side colours where they
// are, links, contours and grasps drawn onto the image.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "vision/draw.hpp"

namespace {

using namespace oac::vision;

int changed_pixels(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff, grey;
  cv::absdiff(a, b, diff);
  cv::cvtColor(diff, grey, cv::COLOR_BGR2GRAY);
  return cv::countNonZero(grey);
}

TEST(VisionDraw, PrimitiveSidesInTheirColours) {
  const cv::Mat img(60, 80, CV_8UC3, cv::Scalar(0, 0, 0));
  Primitive2D p;
  p.position = {40.2, 30.1};
  p.orientation = 0;  // t = +u, left side up (v decreasing)
  p.colour_left = {1, 0, 0};  // red
  p.colour_right = {0, 0, 1}; // blue
  p.colour_middle = {0, 1, 0};
  const cv::Mat out = draw_primitives(img, {p});
  ASSERT_EQ(out.size(), img.size());
  ASSERT_EQ(out.type(), CV_8UC3);
  const cv::Vec3b above = out.at<cv::Vec3b>(28, 40), below = out.at<cv::Vec3b>(32, 40), on = out.at<cv::Vec3b>(30, 40);
  EXPECT_GT(above[2], 200);  // BGR: red above
  EXPECT_LT(above[0], 50);
  EXPECT_GT(below[0], 200);  // blue below
  EXPECT_LT(below[2], 50);
  EXPECT_GT(on[1], 200);
  // Nothing far from the primitive.
  EXPECT_EQ(out.at<cv::Vec3b>(5, 5), cv::Vec3b(0, 0, 0));
  EXPECT_THROW(draw_primitives(cv::Mat(10, 10, CV_8UC1), {p}), std::invalid_argument);
}

TEST(VisionDraw, LinksContoursAndGraspsMarkTheImage) {
  const cv::Mat img(100, 100, CV_8UC3, cv::Scalar(0, 0, 0));
  Primitive2D a, b;
  a.position = {20, 50};
  b.position = {80, 50};
  const Links links = {{1}, {0}};
  const cv::Mat with_links = draw_primitives(img, {a, b}, &links);
  const cv::Mat without = draw_primitives(img, {a, b});
  EXPECT_EQ(without.at<cv::Vec3b>(50, 50), cv::Vec3b(0, 0, 0));
  const cv::Vec3b mid = with_links.at<cv::Vec3b>(50, 50);
  EXPECT_GT(mid[1], 100);  // yellow: green and red, no blue
  EXPECT_GT(mid[2], 100);

  cv::Mat c = img.clone();
  draw_contour(c, {{10, 10}, {50, 10}, {50, 40}}, cv::Scalar(255, 0, 0));
  EXPECT_GT(c.at<cv::Vec3b>(10, 30)[0], 100);
  EXPECT_GT(c.at<cv::Vec3b>(25, 50)[0], 100);

  cv::Mat g = img.clone();
  draw_grasp(g, {{30, 70}}, cv::Scalar(0, 0, 255), "x");
  EXPECT_EQ(changed_pixels(g, img), 0);  // one point is not a grasp
  draw_grasp(g, {{30, 70}, {70, 70}, {50, 90}}, cv::Scalar(0, 0, 255), "EGA1");
  EXPECT_GT(g.at<cv::Vec3b>(70, 50)[2], 100);  // closing line
  EXPECT_GT(g.at<cv::Vec3b>(80, 50)[2], 100);  // TCP to the tips' midpoint
}

}  // namespace
