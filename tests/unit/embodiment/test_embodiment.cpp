// Temporary embodiment ([G] §4.1): the body image learned from the robot's own
// motion, on synthetic primitives (end to end on the rendered cell:
// tests/e2e/test_embodiment_cli.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "embodiment/body_image.hpp"
#include "embodiment/boredom.hpp"

using oac::embodiment::BodyImage;

namespace {

// A TCP pose that wanders: each frame a new place and turn above the table.
Eigen::Isometry3d wander(int k) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(0.4 * std::sin(1.3 * k), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.45 + 0.06 * std::sin(0.9 * k), 0.05 * std::cos(1.7 * k), -0.05 + 0.03 * std::sin(2.3 * k));
  return T;
}

// The gripper's outline, fixed in the TCP frame.
std::vector<Eigen::Vector3d> gripper_in_tcp() {
  std::vector<Eigen::Vector3d> g;
  for (int i = 0; i < 12; ++i) g.emplace_back(-0.03 + 0.005 * i, 0.015, -0.02);
  for (int i = 0; i < 12; ++i) g.emplace_back(-0.03 + 0.005 * i, -0.015, -0.02);
  return g;
}

std::vector<Eigen::Vector3d> table_points() {
  std::vector<Eigen::Vector3d> t;
  for (int i = 0; i < 20; ++i) t.emplace_back(0.35 + 0.01 * i, -0.15, -0.2);
  return t;
}

auto everywhere = [](const Eigen::Vector3d&) { return true; };

std::vector<Eigen::Vector3d> seen(const Eigen::Isometry3d& tcp, const std::vector<Eigen::Vector3d>& in_tcp,
                                  const std::vector<Eigen::Vector3d>& world) {
  std::vector<Eigen::Vector3d> out = world;
  for (const auto& q : in_tcp) out.push_back(tcp * q);
  return out;
}

}  // namespace

TEST(BodyImage, WhatMovesWithTheMotorCommandsBecomesBodyAndTheTableDoesNot) {
  BodyImage body;
  const auto gripper = gripper_in_tcp();
  const auto table = table_points();
  oac::embodiment::FrameUpdate u;
  for (int k = 0; k < 6; ++k) u = body.update(seen(wander(k), gripper, table), wander(k), everywhere);
  ASSERT_EQ(u.body.size(), table.size() + gripper.size());
  for (std::size_t i = 0; i < table.size(); ++i) EXPECT_FALSE(u.body[i]);
  for (std::size_t i = table.size(); i < u.body.size(); ++i) EXPECT_TRUE(u.body[i]);
}

TEST(BodyImage, WithoutMotionThereIsNoBody) {
  BodyImage body;
  const auto gripper = gripper_in_tcp();
  oac::embodiment::FrameUpdate u;
  for (int k = 0; k < 10; ++k) u = body.update(seen(wander(0), gripper, table_points()), wander(0), everywhere);
  EXPECT_FALSE(u.evidence);
  EXPECT_EQ(body.body_points(), 0);
  EXPECT_TRUE(body.points().empty());
}

TEST(BodyImage, SomethingNearTheGripperMovingOnItsOwnIsNotIntegrated) {
  BodyImage body;
  oac::Rng rng(5);
  const auto gripper = gripper_in_tcp();
  int drifter_body = 0, drifter_seen = 0;
  for (int k = 0; k < 20; ++k) {
    const Eigen::Isometry3d tcp = wander(k);
    // A small box's edge 6-9 cm from the TCP, at a new place every frame.
    const Eigen::Vector3d centre(rng.uniform(-0.09, 0.09), rng.uniform(-0.09, 0.09), 0.0);
    std::vector<Eigen::Vector3d> drifter;
    for (int i = 0; i < 6; ++i) drifter.push_back(tcp * (centre + Eigen::Vector3d(0.005 * i, 0, 0)));
    auto all = seen(tcp, gripper, drifter);
    const auto u = body.update(all, tcp, everywhere);
    if (k < 5) continue;
    for (std::size_t i = 0; i < drifter.size(); ++i) drifter_body += u.body[i], ++drifter_seen;
  }
  EXPECT_EQ(drifter_body, 0) << "of " << drifter_seen;
  // The gripper itself was learned all the same.
  const auto labels = body.label(seen(wander(20), gripper, {}), wander(20));
  EXPECT_EQ(std::count(labels.begin(), labels.end(), true), static_cast<long>(gripper.size()));
}

