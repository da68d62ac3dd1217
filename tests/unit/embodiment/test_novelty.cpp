// Novelty ([G] §4.1, process G) and the held tool's part of the body image,
// on synthetic primitives: what is new in the scene, and what a held tool
// added to the body.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "embodiment/body_image.hpp"
#include "embodiment/novelty.hpp"

using oac::embodiment::BodyImage;
using oac::embodiment::NovelGroup;
using oac::embodiment::NoveltyDetector;
using oac::embodiment::NoveltyParams;

namespace {

constexpr double kTableZ = -0.25;

// The TCP high above the table, fingers down.
Eigen::Isometry3d tcp_above_table(double x = 0.45) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, 0.0, kTableZ + 0.25);
  return T;
}

// A row of `n` points `step` apart along x, from `from`.
std::vector<Eigen::Vector3d> row(const Eigen::Vector3d& from, int n, double step) {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) out.push_back(from + Eigen::Vector3d(step * i, 0, 0));
  return out;
}

std::vector<Eigen::Vector3d> joined(std::vector<Eigen::Vector3d> a, const std::vector<Eigen::Vector3d>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Objects already on the table, a few centimetres high.
std::vector<Eigen::Vector3d> known_scene() { return row({0.30, -0.20, kTableZ + 0.03}, 10, 0.01); }

// An object entering: 12 primitives 1 cm apart, 3 cm above the table.
std::vector<Eigen::Vector3d> newcomer() { return row({0.50, 0.10, kTableZ + 0.03}, 12, 0.01); }

void observe(NoveltyDetector& novelty, const std::vector<Eigen::Vector3d>& points, const BodyImage& body = BodyImage()) {
  novelty.observe(points, std::vector<bool>(points.size(), false), tcp_above_table(), body);
}

}  // namespace

TEST(Novelty, AnObjectThatEntersIsNewOnceAndTheKnownSceneIsNot) {
  NoveltyDetector novelty({}, kTableZ);
  observe(novelty, known_scene());
  observe(novelty, known_scene());
  EXPECT_TRUE(novelty.last_new().empty());
  EXPECT_EQ(novelty.largest_new_group().size(), 0);

  const auto scene = joined(known_scene(), newcomer());
  observe(novelty, scene);
  const NovelGroup group = novelty.largest_new_group();
  ASSERT_EQ(group.size(), 12);
  EXPECT_TRUE(novelty.is_new_object(group));
  EXPECT_EQ(group.members.front(), 10);  // indices into the frame's primitives: after the known ten
  EXPECT_NEAR(group.centre.x(), 0.555, 1e-12);
  EXPECT_NEAR(group.centre.y(), 0.10, 1e-12);

  // Seen once, it is known: the next frame has nothing new.
  observe(novelty, scene);
  EXPECT_EQ(novelty.largest_new_group().size(), 0);
}

TEST(Novelty, AGroupNeedsTheMinimumSizeAndSingleLinkageJoinsWithinThreeCentimetres) {
  NoveltyParams p;
  p.min_group_size = 6;
  NoveltyDetector novelty(p, kTableZ);
  observe(novelty, known_scene());
  // Five primitives 2.5 cm apart (one chain), and six 3.5 cm apart (six groups of one).
  const auto chain = row({0.50, 0.10, kTableZ + 0.03}, 5, 0.025);
  const auto sparse = row({0.40, -0.10, kTableZ + 0.03}, 6, 0.035);
  observe(novelty, joined(sparse, chain));
  const NovelGroup group = novelty.largest_new_group();
  EXPECT_EQ(group.size(), 5);
  EXPECT_EQ(group.members.front(), 6);
  EXPECT_FALSE(novelty.is_new_object(group));  // 5 < 6
  EXPECT_EQ(novelty.last_new().size(), 11u);
}

TEST(Novelty, TheBodyTheArmAboveTheTableAndWhatIsNearTheTcpAreNeverNew) {
  const auto fresh = newcomer();
  {
    NoveltyDetector novelty({}, kTableZ);
    observe(novelty, known_scene());
    novelty.observe(fresh, std::vector<bool>(fresh.size(), true), tcp_above_table(), BodyImage());  // labelled body
    EXPECT_TRUE(novelty.last_new().empty());
    // Not remembered as the world's: once not body, they are new.
    observe(novelty, fresh);
    EXPECT_EQ(novelty.largest_new_group().size(), 12);
  }
  {
    // Higher above the table than max_height (12 cm): the arm's links.
    NoveltyDetector novelty({}, kTableZ);
    observe(novelty, row({0.50, 0.10, kTableZ + 0.13}, 12, 0.01));
    EXPECT_TRUE(novelty.last_new().empty());
  }
  {
    // Within tcp_proximity (12 cm) of the TCP, low over the table.
    NoveltyDetector novelty({}, kTableZ);
    Eigen::Isometry3d low = tcp_above_table(0.55);
    low.translation() = Eigen::Vector3d(0.55, 0.10, kTableZ + 0.10);
    novelty.observe(fresh, std::vector<bool>(fresh.size(), false), low, BodyImage());
    EXPECT_TRUE(novelty.last_new().empty());
  }
}

