// 2D primitives ([A] §4, thesis §4.1) and their good-continuation links
// (thesis §4.4) on synthetic images whose edges are known to sub-pixel
// accuracy: each image is rendered 8x supersampled and area-averaged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>
#include <random>
#include <vector>

#include <mujoco/mujoco.h>

#include <array>
#include <cstring>
#include <memory>
#include <sstream>
#include <string>

#include <opencv2/imgproc.hpp>

#include "render/calibration.hpp"
#include "render/stereo_renderer.hpp"
#include "vision/primitives2d.hpp"
#include "vision/relations.hpp"

namespace {

using namespace oac::vision;

constexpr double kPi = 3.14159265358979323846;
constexpr int kSupersample = 8;

// An image whose pixel (u, v) averages `rgb_at` over its area [u-0.5, u+0.5] x
// [v-0.5, v+0.5] (OpenCV pixel centres); `rgb_at` returns RGB in [0, 1].
cv::Mat render(int width, int height, const std::function<cv::Vec3f(double, double)>& rgb_at) {
  cv::Mat fine(height * kSupersample, width * kSupersample, CV_32FC3);
  for (int y = 0; y < fine.rows; ++y) {
    auto* row = fine.ptr<cv::Vec3f>(y);
    for (int x = 0; x < fine.cols; ++x) {
      const cv::Vec3f rgb = rgb_at((x + 0.5) / kSupersample - 0.5, (y + 0.5) / kSupersample - 0.5);
      row[x] = cv::Vec3f(rgb[2], rgb[1], rgb[0]) * 255.0f;
    }
  }
  cv::Mat coarse, bgr;
  cv::resize(fine, coarse, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  coarse.convertTo(bgr, CV_8UC3);
  return bgr;
}

cv::Vec3f grey(double level) { return {static_cast<float>(level), static_cast<float>(level), static_cast<float>(level)}; }

// A straight edge through `through` at orientation θ: colour `left` on the
// side n_left = (sin θ, -cos θ) points to, `right` on the other.
struct StraightEdge {
  cv::Point2d through;
  double theta;
  double signed_distance(double x, double y) const { return (cv::Point2d(x, y) - through).dot(left_normal(theta)); }
};

double orientation_error(double a, double b) { return std::abs(std::remainder(a - b, kPi)); }

constexpr int kSize = 160;
const cv::Point2d kCentre(80.3, 79.6);  // off the pixel grid on purpose

// Primitives well inside the image (away from where the edge meets the border).
std::vector<Primitive2D> interior(const std::vector<Primitive2D>& prims, double margin = 12) {
  std::vector<Primitive2D> out;
  for (const auto& p : prims)
    if (p.position.x > margin && p.position.y > margin && p.position.x < kSize - 1 - margin &&
        p.position.y < kSize - 1 - margin)
      out.push_back(p);
  return out;
}

const std::vector<double> kAnglesDeg = {0, 7, 22.5, 30, 45, 61, 90, 104, 135, 158, 176};

TEST(Primitives2D, StepEdgePositionOrientationPhaseAndColour) {
  for (double deg : kAnglesDeg) {
    SCOPED_TRACE("edge at " + std::to_string(deg) + " deg");
    const StraightEdge edge{kCentre, deg * kPi / 180};
    const cv::Mat img = render(kSize, kSize, [&](double x, double y) {
      return edge.signed_distance(x, y) > 0 ? grey(0.8) : grey(0.2);
    });
    const auto all = extract_primitives(img);
    const auto prims = interior(all);
    ASSERT_GE(prims.size(), 20u);
    double worst_distance = 0, worst_angle = 0;
    for (const auto& p : all) {
      // No primitive away from the edge (flat regions give none).
      EXPECT_LT(std::abs(edge.signed_distance(p.position.x, p.position.y)), 1.0);
      EXPECT_GE(p.orientation, 0.0);
      EXPECT_LT(p.orientation, kPi);
    }
    for (const auto& p : prims) {
      worst_distance = std::max(worst_distance, std::abs(edge.signed_distance(p.position.x, p.position.y)));
      worst_angle = std::max(worst_angle, orientation_error(p.orientation, edge.theta));
      // A step brighter on the left: phase +pi/2 (primitives.hpp), step-like.
      // Which side is left depends on the stored orientation, so compare in
      // the primitive's own frame.
      const bool left_is_bright = std::cos(p.orientation - edge.theta) > 0;
      EXPECT_GT(std::abs(std::sin(p.phase)), std::abs(std::cos(p.phase)));
      EXPECT_EQ(std::sin(p.phase) > 0, left_is_bright);
      const Colour& bright = left_is_bright ? p.colour_left : p.colour_right;
      const Colour& dark = left_is_bright ? p.colour_right : p.colour_left;
      EXPECT_NEAR(bright[0], 0.8, 0.05);
      EXPECT_NEAR(dark[0], 0.2, 0.05);
      EXPECT_NEAR(p.colour_middle[0], 0.5, 0.12);
      EXPECT_NEAR(p.magnitude, 0.6 * 255, 0.1 * 255);  // a step of height A has energy about A
    }
    EXPECT_LT(worst_distance, 0.5);
    EXPECT_LT(worst_angle * 180 / kPi, 3.0);
    RecordProperty("worst_distance_" + std::to_string(static_cast<int>(deg)), std::to_string(worst_distance));
  }
}

// Sensor-like noise (std 4 grey levels) on a 100-level step: still within
// the acceptance's 0.5 px and 3 deg.
TEST(Primitives2D, NoisyStepEdgeStaysAccurate) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 4.0);
  for (double deg : {12.0, 45.0, 128.0}) {
    SCOPED_TRACE("edge at " + std::to_string(deg) + " deg");
    const StraightEdge edge{kCentre, deg * kPi / 180};
    cv::Mat img = render(kSize, kSize, [&](double x, double y) {
      return edge.signed_distance(x, y) > 0 ? grey(0.6) : grey(0.2);
    });
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x)
        for (int c = 0; c < 3; ++c)
          img.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<uchar>(img.at<cv::Vec3b>(y, x)[c] + noise(rng));
    const auto prims = interior(extract_primitives(img));
    ASSERT_GE(prims.size(), 20u);
    for (const auto& p : prims) {
      EXPECT_LT(std::abs(edge.signed_distance(p.position.x, p.position.y)), 0.5);
      EXPECT_LT(orientation_error(p.orientation, edge.theta) * 180 / kPi, 3.0);
    }
  }
}

