// The brim grasp of [B] §3.2, eq. (6): geometry of the grasp frame, the
// opening, and the order in which the manifold over t is offered.
#include <gtest/gtest.h>

#include <cmath>

#include "grasp/brim.hpp"

using namespace oac;

namespace {

grasp::BrimCircle tilted_circle() {
  grasp::BrimCircle c;
  c.centre = {0.50, 0.10, -0.15};
  c.normal = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()) * Eigen::Vector3d::UnitZ();
  c.radius = 0.040;
  return c;
}

Eigen::Matrix3d R_of(const grasp::GraspHypothesis& g) { return g.tcp.linear(); }

}  // namespace

TEST(BrimGrasp, Equation6PlacesTheFingertipsOnTheWallBelowTheBrim) {
  const auto c = tilted_circle();
  const grasp::BrimParams p;
  const Eigen::Vector3d u = grasp::standard_u(c, Eigen::Vector3d::Zero());
  for (double t : {0.0, 0.7, 2.0, -2.5}) {
    const auto g = grasp::brim_grasp(c, u, t, p);
    const Eigen::Vector3d pos = g.tcp.translation();
    const Eigen::Vector3d rel = pos - c.centre;
    // The finger ends h below the brim's plane along -n (the TCP 18 mm
    // above them), and R from the axis.
    EXPECT_NEAR(rel.dot(c.normal), -p.depth + p.tcp_to_finger_end, 1e-12);
    EXPECT_NEAR((pos + p.tcp_to_finger_end * R_of(g).col(2) - c.centre).dot(c.normal), -p.depth, 1e-12);
    EXPECT_NEAR((rel - rel.dot(c.normal) * c.normal).norm(), c.radius, 1e-12);
    // z_G = -n; y_G (our X_TCP, the closing direction) radial through the TCP.
    const Eigen::Matrix3d R = g.tcp.linear();
    EXPECT_LT((R.col(2) + c.normal).norm(), 1e-12);
    const Eigen::Vector3d radial = (rel - rel.dot(c.normal) * c.normal).normalized();
    EXPECT_LT((R.col(0) - radial).norm(), 1e-12);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    // The radial direction is cos t u + sin t (n x u).
    EXPECT_LT((radial - (std::cos(t) * u + std::sin(t) * c.normal.cross(u))).norm(), 1e-12);
    EXPECT_EQ(g.type, grasp::GraspType::closing);
    EXPECT_EQ(g.label, "brim");
  }
}

TEST(BrimGrasp, ANormalPointingDownIsTheSameCircle) {
  auto up = tilted_circle();
  auto down = up;
  down.normal = -up.normal;
  const auto a = grasp::brim_grasps(up, Eigen::Vector3d::Zero());
  const auto b = grasp::brim_grasps(down, Eigen::Vector3d::Zero());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_TRUE(a[k].tcp.isApprox(b[k].tcp, 1e-12));
  // Fingers point down into the opening.
  EXPECT_LT(a[0].tcp.linear().col(2).z(), 0);
}

TEST(BrimGrasp, TheOpeningIsTheDiameterWithinTheStroke) {
  const grasp::BrimParams p;
  EXPECT_DOUBLE_EQ(grasp::brim_opening(0.015, p), 0.030);   // a cap: 2R
  EXPECT_DOUBLE_EQ(grasp::brim_opening(0.040, p), 0.068);   // a mug: the stroke, not more
  EXPECT_DOUBLE_EQ(grasp::brim_opening(0.005, p), p.min_opening);
  // With the TCP on the wall, the inner finger never passes the axis.
  for (double r : {0.012, 0.02, 0.033, 0.05, 0.11}) EXPECT_LE(grasp::brim_opening(r, p) / 2, r + 1e-12);
}

TEST(BrimGrasp, TheStandardTComesFirstThenEverFartherFromIt) {
  auto c = tilted_circle();
  c.normal = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d robot_base = Eigen::Vector3d::Zero();
  grasp::BrimParams p;
  p.samples = 12;
  const auto grasps = grasp::brim_grasps(c, robot_base, p, 100);
  ASSERT_EQ(grasps.size(), 12u);
  // t = 0 takes the near side of the brim, towards the robot base.
  const Eigen::Vector2d to_base = (robot_base - c.centre).head<2>().normalized();
  const Eigen::Vector2d first = (grasps[0].tcp.translation() - c.centre).head<2>().normalized();
  EXPECT_GT(first.dot(to_base), 1 - 1e-12);
  double previous_angle = -1;
  for (std::size_t k = 0; k < grasps.size(); ++k) {
    const Eigen::Vector2d dir = (grasps[k].tcp.translation() - c.centre).head<2>().normalized();
    const double angle = std::acos(std::clamp(dir.dot(to_base), -1.0, 1.0));
    EXPECT_GE(angle, previous_angle - 1e-9) << k;
    previous_angle = angle;
    if (k > 0) {
      EXPECT_LT(grasps[k].score, grasps[k - 1].score);
    }
  }
  EXPECT_NEAR(previous_angle, M_PI, 1e-9);  // the far side last
  // Every sample distinct: the manifold is covered once.
  for (std::size_t i = 0; i < grasps.size(); ++i)
    for (std::size_t j = i + 1; j < grasps.size(); ++j)
      EXPECT_GT((grasps[i].tcp.translation() - grasps[j].tcp.translation()).norm(), 0.01);
}