TEST(BodyImage, AHeldToolJoinsFromTheBodyOutwardAndLeavesWhenLetGo) {
  BodyImage body;
  const auto gripper = gripper_in_tcp();
  for (int k = 0; k < 6; ++k) body.update(seen(wander(k), gripper, {}), wander(k), everywhere);
  // A stick held in the fingers, reaching 20 cm out: beyond the first
  // candidates' reach from the TCP, so its far end can only join through the
  // parts nearer the hand (proximity, [G] §2).
  std::vector<Eigen::Vector3d> stick;
  for (int i = 0; i < 40; ++i) stick.emplace_back(0.0, 0.02 + 0.005 * i, 0.01);
  // How much of the stick, as it would be held now, the body image covers.
  auto stick_covered = [&](int k) {
    const auto labels = body.label(seen(wander(k), stick, {}), wander(k));
    return static_cast<double>(std::count(labels.begin(), labels.end(), true)) / static_cast<double>(stick.size());
  };
  std::vector<double> covered;
  int near_first = -1, far_first = -1;
  for (int k = 6; k < 30; ++k) {
    auto tool = gripper;
    tool.insert(tool.end(), stick.begin(), stick.end());
    body.update(seen(wander(k), tool, {}), wander(k), everywhere);
    covered.push_back(stick_covered(k));
    const auto ends = body.label({wander(k) * stick.front(), wander(k) * stick.back()}, wander(k));
    if (near_first < 0 && ends[0]) near_first = k;
    if (far_first < 0 && ends[1]) far_first = k;
  }
  EXPECT_EQ(covered.front(), 0.0);
  EXPECT_EQ(covered.back(), 1.0);
  // Step by step: the near end joined before the far end.
  ASSERT_GE(near_first, 0);
  ASSERT_GE(far_first, 0);
  EXPECT_LT(near_first, far_first);
  const auto end = body.farthest_body_point();
  ASSERT_TRUE(end.has_value());
  EXPECT_NEAR(end->norm(), stick.back().norm(), 0.02);
  // Let go: the stick lies still on the table while the hand moves on.
  std::vector<Eigen::Vector3d> dropped;
  for (const auto& q : stick) dropped.push_back(wander(29) * q);
  int frames_to_leave = -1;
  for (int k = 30; k < 60 && frames_to_leave < 0; ++k) {
    body.update(seen(wander(k), gripper, dropped), wander(k), everywhere);
    if (stick_covered(k) == 0.0) frames_to_leave = k - 30;
  }
  EXPECT_GE(frames_to_leave, 1);  // not at once: the image forgets gradually
  const auto still = body.label(seen(wander(59), gripper, {}), wander(59));
  EXPECT_EQ(std::count(still.begin(), still.end(), true), static_cast<long>(gripper.size()));
  // And the dropped stick is world.
  const auto labels = body.label(dropped, wander(59));
  EXPECT_EQ(std::count(labels.begin(), labels.end(), true), 0);
}

// Boredom ([G] §4.1 F, §5): predicted moves one after the other make the
// robot bored; a surprise or another OAC starts the count again.
TEST(Boredom, GrowsOnlyWithPredictedMovesAndFiresAtTheThreshold) {
  oac::embodiment::Boredom boredom({0.25, 4});  // Φ_B = 4 here
  // The tool still joining the body image: much of what moves is unpredicted.
  for (double p : {0.9, 0.6, 0.4}) EXPECT_FALSE(boredom.after_move(p, true).bored);
  EXPECT_EQ(boredom.b(), 0);
  EXPECT_FALSE(boredom.after_move(0.1, true).bored);
  EXPECT_FALSE(boredom.after_move(0.2, true).bored);
  EXPECT_EQ(boredom.b(), 2);
  // Nothing near the body moved: the move tells nothing either way.
  const auto blind = boredom.after_move(0.0, false);
  EXPECT_EQ(blind.b, 2);
  EXPECT_EQ(blind.reason, "nothing observed");
  // A surprise starts the count again.
  const auto surprise = boredom.after_move(0.5, true);
  EXPECT_EQ(surprise.b, 0);
  EXPECT_EQ(surprise.reason, "surprise");
  for (int k = 1; k < 4; ++k) EXPECT_FALSE(boredom.after_move(0.05, true).bored) << k;
  // Another OAC (a push) in between resets B (box lines 17-18).
  boredom.other_oac();
  EXPECT_EQ(boredom.b(), 0);
  for (int k = 1; k < 4; ++k) EXPECT_FALSE(boredom.after_move(0.05, true).bored) << k;
  const auto fourth = boredom.after_move(0.05, true);
  EXPECT_TRUE(fourth.bored);
  EXPECT_EQ(fourth.b, 4);
  EXPECT_EQ(fourth.reason, "predicted");
}

// The body image's prediction of a motion: while a held stick is joining,
// part of what moves near the body is unpredicted; once joined, none is.
TEST(BodyImage, WhatAHeldToolDoesBecomesPredictable) {
  BodyImage body;
  const auto gripper = gripper_in_tcp();
  for (int k = 0; k < 6; ++k) body.update(seen(wander(k), gripper, {}), wander(k), everywhere);
  std::vector<Eigen::Vector3d> tool = gripper;
  for (int i = 0; i < 20; ++i) tool.emplace_back(0.0, 0.02 + 0.005 * i, 0.01);
  std::vector<double> p;
  for (int k = 6; k < 24; ++k) {
    const auto u = body.update(seen(wander(k), tool, table_points()), wander(k), everywhere);
    ASSERT_GT(u.moving_near_body, 0);
    p.push_back(u.unpredictability());
  }
  EXPECT_GT(p.front(), 0.3);   // the stick is new: nearly half of what moves
  EXPECT_EQ(p.back(), 0.0);    // joined: all of it predicted
}