TEST(Primitives2D, SpacingAlongAnEdgeIsAboutFivePixels) {
  for (double deg : {0.0, 30.0, 45.0, 100.0}) {
    SCOPED_TRACE("edge at " + std::to_string(deg) + " deg");
    const StraightEdge edge{kCentre, deg * kPi / 180};
    const cv::Mat img = render(kSize, kSize, [&](double x, double y) {
      return edge.signed_distance(x, y) > 0 ? grey(0.7) : grey(0.3);
    });
    const auto prims = interior(extract_primitives(img));
    ASSERT_GE(prims.size(), 10u);
    const cv::Point2d t(std::cos(edge.theta), std::sin(edge.theta));
    std::vector<double> along;
    for (const auto& p : prims) along.push_back((p.position - kCentre).dot(t));
    std::sort(along.begin(), along.end());
    std::vector<double> gaps;
    for (std::size_t i = 1; i < along.size(); ++i) gaps.push_back(along[i] - along[i - 1]);
    std::sort(gaps.begin(), gaps.end());
    const double median = gaps[gaps.size() / 2];
    EXPECT_GE(median, 4.5);
    EXPECT_LE(median, 6.5);
    EXPECT_GE(gaps.front(), 3.0);  // no duplicates along the edge
    EXPECT_LE(gaps.back(), 10.0);  // no holes
    const double extent = along.back() - along.front();
    EXPECT_NEAR(static_cast<double>(prims.size()), extent / 5.0 + 1, 0.25 * extent / 5.0);
  }
}

