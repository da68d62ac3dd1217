// invalid_grasp_reason: what makes a proposed grasp impossible to try (a
// strategy, in or out of process, may propose anything), each case on its own
// so that a check that stops working shows by name.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "strategies/proposal.hpp"

namespace {

using oac::strategies::invalid_grasp_reason;
using oac::strategies::ProposedGrasp;

// A grasp from above in the middle of the workspace, fingers 5 cm apart.
ProposedGrasp good_grasp() {
  ProposedGrasp g;
  g.tcp.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  g.tcp.translation() = Eigen::Vector3d(0.5, 0.0, 0.1);
  g.opening = 0.05;
  return g;
}

bool says(const ProposedGrasp& g, const std::string& part) {
  return invalid_grasp_reason(g).find(part) != std::string::npos;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(InvalidGraspReason, AGoodGraspHasNone) {
  EXPECT_EQ(invalid_grasp_reason(good_grasp()), "");
  ProposedGrasp g = good_grasp();
  g.approach_distance = 0.1;
  g.target_point = Eigen::Vector3d(0.5, 0, 0);
  g.opening = 0.068;  // wide open is within range
  EXPECT_EQ(invalid_grasp_reason(g), "");
}

TEST(InvalidGraspReason, NumbersThatAreNotFinite) {
  ProposedGrasp g = good_grasp();
  g.tcp.translation()[1] = kNaN;
  EXPECT_TRUE(says(g, "not finite")) << invalid_grasp_reason(g);
  g = good_grasp();
  g.tcp.linear()(2, 2) = kInf;
  EXPECT_TRUE(says(g, "not finite"));
  g = good_grasp();
  g.opening = kNaN;
  EXPECT_TRUE(says(g, "opening is not finite"));
  g = good_grasp();
  g.approach_distance = kInf;
  EXPECT_TRUE(says(g, "approach distance is not finite"));
  g = good_grasp();
  g.target_point = Eigen::Vector3d(0.5, kNaN, 0);
  EXPECT_TRUE(says(g, "target point is not finite"));
  g = good_grasp();
  g.score = -kInf;
  EXPECT_TRUE(says(g, "score is not finite"));
}

TEST(InvalidGraspReason, RotationNotOrthonormal) {
  ProposedGrasp g = good_grasp();
  g.tcp.linear() *= 1.1;
  EXPECT_TRUE(says(g, "not orthonormal")) << invalid_grasp_reason(g);
  g = good_grasp();
  g.tcp.linear()(0, 1) = 0.01;  // a shear, each column still about unit length
  EXPECT_TRUE(says(g, "not orthonormal"));
}

TEST(InvalidGraspReason, Reflection) {
  ProposedGrasp g = good_grasp();
  g.tcp.linear().col(0) *= -1;  // orthonormal, det -1
  EXPECT_TRUE(says(g, "reflection")) << invalid_grasp_reason(g);
}

TEST(InvalidGraspReason, OpeningOutsideThePG70sRange) {
  ProposedGrasp g = good_grasp();
  g.opening = 0.08;
  EXPECT_TRUE(says(g, "outside the PG70's range")) << invalid_grasp_reason(g);
  g.opening = -0.001;
  EXPECT_TRUE(says(g, "outside the PG70's range"));
}

TEST(InvalidGraspReason, ApproachDistanceOutsideItsRange) {
  ProposedGrasp g = good_grasp();
  g.approach_distance = 0.6;
  EXPECT_TRUE(says(g, "approach distance")) << invalid_grasp_reason(g);
  g.approach_distance = -0.01;
  EXPECT_TRUE(says(g, "approach distance"));
}

TEST(InvalidGraspReason, TcpOutsideTheWorkspaceOnEachAxis) {
  for (int axis = 0; axis < 3; ++axis)
    for (const double offset : {-2.0, 2.0}) {
      ProposedGrasp g = good_grasp();
      g.tcp.translation()[axis] += offset;
      EXPECT_TRUE(says(g, "outside the robot's workspace")) << "axis " << axis << " offset " << offset;
    }
}

}  // namespace
