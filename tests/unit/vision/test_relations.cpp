// Known answers for the relations of [A] §4 (vision/relations.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "vision/relations.hpp"

using namespace oac::vision;

namespace {

constexpr double kPi = 3.14159265358979323846;

Primitive3D p3(Eigen::Vector3d position, Eigen::Vector3d orientation) {
  Primitive3D p;
  p.position = position;
  p.orientation = orientation;
  return p;
}

Primitive2D p2(double u, double v, double theta, Colour left = {0, 0, 0}, Colour right = {0, 0, 0}) {
  Primitive2D p;
  p.position = {u, v};
  p.orientation = theta;
  p.colour_left = left;
  p.colour_right = right;
  return p;
}

const Colour kRed{1, 0, 0}, kBlue{0, 0, 1}, kGrey{0.5f, 0.5f, 0.5f};

}  // namespace

// --- co-planarity ------------------------------------------------------------

TEST(Coplanarity, ParallelEdgesInOnePlaneScoreOne) {
  const auto a = p3({0.5, -0.02, 0}, {1, 0, 0});
  const auto b = p3({0.52, 0.02, 0}, {1, 0, 0});
  EXPECT_NEAR(coplanarity(a, b), 1.0, 1e-12);
}

TEST(Coplanarity, CrossingDirectionsInOnePlaneScoreOne) {
  // Both in the plane z = 0.1, at 60 deg to each other.
  const auto a = p3({0, 0, 0.1}, {1, 0, 0});
  const auto b = p3({0.03, 0.05, 0.1}, {std::cos(kPi / 3), std::sin(kPi / 3), 0});
  EXPECT_NEAR(coplanarity(a, b), 1.0, 1e-12);
}

TEST(Coplanarity, PerpendicularSkewLinesScoreZero) {
  // a along X through the origin, b along Z through (0, 1, 0): the planes
  // each spans with the joining line are perpendicular.
  const auto a = p3({0, 0, 0}, {1, 0, 0});
  const auto b = p3({0, 1, 0}, {0, 0, 1});
  EXPECT_NEAR(coplanarity(a, b), 0.0, 1e-12);
}

TEST(Coplanarity, SkewAt45DegreesIsOneMinusSin45) {
  // b tilted 45 deg out of a's plane: planes at 45 deg, cop = 1 - sin 45.
  const auto a = p3({0, 0, 0}, {1, 0, 0});
  const auto b = p3({0, 1, 0}, {1, 0, 1});
  EXPECT_NEAR(coplanarity(a, b), 1.0 - std::sqrt(0.5), 1e-12);
}

TEST(Coplanarity, IndependentOfSignLengthOfOrientationAndOrder) {
  const auto a = p3({0, 0, 0}, {1, 0, 0});
  const auto b = p3({0.1, 0.3, 0.05}, {0.3, 0.2, 0.9});
  const double reference = coplanarity(a, b);
  EXPECT_GT(reference, 0.01);  // neither extreme, so the symmetries are tested on a generic value
  EXPECT_LT(reference, 0.95);
  EXPECT_NEAR(coplanarity(b, a), reference, 1e-12);
  EXPECT_NEAR(coplanarity(p3(a.position, -3 * a.orientation), b), reference, 1e-12);
  EXPECT_NEAR(coplanarity(a, p3(b.position, -b.orientation)), reference, 1e-12);
}

TEST(Coplanarity, PrimitiveAlongTheJoiningLineAndCoincidentPositionsScoreOne) {
  const auto a = p3({0, 0, 0}, {1, 0, 0});
  EXPECT_NEAR(coplanarity(a, p3({0.2, 0, 0}, {0, 0, 1})), 1.0, 1e-12);
  EXPECT_NEAR(coplanarity(a, p3({0, 0, 0}, {0, 0, 1})), 1.0, 1e-12);
}

// --- collinearity ------------------------------------------------------------

TEST(Collinearity, OneStraightLineScoresOne) {
  EXPECT_NEAR(collinearity(p2(0, 0, 0.3), p2(10 * std::cos(0.3), 10 * std::sin(0.3), 0.3)), 1.0, 1e-12);
  // An orientation just below pi is almost the same undirected line as 0.
  EXPECT_NEAR(collinearity(p2(0, 0, 0), p2(10, 0, kPi - 1e-9)), 1.0, 1e-8);
}