// A renderer's shadow-map speckle: one pixel 45 grey levels darker than all
// eight of its neighbours, on the face beside a step edge 7 deg from the rows
// (what MuJoCo 4.2 draws along the rendered boxes' edges, docs/vision.md).
// Left in, it moves the primitives next to it across the edge by about 0.3 px
// (on an edge that close to the epipolar lines, 2-3 px of disparity);
// replaced by its 3 x 3 median it leaves them where the clean edge has them.
// And no clean edge, at any angle, has a pixel the replacement touches.
TEST(Primitives2D, IsolatedPixelBesideAnEdgeDoesNotMoveIt) {
  PrimitiveParams kept;
  kept.isolated_pixel_threshold = 0;
  for (double deg : kAnglesDeg) {
    const StraightEdge edge{kCentre, deg * kPi / 180};
    const cv::Mat img = render(kSize, kSize, [&](double x, double y) {
      return edge.signed_distance(x, y) > 0 ? grey(0.5) : grey(0.1);
    });
    const auto replaced = extract_primitives(img), plain = extract_primitives(img, kept);
    ASSERT_EQ(replaced.size(), plain.size()) << deg << " deg";
    for (std::size_t i = 0; i < replaced.size(); ++i) {
      EXPECT_EQ(replaced[i].position, plain[i].position) << deg << " deg";
      EXPECT_EQ(replaced[i].orientation, plain[i].orientation) << deg << " deg";
    }
  }
  const StraightEdge edge{kCentre, 7 * kPi / 180};
  const cv::Mat clean = render(kSize, kSize, [&](double x, double y) {
    return edge.signed_distance(x, y) > 0 ? grey(0.51) : grey(0.4);
  });
  // A 28-level step (the rendered box's 130 against 102), the speckle on its
  // bright side 1.2 px off the edge line and 2 px along it from the centre.
  const cv::Point2d n = left_normal(edge.theta);
  const cv::Point speckle(static_cast<int>(std::lround(kCentre.x + 2 * std::cos(edge.theta) + 1.2 * n.x)),
                          static_cast<int>(std::lround(kCentre.y + 2 * std::sin(edge.theta) + 1.2 * n.y)));
  cv::Mat speckled = clean.clone();
  cv::Mat neighbours = speckled(cv::Rect(speckle.x - 1, speckle.y - 1, 3, 3)).clone();
  neighbours.at<cv::Vec3b>(1, 1) = neighbours.at<cv::Vec3b>(0, 0);
  double lowest = 255;
  cv::minMaxLoc(neighbours.reshape(1), &lowest);
  ASSERT_GT(lowest, 45);
  speckled.at<cv::Vec3b>(speckle) = cv::Vec3b::all(static_cast<uchar>(lowest - 45));
  // The largest distance from the true edge line of the primitives near the speckle.
  auto largest_offset = [&](const std::vector<Primitive2D>& prims) {
    double worst = 0;
    for (const auto& p : prims)
      if (cv::norm(p.position - cv::Point2d(speckle)) <= 8)
        worst = std::max(worst, std::abs(edge.signed_distance(p.position.x, p.position.y)));
    return worst;
  };
  const double offset_clean = largest_offset(extract_primitives(clean));
  const double moved_replaced = largest_offset(extract_primitives(speckled));
  const double moved_plain = largest_offset(extract_primitives(speckled, kept));
  std::printf("across the edge near a 45-level speckle: clean %.3f px, left %.3f px, replaced %.3f px\n",
              offset_clean, moved_plain, moved_replaced);
  EXPECT_GT(moved_plain, offset_clean + 0.1);
  EXPECT_LT(moved_replaced, offset_clean + 0.01);
}

