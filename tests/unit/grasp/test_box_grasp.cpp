// Box-face grasps for the PG70 ([C] §IV-B adapted, docs/boxes.md) on
// hand-made box trees (tests/e2e/test_box_grasp_cli.cpp runs the `box_grasp`
// experiment end to end).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "grasp/box_grasps.hpp"

namespace {

using namespace oac;
using namespace oac::grasp;

// A tree of one box (no split) standing on the table z = -0.25.
BoxTree one_box(const Eigen::Vector3d& half, double yaw = 0.0) {
  BoxTree t;
  BoxNode n;
  n.box.center = Eigen::Vector3d(0.45, 0.0, -0.25 + half.z());
  n.box.rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  n.box.half_extents = half;
  t.nodes.push_back(n);
  return t;
}

vision::Plane table() {
  vision::Plane p;
  p.normal = Eigen::Vector3d::UnitZ();
  p.offset = 0.25;
  return p;
}

TEST(BoxFaceGrasps, TeaBoxGetsTopGraspsAcrossItsWidthOnlyAndNoneFromBelow) {
  // 10 x 5 x 5 cm: the 10 cm length never fits the 68 mm opening.
  const BoxTree t = one_box({0.05, 0.025, 0.025}, 0.3);
  BoxGraspCounts c;
  auto grasps = box_face_grasps(t, table(), {}, &c);
  EXPECT_EQ(c.faces, 6);
  EXPECT_EQ(c.faces_into_table, 1);  // the bottom
  ASSERT_FALSE(grasps.empty());
  for (const auto& g : grasps) {
    EXPECT_NEAR(g.width, 0.05, 1e-12) << "only the 5 cm width fits between the fingers";
    EXPECT_EQ(g.closing_axis, 1);
    // Approach along the negative face normal; fingers close along the box's Y axis.
    const Eigen::Vector3d n = g.face_sign * t.nodes[0].box.rotation.col(g.face_axis);
    EXPECT_NEAR(g.grasp.tcp.linear().col(2).dot(-n), 1.0, 1e-12);
    EXPECT_NEAR(std::abs(g.grasp.tcp.linear().col(0).dot(t.nodes[0].box.rotation.col(1))), 1.0, 1e-12);
    EXPECT_NEAR(g.grasp.tcp.linear().determinant(), 1.0, 1e-12);
  }
  // The top face: the TCP 18 mm less deep than the finger ends, 0.6 x 5 cm below the top.
  const auto top = std::find_if(grasps.begin(), grasps.end(), [](const BoxFaceGrasp& g) { return g.face_axis == 2; });
  ASSERT_NE(top, grasps.end());
  EXPECT_NEAR(top->grasp.tcp.translation().z(), -0.25 + 0.05 - (0.030 - 0.018), 1e-12);
  // The two end faces (normal along the length) close across the width
  // horizontally: the fingers are 30 mm wide, centred 25 mm up: 10 mm clear.
  EXPECT_EQ(std::count_if(grasps.begin(), grasps.end(), [](const BoxFaceGrasp& g) { return g.face_axis == 0; }), 2);
  // Side faces (normal along the width) would close across the length (too
  // wide) or the height (a finger under the table), as would the end faces
  // across the height; the top across the length is too wide.
  EXPECT_EQ(std::count_if(grasps.begin(), grasps.end(), [](const BoxFaceGrasp& g) { return g.face_axis == 1; }), 0);
  EXPECT_EQ(c.fingers_below_table, 4);
  EXPECT_EQ(c.too_wide, 3);
  EXPECT_EQ(c.hypotheses, 3);
  rank_box_grasps(grasps, t);
  EXPECT_EQ(grasps.front().face_axis, 2) << "the vertical (top) grasp ranks first";
  EXPECT_NEAR(grasps.front().grasp.score, 1.1, 1e-12);
}

TEST(BoxFaceGrasps, AWideBoxHasNoGraspAndTouchingBoxesHideTheirSharedFaces) {
  EXPECT_TRUE(box_face_grasps(one_box({0.10, 0.06, 0.04}), table()).empty());
  // Two 4 cm cubes side by side along x, touching: the faces between them go.
  BoxTree t;
  for (double x : {0.43, 0.47}) {
    BoxNode n;
    n.box.center = {x, 0.0, -0.23};
    n.box.half_extents = {0.02, 0.02, 0.02};
    t.nodes.push_back(n);
  }
  BoxNode root;
  root.box.center = {0.45, 0.0, -0.23};
  root.box.half_extents = {0.04, 0.02, 0.02};
  t.nodes.insert(t.nodes.begin(), root);  // the root box around both
  t.nodes[0].split = true;
  t.nodes[0].children[0] = 1;
  t.nodes[0].children[1] = 2;
  t.nodes[1].parent = t.nodes[2].parent = 0;
  BoxGraspCounts c;
  const auto grasps = box_face_grasps(t, table(), {}, &c);
  EXPECT_EQ(c.faces, 18);  // the root's six ([C] grasps the root box too) and the leaves'
  EXPECT_EQ(c.faces_touching_box, 2);
  for (const auto& g : grasps)
    if (g.leaf != 0) {
      EXPECT_FALSE(g.face_axis == 0 && ((g.leaf == 1) == (g.face_sign == 1)));
    }
  // The root's top: closing across its 4 cm width only (8 cm is too wide).
  EXPECT_EQ(std::count_if(grasps.begin(), grasps.end(), [](const BoxFaceGrasp& g) { return g.leaf == 0 && g.face_axis == 2; }), 1);
}

TEST(BoxFaceGrasps, FingersThatWouldStartInsideTheObjectAreLeftOut) {
  // A 3 cm slab box of a top face whose object is 8 cm wide across the
  // fingers: the open fingers (at +-34 mm) would start in the object's points.
  const BoxTree t = one_box({0.05, 0.015, 0.025});
  std::vector<Eigen::Vector3d> object;
  for (int i = -10; i <= 10; ++i)
    for (int j = -8; j <= 8; ++j) object.push_back({0.45 + 0.005 * i, 0.005 * j, -0.20});  // the 8 cm wide top
  BoxGraspCounts without, with;
  const auto a = box_face_grasps(t, table(), {}, &without);
  const auto b = box_face_grasps(t, table(), {}, &with, &object);
  EXPECT_EQ(std::count_if(a.begin(), a.end(), [](const BoxFaceGrasp& g) { return g.face_axis == 2; }), 1);
  EXPECT_EQ(std::count_if(b.begin(), b.end(), [](const BoxFaceGrasp& g) { return g.face_axis == 2; }), 0);
  EXPECT_GE(with.fingers_in_object, 1);
  EXPECT_EQ(without.fingers_in_object, 0);
}

}  // namespace