TEST(Collinearity, ParallelSideBySideScoresZero) {
  EXPECT_NEAR(collinearity(p2(0, 0, 0), p2(0, 10, 0)), 0.0, 1e-12);
}

TEST(Collinearity, KnownIntermediateValueAndSymmetry) {
  // α_a = 0, α_b = 60 deg: col = 1 - sin 30 deg.
  const auto a = p2(0, 0, 0), b = p2(10, 0, kPi / 3);
  EXPECT_NEAR(collinearity(a, b), 0.5, 1e-12);
  EXPECT_NEAR(collinearity(b, a), 0.5, 1e-12);
}

TEST(Collinearity, LineAngleIsReducedToHalfTurn) {
  EXPECT_NEAR(line_angle(0.1, {-1, 0}), 0.1, 1e-12);  // the joining line has no arrow either
  EXPECT_NEAR(std::abs(line_angle(kPi / 2, {1, 0})), kPi / 2, 1e-12);
}

// --- co-colority -------------------------------------------------------------

TEST(Cocolority, LeftNormalPointsUpForAnEdgeRunningRight) {
  // v grows downward, so walking along +u the left side is -v.
  const cv::Point2d n = left_normal(0);
  EXPECT_NEAR(n.x, 0, 1e-12);
  EXPECT_NEAR(n.y, -1, 1e-12);
}

TEST(Cocolority, SameFacingColourScoresOne) {
  // b lies above a (smaller v): a faces b with its left side, b faces a with
  // its right side. The surface between them is red.
  const auto a = p2(0, 0, 0, /*left=*/kRed, /*right=*/kBlue);
  const auto b = p2(0, -10, 0, /*left=*/kBlue, /*right=*/kRed);
  EXPECT_EQ(facing_colour(a, b), kRed);
  EXPECT_EQ(facing_colour(b, a), kRed);
  EXPECT_NEAR(cocolority(a, b), 1.0, 1e-6);
}

TEST(Cocolority, DifferentFacingColourScoresByScaledRgbDistance) {
  // Facing sides red and blue, the outer sides the other way round (so the
  // wrong sides would have matched).
  const auto a = p2(0, 0, 0, kRed, kBlue);
  const auto b = p2(0, -10, 0, kRed, kBlue);
  EXPECT_NEAR(cocolority(a, b), 1.0 - std::sqrt(2.0) / std::sqrt(3.0), 1e-6);
  EXPECT_NEAR(cocolority(b, a), cocolority(a, b), 1e-12);
  // Grey against red: distance sqrt(0.25 + 0.25 + 0.25).
  EXPECT_NEAR(cocolority(p2(0, 0, 0, kRed, kBlue), p2(0, -10, 0, kBlue, kGrey)), 0.5, 1e-6);
}

TEST(Cocolority, AntiparallelOrientationSwapsTheSides) {
  // The same physical edge described walking the other way (θ + pi) has its
  // left and right colours swapped; the relation must not change.
  const auto a = p2(0, 0, 0.2, kRed, kBlue);
  const auto b = p2(3, -10, 0.25, kBlue, kRed);
  const auto a_reversed = p2(0, 0, 0.2 + kPi, kBlue, kRed);
  EXPECT_EQ(facing_colour(a_reversed, b), facing_colour(a, b));
  EXPECT_NEAR(cocolority(a_reversed, b), cocolority(a, b), 1e-6);
  EXPECT_NEAR(cocolority(a, b), 1.0, 1e-6);
}

namespace oac::vision {
namespace {

// Two primitives of one straight edge, one of them a little off the edge's
// line: within 3° it spans no plane of its own (co-planar whatever the other
// does); beyond, the planes are compared.
TEST(Coplanarity, NearlyAlongTheJoiningLineSpansNoPlane) {
  const double deg = 3.14159265358979323846 / 180;
  const Primitive3D b = p3({0, 0, 0}, {0, 0, 1});  // its plane with v = X is the XZ plane
  const Primitive3D a2 = p3({0.02, 0, 0}, {std::cos(2 * deg), std::sin(2 * deg), 0});  // 2° off X, in XY
  EXPECT_DOUBLE_EQ(coplanarity(a2, b), 1.0);
  const Primitive3D a10 = p3({0.02, 0, 0}, {std::cos(10 * deg), std::sin(10 * deg), 0});  // 10° off: plane XY
  EXPECT_NEAR(coplanarity(a10, b), 0.0, 1e-12);  // XY against XZ: perpendicular planes
}

}  // namespace
}  // namespace oac::vision