// Thin lines (1.5 px wide) are line-like: |cos(phase)| dominant, cos > 0 for
// a bright line, < 0 for a dark one; the primitive sits on the line's centre.
TEST(Primitives2D, LinePhaseTellsBrightFromDarkLines) {
  for (double deg : {0.0, 17.0, 45.0, 72.0, 90.0, 133.0}) {
    for (bool bright : {true, false}) {
      SCOPED_TRACE("line at " + std::to_string(deg) + " deg, " + (bright ? "bright" : "dark"));
      const StraightEdge line{kCentre, deg * kPi / 180};
      const cv::Mat img = render(kSize, kSize, [&](double x, double y) {
        const bool on_line = std::abs(line.signed_distance(x, y)) < 0.75;
        return on_line == bright ? grey(0.85) : grey(0.25);
      });
      const auto prims = interior(extract_primitives(img));
      ASSERT_GE(prims.size(), 20u);
      for (const auto& p : prims) {
        EXPECT_LT(std::abs(line.signed_distance(p.position.x, p.position.y)), 0.5);
        EXPECT_LT(orientation_error(p.orientation, line.theta) * 180 / kPi, 3.0);
        EXPECT_GT(std::abs(std::cos(p.phase)), std::abs(std::sin(p.phase)));
        EXPECT_EQ(std::cos(p.phase) > 0, bright);
        // Both sides show the surround.
        EXPECT_LT(cv::norm(p.colour_left - p.colour_right), 0.1);
      }
    }
  }
}

TEST(Primitives2D, SideColoursAreRgbOfEachSide) {
  const StraightEdge edge{kCentre, 63 * kPi / 180};
  const cv::Vec3f red(0.9f, 0.1f, 0.1f), blue(0.1f, 0.2f, 0.9f);
  const cv::Mat img = render(kSize, kSize, [&](double x, double y) { return edge.signed_distance(x, y) > 0 ? red : blue; });
  const auto prims = interior(extract_primitives(img));
  ASSERT_GE(prims.size(), 15u);
  for (const auto& p : prims) {
    const bool aligned = std::cos(p.orientation - edge.theta) > 0;
    const Colour& left = aligned ? p.colour_left : p.colour_right;
    const Colour& right = aligned ? p.colour_right : p.colour_left;
    EXPECT_LT(cv::norm(left - Colour(red)), 0.06) << left;
    EXPECT_LT(cv::norm(right - Colour(blue)), 0.06) << right;
    // Red is brighter in grey than blue: a step brighter on the red side.
    EXPECT_EQ(std::sin(p.phase) > 0, aligned);
  }
}

TEST(Primitives2D, NoPrimitivesInFlatRegionsOrWeakNoise) {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0.0, 3.0);  // grey levels
  cv::Mat img(200, 240, CV_8UC3);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const double base = 100 + 0.2 * x;  // a gentle shading ramp
      for (int c = 0; c < 3; ++c) img.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<uchar>(base + noise(rng));
    }
  EXPECT_TRUE(extract_primitives(img).empty());
  EXPECT_TRUE(extract_primitives(cv::Mat(100, 100, CV_8UC3, cv::Scalar(30, 60, 90))).empty());
}

TEST(Primitives2D, DeterministicAndRejectsOtherImageTypes) {
  const StraightEdge edge{kCentre, 0.4};
  const cv::Mat img = render(kSize, kSize, [&](double x, double y) {
    const double r = std::hypot(x - 70, y - 90);
    return r < 30 ? grey(0.9) : (edge.signed_distance(x, y) > 0 ? grey(0.5) : grey(0.1));
  });
  const auto a = extract_primitives(img), b = extract_primitives(img);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position, b[i].position);
    EXPECT_EQ(a[i].orientation, b[i].orientation);
    EXPECT_EQ(a[i].phase, b[i].phase);
  }
  EXPECT_EQ(link_primitives(a), link_primitives(b));
  EXPECT_THROW(extract_primitives(cv::Mat(50, 50, CV_8UC1, cv::Scalar(0))), std::invalid_argument);
}

