// Circle detections scored against the scene's true circles (issue 5): the
// scorer's matching rules on hand-made circles (tests/e2e/test_circle_grasp.cpp
// runs the circle grasp end to end).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "scoring/circle_scoring.hpp"

using namespace oac;

namespace {

scoring::TrueCircle brim(const Eigen::Vector3d& c, double outer, double inner, double visible = 1.0) {
  scoring::TrueCircle t;
  t.centre = c;
  t.outer_radius = outer;
  t.inner_radius = inner;
  t.brim = true;
  t.name = "brim";
  t.visible_fraction = visible;
  return t;
}

}  // namespace

TEST(CircleScoring, MatchesEachTrueCircleOnceAndCountsTheRest) {
  std::vector<scoring::TrueCircle> truth{brim({0.4, 0, -0.15}, 0.040, 0.036), brim({0.5, 0.1, -0.18}, 0.033, 0.031),
                                             brim({0.6, -0.1, -0.2}, 0.05, 0.046, 0.3)};  // mostly hidden
  scoring::TrueCircle foot = brim({0.4, 0, -0.25}, 0.040, 0.040);
  foot.brim = false;
  foot.name = "foot";
  truth.push_back(foot);
  const Eigen::Vector3d tilt = Eigen::AngleAxisd(3 * M_PI / 180, Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitZ();
  std::vector<scoring::CircleEstimate> found{
      {{0.402, 0, -0.15}, -tilt, 0.0362},          // the first brim's inner face, normal flipped: same plane
      {{0.4005, 0, -0.15}, Eigen::Vector3d::UnitZ(), 0.0399},  // a second detection of it, closer
      {{0.4, 0, -0.25}, Eigen::Vector3d::UnitZ(), 0.040},     // the foot: not false, not recall
      {{0.7, 0.3, -0.2}, Eigen::Vector3d::UnitZ(), 0.03},     // nothing there
      {{0.5, 0.1, -0.18}, Eigen::Vector3d::UnitX(), 0.033}};  // the second brim's place, wrong plane
  const auto s = scoring::score_circles(truth, found);
  EXPECT_EQ(s.visible_brims, 2);  // the hidden one does not count for recall
  EXPECT_EQ(s.detected_brims, 1);
  EXPECT_EQ(s.detection_of_truth[0], 1);  // the closer centre takes it
  EXPECT_EQ(s.detections[0].truth, -1);
  EXPECT_EQ(s.duplicates, 1);
  EXPECT_EQ(s.detections[2].truth, 3);
  EXPECT_EQ(s.false_circles, 2);  // nowhere, and the wrong plane
  EXPECT_NEAR(s.detections[1].centre_error, 0.0005, 1e-12);
  EXPECT_NEAR(s.detections[1].radius_error, 0.0001, 1e-12);  // to the outer face
  const auto only_inner = scoring::score_circles(truth, {found[0]});
  EXPECT_NEAR(only_inner.detections[0].radius_error, 0.0002, 1e-12);  // to the inner face
  EXPECT_NEAR(only_inner.detections[0].normal_error_deg, 3.0, 1e-9);
}