TEST(Novelty, PrimitivesNearABodyPointAreNotNew) {
  // A body image that reaches beyond tcp_proximity (12 cm): a held stick's
  // points 10 cm below the TCP, from its axis out to 7 cm, which join one
  // after the other while the TCP moves.
  BodyImage body;
  const std::vector<Eigen::Vector3d> stick{{0.0, 0.0, 0.10}, {0.035, 0.0, 0.10}, {0.07, 0.0, 0.10}};
  auto tcp_at = [](int k) {
    Eigen::Isometry3d T = tcp_above_table();
    T.translation() = Eigen::Vector3d(0.45, -0.05 + 0.03 * (k % 4), kTableZ + 0.20);  // across the stick
    return T;
  };
  for (int k = 0; k < 20; ++k) {
    std::vector<Eigen::Vector3d> world;
    for (const auto& q : stick) world.push_back(tcp_at(k) * q);
    body.update(world, tcp_at(k), [](const Eigen::Vector3d&) { return true; });
  }
  ASSERT_EQ(body.body_points(), 3);
  const Eigen::Isometry3d tcp = tcp_at(19);
  // 10 cm above the table, 14 cm from the TCP: 3 cm from the stick's end, and 8 cm.
  const std::vector<Eigen::Vector3d> near_end{tcp * Eigen::Vector3d(0.10, 0.0, 0.10)};
  const std::vector<Eigen::Vector3d> far{tcp * Eigen::Vector3d(0.15, 0.0, 0.10)};
  NoveltyDetector novelty({}, kTableZ);
  novelty.observe(near_end, {false}, tcp, body);
  EXPECT_TRUE(novelty.last_new().empty());  // within body_proximity (4 cm)
  novelty.observe(far, {false}, tcp, body);
  EXPECT_EQ(novelty.last_new().size(), 1u);
}

TEST(HeldTool, ItsPartIsTheBodyBornSinceTheGraspBeyondTheGripperAtFingerHeight) {
  // Body before the grasp (the gripper, 3 cm off the axis) and after it (a
  // stick from 2 to 20 cm off the axis, and a point above the fingers).
  BodyImage body;
  std::vector<Eigen::Vector3d> gripper{{0.03, 0.0, 0.0}, {-0.03, 0.0, 0.0}};
  std::vector<Eigen::Vector3d> stick;
  for (int i = 0; i < 10; ++i) stick.emplace_back(0.0, 0.02 + 0.02 * i, 0.01);
  const Eigen::Vector3d above_fingers(0.0, 0.10, -0.05);
  auto frame = [&](int k, const std::vector<Eigen::Vector3d>& in_tcp) {
    const Eigen::Isometry3d tcp = tcp_above_table(0.40 + 0.02 * (k % 5));
    std::vector<Eigen::Vector3d> world;
    for (const auto& q : in_tcp) world.push_back(tcp * q);
    body.update(world, tcp, [](const Eigen::Vector3d&) { return true; });
  };
  for (int k = 0; k < 5; ++k) frame(k, gripper);
  const int grasp = body.frames();
  auto held = joined(joined(gripper, stick), {above_fingers});
  for (int k = 5; k < 25; ++k) frame(k, held);

  const auto part = oac::embodiment::held_tool_points(body, grasp, 0.06);
  ASSERT_FALSE(part.empty());
  for (const auto& q : part) {
    EXPECT_GT(q.head<2>().norm(), 0.06);
    EXPECT_GT(q.z(), oac::embodiment::kFingerHeightInTcp);
  }
  // The stick beyond 6 cm: 0.08 ... 0.20, seven points; not the gripper, not above the fingers.
  EXPECT_EQ(part.size(), 7u);
  const auto end = oac::embodiment::held_tool_end(body, grasp, 0.06);
  ASSERT_TRUE(end);
  EXPECT_NEAR(end->y(), 0.20, 0.013);
  // Born before the grasp counts for nothing: from frame 0 the gripper is
  // beyond a reach of 2 cm too.
  EXPECT_EQ(oac::embodiment::held_tool_points(body, 0, 0.02).size(), oac::embodiment::held_tool_points(body, grasp, 0.02).size() + 2);
}