// Connected components of the link graph, as lists of primitive indices.
std::vector<std::vector<int>> components(const Links& links) {
  std::vector<int> label(links.size(), -1);
  std::vector<std::vector<int>> out;
  for (std::size_t s = 0; s < links.size(); ++s) {
    if (label[s] >= 0) continue;
    out.emplace_back();
    std::vector<int> stack{static_cast<int>(s)};
    label[s] = static_cast<int>(out.size()) - 1;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      out.back().push_back(i);
      for (int j : links[static_cast<std::size_t>(i)])
        if (label[static_cast<std::size_t>(j)] < 0) {
          label[static_cast<std::size_t>(j)] = label[s];
          stack.push_back(j);
        }
    }
  }
  return out;
}

void expect_symmetric(const Links& links) {
  for (std::size_t i = 0; i < links.size(); ++i) {
    EXPECT_TRUE(std::is_sorted(links[i].begin(), links[i].end()));
    for (int j : links[i]) {
      EXPECT_NE(j, static_cast<int>(i));
      const auto& back = links[static_cast<std::size_t>(j)];
      EXPECT_TRUE(std::binary_search(back.begin(), back.end(), static_cast<int>(i)));
    }
  }
}

TEST(Links2D, StraightEdgeIsOneChain) {
  for (double deg : {0.0, 33.0, 90.0, 151.0}) {
    SCOPED_TRACE("edge at " + std::to_string(deg) + " deg");
    const StraightEdge edge{kCentre, deg * kPi / 180};
    const cv::Mat img = render(kSize, kSize, [&](double x, double y) {
      return edge.signed_distance(x, y) > 0 ? cv::Vec3f(0.2f, 0.6f, 0.3f) : cv::Vec3f(0.7f, 0.7f, 0.2f);
    });
    const auto prims = extract_primitives(img);
    const Links links = link_primitives(prims);
    ASSERT_EQ(links.size(), prims.size());
    expect_symmetric(links);
    EXPECT_EQ(components(links).size(), 1u);
    std::size_t edges = 0;
    for (const auto& l : links) {
      EXPECT_LE(l.size(), 2u);
      edges += l.size();
    }
    EXPECT_EQ(edges / 2, prims.size() - 1);  // a path: no cycles, no shortcuts
  }
}

TEST(Links2D, CircleIsOneChain) {
  const cv::Point2d centre(80.4, 79.3);
  for (double radius : {20.0, 45.0}) {
    SCOPED_TRACE("radius " + std::to_string(radius));
    const cv::Mat img = render(kSize, kSize, [&](double x, double y) {
      return std::hypot(x - centre.x, y - centre.y) < radius ? grey(0.75) : grey(0.25);
    });
    const auto prims = extract_primitives(img);
    ASSERT_GE(prims.size(), static_cast<std::size_t>(2 * kPi * radius / 6));
    for (const auto& p : prims) {
      const cv::Point2d d = p.position - centre;
      EXPECT_NEAR(std::hypot(d.x, d.y), radius, 0.5);
      // The tangent of a circle is perpendicular to the radius.
      EXPECT_LT(std::abs(std::abs(line_angle(p.orientation, d)) - kPi / 2) * 180 / kPi, 3.0);
    }
    const Links links = link_primitives(prims);
    expect_symmetric(links);
    EXPECT_EQ(components(links).size(), 1u);
    std::size_t degree_two = 0;
    for (const auto& l : links) {
      EXPECT_LE(l.size(), 3u);
      degree_two += l.size() == 2;
    }
    EXPECT_GE(degree_two, prims.size() - 2);
  }
}

// Two parallel edges 8 px apart, once as a bright stripe (the two edges have
// opposite contrast) and once as two thin bright lines (same colours and
// phase, so only geometry keeps them apart): each edge is its own chain.
TEST(Links2D, ParallelEdgesEightPixelsApartAreNotCrossLinked) {
  for (double deg : {0.0, 24.0, 90.0, 120.0}) {
    for (bool lines : {false, true}) {
      SCOPED_TRACE(std::string(lines ? "two lines" : "stripe") + " at " + std::to_string(deg) + " deg");
      const StraightEdge axis{kCentre, deg * kPi / 180};
      const cv::Mat img = render(kSize, kSize, [&](double x, double y) {
        const double d = axis.signed_distance(x, y);
        if (lines) return std::abs(std::abs(d) - 4.0) < 0.75 ? grey(0.85) : grey(0.2);
        return std::abs(d) < 4.0 ? grey(0.8) : grey(0.3);
      });
      const auto prims = extract_primitives(img);
      std::size_t near_plus = 0, near_minus = 0;
      for (const auto& p : prims) {
        const double d = axis.signed_distance(p.position.x, p.position.y);
        ASSERT_LT(std::abs(std::abs(d) - 4.0), 0.5) << "primitive off both edges";
        (d > 0 ? near_plus : near_minus)++;
      }
      EXPECT_GE(near_plus, 20u);
      EXPECT_GE(near_minus, 20u);
      const Links links = link_primitives(prims);
      expect_symmetric(links);
      for (std::size_t i = 0; i < prims.size(); ++i)
        for (int j : links[i])
          EXPECT_EQ(axis.signed_distance(prims[i].position.x, prims[i].position.y) > 0,
                    axis.signed_distance(prims[static_cast<std::size_t>(j)].position.x,
                                         prims[static_cast<std::size_t>(j)].position.y) > 0)
              << "link across the two edges";
      EXPECT_EQ(components(links).size(), 2u);
    }
  }
}

// A step edge and a bright line meeting end to end on one straight line:
// collinear, but of different phase and colour, so not linked.
TEST(Links2D, DifferentPhaseOrColourBreaksTheChain) {
  const cv::Mat img = render(kSize, kSize, [&](double x, double y) {
    const double d = y - 80.3;
    if (x < 80) return d < 0 ? grey(0.8) : grey(0.2);
    return std::abs(d) < 0.75 ? grey(0.8) : grey(0.2);
  });
  const auto prims = extract_primitives(img);
  const Links links = link_primitives(prims);
  for (std::size_t i = 0; i < prims.size(); ++i)
    for (int j : links[i]) {
      const auto& a = prims[i];
      const auto& b = prims[static_cast<std::size_t>(j)];
      EXPECT_EQ(a.position.x < 80, b.position.x < 80) << "step linked to line";
    }
}

// A box of known pose rendered at about 1 m (the acceptance's setting): the
// primitives on it lie on the projections of its true edges.
struct BoxScene {
  static constexpr double kHalf[3] = {0.05, 0.035, 0.03};
  static constexpr double kCentre[3] = {0.5, 0.04, -0.25 + 0.03};
  static constexpr double kYawDeg = 28.0;

  static std::string xml() {
    std::ostringstream s;
    // The rig 1.2 m from the box, looking down at 40 deg; image x horizontal.
    s << R"(<mujoco model="box_edges">
  <visual><global offwidth="1024" offheight="768"/><map znear="0.05" zfar="5"/></visual>
  <worldbody>
    <light pos="0.5 0 2" dir="0 0 -1" directional="true" diffuse="0.6 0.6 0.6" castshadow="false"/>
    <geom type="plane" size="3 3 0.01" pos="0 0 -0.25" rgba="0.25 0.25 0.28 1"/>
    <geom type="box" size=")" << kHalf[0] << ' ' << kHalf[1] << ' ' << kHalf[2] << R"(" pos=")" << kCentre[0] << ' '
      << kCentre[1] << ' ' << kCentre[2] << R"(" euler="0 0 )" << kYawDeg << R"(" rgba="0.85 0.6 0.2 1"/>
    <body name="bumblebee2" pos="1.42 0 0.55" xyaxes="0 1 0 -0.6 0 0.8">
      <camera name="bumblebee2_left" pos="-0.06 0 0" fovy="51.1"/>
      <camera name="bumblebee2_right" pos="0.06 0 0" fovy="51.1"/>
    </body>
  </worldbody>
</mujoco>
)";
    return s.str();
  }

  static std::array<cv::Vec3d, 8> corners() {
    const double yaw = kYawDeg * kPi / 180, c = std::cos(yaw), sn = std::sin(yaw);
    std::array<cv::Vec3d, 8> out;
    for (int k = 0; k < 8; ++k) {
      const double lx = (k & 1 ? 1 : -1) * kHalf[0], ly = (k & 2 ? 1 : -1) * kHalf[1], lz = (k & 4 ? 1 : -1) * kHalf[2];
      out[static_cast<std::size_t>(k)] = {kCentre[0] + c * lx - sn * ly, kCentre[1] + sn * lx + c * ly, kCentre[2] + lz};
    }
    return out;
  }
};

double distance_to_segment(const cv::Point2d& p, const cv::Point2d& a, const cv::Point2d& b) {
  const cv::Point2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.dot(ab), 0.0, 1.0);
  const cv::Point2d d = p - (a + t * ab);
  return std::hypot(d.x, d.y);
}

TEST(Primitives2DRendered, BoxPrimitivesLieOnTheProjectedEdges) {
  using namespace oac::render;
  const std::string xml = BoxScene::xml();
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  ASSERT_EQ(mj_addBufferVFS(vfs.get(), "box.xml", xml.data(), static_cast<int>(xml.size())), 0);
  char error[1000] = "";
  mjModel* model = mj_loadXML("box.xml", vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  ASSERT_NE(model, nullptr) << error;
  mjData* data = mj_makeData(model);
  mj_forward(model, data);
  std::vector<Primitive2D> prims;
  StereoCalibration calib;
  cv::Mat left;
  {
    StereoRenderer renderer(model, "bumblebee2", 1024, 768, {.shadows = false, .reflections = false});
    const StereoFrame frame = renderer.render(data);
    left = frame.left;
    calib = renderer.calibration(data);
  }
  mj_deleteData(data);
  mj_deleteModel(model);
  prims = extract_primitives(left);

  const auto corners = BoxScene::corners();
  std::vector<cv::Point2d> px;
  for (const auto& c : corners) px.push_back(project(calib.left, c));
  std::vector<std::pair<int, int>> edges;
  for (int a = 0; a < 8; ++a)
    for (int bit : {1, 2, 4})
      if (!(a & bit)) edges.emplace_back(a, a | bit);
  std::vector<cv::Point2f> hull_input(px.begin(), px.end()), hull;
  cv::convexHull(hull_input, hull);

  std::vector<double> distances;
  for (const auto& p : prims) {
    // Primitives on or just around the box's image (the floor is uniform).
    if (cv::pointPolygonTest(hull, cv::Point2f(static_cast<float>(p.position.x), static_cast<float>(p.position.y)), true) < -4)
      continue;
    double best = 1e9;
    for (const auto& [a, b] : edges)
      best = std::min(best, distance_to_segment(p.position, px[static_cast<std::size_t>(a)], px[static_cast<std::size_t>(b)]));
    distances.push_back(best);
  }
  ASSERT_GE(distances.size(), 40u);  // the visible edges are several hundred px long
  std::sort(distances.begin(), distances.end());
  const double median = distances[distances.size() / 2];
  const double p90 = distances[distances.size() * 9 / 10];
  RecordProperty("box_primitives", std::to_string(distances.size()));
  RecordProperty("median_px", std::to_string(median));
  RecordProperty("p90_px", std::to_string(p90));
  EXPECT_LT(median, 1.0);
  EXPECT_LT(p90, 2.0);
}

}  // namespace
