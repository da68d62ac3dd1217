// The box decomposition of Huebner et al. [C] §III: the approximate MVBB
// (Barequet and Har-Peled), fit-and-split, and the mesh inputs (through the
// CLI: tests/e2e/test_mvbb_cli.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>

#include <Eigen/Geometry>

#include "grasp/box_decomposition.hpp"
#include "grasp/mvbb.hpp"
#include "grasp/point_cloud.hpp"

#ifdef OACBENCH_HAVE_CGAL
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/optimal_bounding_box.h>
#endif

namespace {

using oac::grasp::OrientedBox;
using oac::grasp::PointCloud;

const char* kDuck = "/usr/share/assimp/models/Collada/duck.dae";

struct Model {
  std::string name;
  PointCloud points;
};

// The published meshes: CGAL's sample meshes from the tarball (never copied
// into the tree) and assimp's Collada duck. Loaded once for all tests.
const std::vector<Model>& models() {
  static const std::vector<Model> loaded = [] {
    std::vector<Model> out;
    for (auto& m : oac::grasp::reference_models()) out.push_back({m.name, std::move(m.points)});
    return out;
  }();
  return loaded;
}

Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q.normalized().toRotationMatrix();
}

// Clouds of several kinds: anisotropic Gaussian, a rotated slab, a few
// clusters, a nearly flat sheet.
PointCloud random_cloud(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> count(30, 3000);
  const Eigen::Matrix3d r = random_rotation(rng);
  const Eigen::Vector3d offset(unit(rng) * 5, unit(rng) * 5, unit(rng) * 5);
  PointCloud points(static_cast<std::size_t>(count(rng)));
  const int kind = static_cast<int>(seed % 4);
  std::vector<Eigen::Vector3d> centres;
  for (int c = 0; c < 4; ++c) centres.emplace_back(unit(rng), unit(rng), unit(rng));
  for (std::size_t i = 0; i < points.size(); ++i) {
    Eigen::Vector3d p;
    if (kind == 0) p = {3 * normal(rng), normal(rng), 0.3 * normal(rng)};
    else if (kind == 1) p = {unit(rng) * 2, unit(rng), unit(rng) * 0.2};
    else if (kind == 2) p = centres[i % 4] + 0.1 * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    else p = {unit(rng), unit(rng), 1e-4 * unit(rng)};
    points[i] = r * p + offset;
  }
  return points;
}

void expect_tree_contains_its_points(const oac::grasp::BoxTree& tree, const PointCloud& points, const std::string& what) {
  ASSERT_FALSE(tree.nodes.empty());
  std::size_t in_leaves = 0;
  for (std::size_t n = 0; n < tree.nodes.size(); ++n) {
    const auto& node = tree.nodes[n];
    std::size_t outside = 0;
    for (const int i : node.points) outside += node.box.contains(points[static_cast<std::size_t>(i)]) ? 0 : 1;
    EXPECT_EQ(outside, 0u) << what << ": node " << n << " of " << tree.nodes.size();
    EXPECT_GE(node.box.rotation.determinant(), 1.0 - 1e-9) << what;
    EXPECT_LT((node.box.rotation.transpose() * node.box.rotation - Eigen::Matrix3d::Identity()).norm(), 1e-9) << what;
    if (node.is_leaf()) in_leaves += node.points.size();
  }
  EXPECT_EQ(tree.nodes[0].points.size(), points.size()) << what;
  EXPECT_EQ(oac::grasp::points_outside(tree, points), 0u) << what;
  // The leaves and the dropped noise share out the cloud.
  EXPECT_EQ(in_leaves + tree.noise_points(), points.size()) << what;
}

double angle_between_axes(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized()))));
}

TEST(Mvbb, MinAreaRectangleMatchesBruteForceOverEdges) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Eigen::Vector2d> pts(5 + trial * 3);
    for (auto& p : pts) p = {2.0 * normal(rng), normal(rng)};
    // Brute force: every pair of points as a side direction (covers every hull edge).
    double brute = std::numeric_limits<double>::infinity();
    for (const auto& a : pts)
      for (const auto& b : pts) {
        if ((a - b).norm() < 1e-12) continue;
        const Eigen::Vector2d e = (b - a).normalized(), n(-e.y(), e.x());
        double lo_e = 1e300, hi_e = -1e300, lo_n = 1e300, hi_n = -1e300;
        for (const auto& p : pts) {
          lo_e = std::min(lo_e, e.dot(p)), hi_e = std::max(hi_e, e.dot(p));
          lo_n = std::min(lo_n, n.dot(p)), hi_n = std::max(hi_n, n.dot(p));
        }
        brute = std::min(brute, (hi_e - lo_e) * (hi_n - lo_n));
      }
    EXPECT_NEAR(oac::grasp::min_area_rectangle(pts).area, brute, 1e-9 * brute) << "trial " << trial;
  }
}

TEST(Mvbb, RecoversAKnownRotatedBox) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d half(0.15 + 0.1 * unit(rng), 0.1 + 0.04 * unit(rng), 0.04 + 0.02 * unit(rng));
    const Eigen::Matrix3d r = random_rotation(rng);
    const Eigen::Vector3d centre(unit(rng), unit(rng), unit(rng));
    // Points on the box surface (the mesh-vertex case), corners included.
    PointCloud points;
    for (int c = 0; c < 8; ++c)
      points.push_back(centre + r * Eigen::Vector3d((c & 1) ? half.x() : -half.x(), (c & 2) ? half.y() : -half.y(),
                                                    (c & 4) ? half.z() : -half.z()));
    for (int i = 0; i < 3000; ++i) {
      Eigen::Vector3d local(unit(rng) * half.x(), unit(rng) * half.y(), unit(rng) * half.z());
      const int face = i % 3;
      local[face] = (i % 2 ? 1.0 : -1.0) * half[face];
      points.push_back(centre + r * local);
    }
    const OrientedBox box = oac::grasp::approximate_mvbb(points, oac::grasp::MvbbParams{.seed = static_cast<std::uint64_t>(trial)});
    const double truth = 8.0 * half.prod();
    EXPECT_NEAR(box.volume() / truth, 1.0, 0.01) << "trial " << trial;
    // Each true axis has a box axis parallel to it (within 1 degree).
    for (int a = 0; a < 3; ++a) {
      double closest = 10.0;
      for (int b = 0; b < 3; ++b) closest = std::min(closest, angle_between_axes(r.col(a), box.rotation.col(b)));
      EXPECT_LT(closest, M_PI / 180.0) << "trial " << trial << " axis " << a;
    }
    EXPECT_LT((box.center - centre).norm(), 0.01 * half.norm()) << "trial " << trial;
  }
}

TEST(Mvbb, EveryBoxContainsItsPointsOnRandomClouds) {
  for (std::uint64_t seed = 0; seed < 24; ++seed) {
    const PointCloud points = random_cloud(seed);
    const OrientedBox root = oac::grasp::approximate_mvbb(points, oac::grasp::MvbbParams{.seed = seed});
    for (const auto& p : points) ASSERT_TRUE(root.contains(p)) << "seed " << seed;
    for (double t : {0.90, 0.98}) {
      oac::grasp::DecompositionParams params;
      params.gain_threshold = t;
      params.mvbb.seed = seed;
      expect_tree_contains_its_points(oac::grasp::decompose(points, params), points,
                                      "seed " + std::to_string(seed) + " t " + std::to_string(t));
    }
  }
}

TEST(Mvbb, DegenerateCloudsGiveFlatBoxes) {
  const PointCloud one = {Eigen::Vector3d(1, 2, 3)};
  EXPECT_EQ(oac::grasp::approximate_mvbb(one).volume(), 0.0);
  EXPECT_TRUE(oac::grasp::approximate_mvbb(one).contains(one[0]));
  PointCloud line;
  for (int i = 0; i < 50; ++i) line.push_back(Eigen::Vector3d(1, 2, 3) * (i * 0.1));
  const OrientedBox box = oac::grasp::approximate_mvbb(line);
  EXPECT_NEAR(box.volume(), 0.0, 1e-12);
  // A segment's box is the segment: its long edge the segment's length.
  for (const auto& p : line) EXPECT_TRUE(box.contains(p));
  EXPECT_NEAR(2.0 * box.half_extents.maxCoeff(), (line.back() - line.front()).norm(), 1e-9);
  expect_tree_contains_its_points(oac::grasp::decompose(line), line, "line");
  EXPECT_THROW(oac::grasp::approximate_mvbb(PointCloud{}), std::invalid_argument);
}

TEST(Mvbb, EveryBoxContainsItsPointsOnEveryModel) {
  ASSERT_FALSE(models().empty()) << "no CGAL data tarball and no assimp duck on this machine";
  for (const auto& model : models()) {
    for (double t : {0.90, 0.94, 0.98}) {
      oac::grasp::DecompositionParams params;
      params.gain_threshold = t;
      const auto tree = oac::grasp::decompose(model.points, params);
      expect_tree_contains_its_points(tree, model.points, model.name + " t " + std::to_string(t));
      EXPECT_LE(tree.leaf_volume(), tree.nodes[0].box.volume() * (1.0 + 1e-12)) << model.name;
      // Eq. 2 replayed: boxes are tried in id order (breadth first), V(A)
      // is the leaves' volume at that moment; a kept split has
      // Theta* = (V(C1) + V(C2) + V(A \ P)) / V(A) < t, a refused one >= t.
      double approximation = tree.nodes[0].box.volume();
      for (const auto& node : tree.nodes) {
        if (node.split) {
          double children = 0.0;
          for (const int c : node.children)
            if (c >= 0) children += tree.nodes[static_cast<std::size_t>(c)].box.volume();
          const double expected = (children + approximation - node.box.volume()) / approximation;
          EXPECT_NEAR(node.gain, expected, 1e-12) << model.name;
          EXPECT_LT(node.gain, t) << model.name;
          approximation = approximation - node.box.volume() + children;
        } else if (node.cut.valid() && node.points.size() >= 2 * params.min_points) {
          EXPECT_GE(node.gain, t) << model.name;
        }
      }
      EXPECT_NEAR(approximation, tree.leaf_volume(), 1e-12 * approximation) << model.name;
    }
  }
}

// An L of two bars, 1 x 0.24 x 0.24 (volume 0.0576) and 0.74 x 0.24 x 0.24
// (0.042624), in the 1 x 1 x 0.24 box (0.24): the first cut separates the
// bars, the children are bars, and nothing else is worth cutting at
// t = 0.98. The bars meet across a 0.02 joint: the cut lies on a grid line
// (cells of 1/32 here, 0.25 from the end), and a cut through a bar would
// leave a sliver of it on the other side; the joint keeps the test about
// the algorithm, not about where the grid lines fall. On the L face the two
// cuts at 0.25 (across either bar) tie in eq. 1 (both rectangles cover the
// cells of the L), so the cut across the joint and the cut 0.25 up the long
// bar (boxes 1 x 0.25 x 0.24 and 0.24 x 0.75 x 0.24: 0.1032 in all) are
// both right. The outer corners are in the cloud so that the root box is
// exactly 1 x 1 x 0.24.
PointCloud l_shaped_cloud(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Matrix3d r = random_rotation(rng);
  PointCloud points;
  for (const double z : {0.0, 0.24})
    for (const Eigen::Vector2d& c : {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 0.24),
                                     Eigen::Vector2d(0, 1), Eigen::Vector2d(0.24, 1)})
      points.push_back(r * Eigen::Vector3d(c.x(), c.y(), z));
  for (int i = 0; i < 4000; ++i) {
    const double along = unit(rng), a = 0.24 * unit(rng), b = 0.24 * unit(rng);
    const Eigen::Vector3d p = i % 2 ? Eigen::Vector3d(0.26 + 0.74 * along, a, b) : Eigen::Vector3d(a, along, b);
    points.push_back(r * p);
  }
  return points;
}

TEST(BoxDecomposition, LShapeSplitsIntoItsTwoBars) {
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    const PointCloud points = l_shaped_cloud(seed);
    oac::grasp::DecompositionParams params;
    params.gain_threshold = 0.98;
    params.mvbb.seed = seed;
    const auto tree = oac::grasp::decompose(points, params);
    ASSERT_EQ(tree.leaves().size(), 2u) << "seed " << seed;
    EXPECT_TRUE(tree.nodes[0].split);
    EXPECT_NEAR(tree.nodes[0].box.volume(), 0.24, 0.24 * 0.01) << "seed " << seed;
    for (const int leaf : tree.leaves()) {
      Eigen::Vector3d extents = 2.0 * tree.nodes[static_cast<std::size_t>(leaf)].box.half_extents;
      std::sort(extents.data(), extents.data() + 3);
      EXPECT_LT(extents[1], 0.255) << "seed " << seed << ": a bar, not a block";
      EXPECT_GT(extents[2], 0.70) << "seed " << seed;
    }
    // The two cuts give 0.100224 or 0.1032 in all; the MVBBs are within 2 %.
    EXPECT_GT(tree.leaf_volume(), 0.100224 * 0.98) << "seed " << seed;
    EXPECT_LT(tree.leaf_volume(), 0.1032 * 1.02) << "seed " << seed;
    // Theta* of the root cut (eq. 2 with A = {root}): about 0.42 to 0.43.
    EXPECT_NEAR(tree.nodes[0].gain, tree.leaf_volume() / tree.nodes[0].box.volume(), 1e-12) << "seed " << seed;
    EXPECT_GT(tree.nodes[0].gain, 0.40) << "seed " << seed;

    params.gain_threshold = 0.4;  // below that gain: no split
    const auto unsplit = oac::grasp::decompose(points, params);
    EXPECT_EQ(unsplit.leaves().size(), 1u) << "seed " << seed;
    EXPECT_FALSE(unsplit.nodes[0].split);
  }
}

TEST(BoxDecomposition, BestSplitOfTheLCutsAtTheCorner) {
  const PointCloud points = l_shaped_cloud(3);
  std::vector<int> all(points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const OrientedBox box = oac::grasp::approximate_mvbb(points);
  std::vector<oac::grasp::SplitCut> six;
  const auto cut = oac::grasp::best_split(box, points, all, {}, &six);
  ASSERT_TRUE(cut.valid());
  int valid = 0;
  for (const auto& c : six) valid += c.valid() ? 1 : 0;
  EXPECT_EQ(valid, 6);  // the thin axis is cut into cells too (the bars are 0.24 thick)
  for (const auto& c : six) {
    if (c.valid()) {
      EXPECT_GE(c.theta, cut.theta);
    }
  }
  // The cut is normal to one of the two long box axes, in the joint 0.24 to
  // 0.26 from one end: on the grid line 8/32 = 0.25.
  const double length = 2.0 * box.half_extents[cut.axis];
  EXPECT_NEAR(length, 1.0, 1e-6);
  Eigen::Index thin_axis = 0;
  box.half_extents.minCoeff(&thin_axis);
  EXPECT_EQ(cut.face, thin_axis);  // the face of the L: the side faces project to full rectangles (theta = 1)
  const double from_end = std::min(cut.offset + box.half_extents[cut.axis], box.half_extents[cut.axis] - cut.offset);
  EXPECT_NEAR(from_end, 0.25, 1e-6);
  // On the face of the L the two bars' cell rectangles: (8 x 32 + 24 x 8) / (32 x 32).
  EXPECT_NEAR(cut.theta, (8.0 * 32 + 24 * 8) / (32.0 * 32), 1e-9);
}

TEST(BoxDecomposition, SameSeedSameBoxes) {
  const PointCloud points = models().empty() ? random_cloud(5) : models().front().points;
  oac::grasp::DecompositionParams params;
  params.mvbb.seed = 42;
  const auto a = oac::grasp::decompose(points, params);
  const auto b = oac::grasp::decompose(points, params);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t n = 0; n < a.nodes.size(); ++n) {
    EXPECT_EQ(a.nodes[n].box.center, b.nodes[n].box.center);
    EXPECT_EQ(a.nodes[n].box.rotation, b.nodes[n].box.rotation);
    EXPECT_EQ(a.nodes[n].box.half_extents, b.nodes[n].box.half_extents);
    EXPECT_EQ(a.nodes[n].points, b.nodes[n].points);
    EXPECT_EQ(a.nodes[n].parent, b.nodes[n].parent);
  }
  // The sample is what the seed changes: another seed gives another root frame.
  params.mvbb.seed = 43;
  const auto c = oac::grasp::decompose(points, params);
  EXPECT_NE(a.nodes[0].box.rotation, c.nodes[0].box.rotation);
}

TEST(PointCloud, OffErrorsNameFileAndLine) {
  std::istringstream bad_vertex("OFF\n3 1 0\n0 0 0\n1 0 x\n0 1 0\n3 0 1 2\n");
  try {
    oac::grasp::parse_off(bad_vertex, "bad.off");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.off:4:"), std::string::npos) << e.what();
  }
  std::istringstream bad_index("OFF\n# a comment\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  try {
    oac::grasp::parse_off(bad_index, "index.off");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("index.off:7:"), std::string::npos) << e.what();
  }
  std::istringstream quad("OFF 4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  const auto mesh = oac::grasp::parse_off(quad, "quad.off");
  EXPECT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.triangles.size(), 2u);
  EXPECT_THROW(oac::grasp::read_off("/nonexistent/file.off"), std::runtime_error);
}

TEST(PointCloud, SurfaceSamplesAreSeededAndOnTheMesh) {
  std::istringstream quad("OFF 4 2 0\n0 0 0\n2 0 0\n2 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
  const auto mesh = oac::grasp::parse_off(quad, "quad.off");
  const auto a = oac::grasp::sample_surface(mesh, 2000, 9), b = oac::grasp::sample_surface(mesh, 2000, 9);
  EXPECT_EQ(a, b);
  double mean_x = 0;
  for (const auto& p : a) {
    EXPECT_EQ(p.z(), 0.0);
    EXPECT_TRUE(p.x() >= 0.0 && p.x() <= 2.0 && p.y() >= 0.0 && p.y() <= 1.0);
    mean_x += p.x() / a.size();
  }
  EXPECT_NEAR(mean_x, 1.0, 0.05);  // area-weighted: uniform over the rectangle
}

TEST(PointCloud, ObjectSurfacePointsLieOnTheGeoms) {
  // The box type is one box geom: every sample on its surface, and the
  // approximate MVBB is that box (its size parameters, full lengths).
  const auto box = oac::sim::make_instance(*oac::sim::find_object_type("box"), "box");
  const auto points = oac::grasp::object_surface_points(box, 3000, 2);
  ASSERT_EQ(points.size(), 3000u);
  const OrientedBox mvbb = oac::grasp::approximate_mvbb(points);
  std::vector<double> extents = {2 * mvbb.half_extents[0], 2 * mvbb.half_extents[1], 2 * mvbb.half_extents[2]};
  std::vector<double> expected;
  for (const auto& [name, value] : box.size) expected.push_back(value);
  ASSERT_EQ(expected.size(), 3u);
  std::sort(extents.begin(), extents.end());
  std::sort(expected.begin(), expected.end());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(extents[i], expected[i], 0.01 * expected[2]) << i;
  // On the surface: some coordinate at its extreme in the box frame.
  for (const auto& p : points) {
    const Eigen::Vector3d local = mvbb.to_local(p);
    EXPECT_LT((mvbb.half_extents - local.cwiseAbs()).minCoeff(), 1e-6);
  }
}

// The phone: its root box is the slab with the camera block (115 x 60 x
// 11.5 mm), and it is not a box: the rounded corners leave the root box's
// four short edges (along the thickness) without a single surface point
// near them. A square-cornered slab would put hundreds there.
TEST(PointCloud, PhoneIsARoundedSlab) {
  const auto* type = oac::sim::find_object_type("phone");
  ASSERT_NE(type, nullptr);
  const auto phone = oac::sim::make_instance(*type, "phone");
  const double l = phone.size.at("length"), w = phone.size.at("width");
  const double t = phone.size.at("thickness") + phone.size.at("bump_height"), r = phone.size.at("corner_radius");
  const auto points = oac::grasp::object_surface_points(phone, 4000, 3);
  const OrientedBox box = oac::grasp::approximate_mvbb(points);
  Eigen::Vector3d extents = 2.0 * box.half_extents;
  std::sort(extents.data(), extents.data() + 3);
  EXPECT_NEAR(extents[0], t, 0.0005);
  EXPECT_NEAR(extents[1], w, 0.0005);
  EXPECT_NEAR(extents[2], l, 0.0005);
  Eigen::Index thin = 0;
  box.half_extents.minCoeff(&thin);
  // A rounded corner's surface is r (sqrt 2 - 1) from the square corner, in
  // the plane of the slab (3.3 mm for r = 8 mm): nothing closer.
  const double gap = 0.9 * r * (std::sqrt(2.0) - 1);
  int near_edge = 0;
  for (const auto& p : points) {
    const Eigen::Vector3d local = box.to_local(p);
    const int a = static_cast<int>((thin + 1) % 3), b = static_cast<int>((thin + 2) % 3);
    const double da = box.half_extents[a] - std::abs(local[a]), db = box.half_extents[b] - std::abs(local[b]);
    if (std::hypot(da, db) < gap) ++near_edge;
  }
  EXPECT_EQ(near_edge, 0);
}

// The open laptop and [C]'s cuts parallel to the box faces. Upright (90 deg)
// the root box is aligned with the slabs and one cut gives the base and the
// lid at every gain. Leaning back at 105 deg (the default) the thin slabs'
// profile is nearly a triangle, whose smallest rectangle lies along its long
// side: the root box is diagonal (its first cut runs across both slabs), and
// the leaves are the lid's upper part and the base's front part (each a slab
// of its own thickness and orientation, together over half the points),
// plus diagonal pieces around the hinge. Measured and kept as such (docs/boxes.md); a cut across a slab, or
// one box around both, would fail the extents or the axes.
struct SlabLeaf {
  int count = 0;
  double longest = 0;  // the largest extent along the slab's depth among them
  std::size_t points = 0;
};
SlabLeaf slab_leaves(const oac::grasp::BoxTree& tree, const Eigen::Vector3d& normal, double thickness, double width,
                     double tolerance) {
  SlabLeaf out;
  for (const int leaf : tree.leaves()) {
    const OrientedBox& box = tree.nodes[static_cast<std::size_t>(leaf)].box;
    Eigen::Index thin = 0;
    box.half_extents.minCoeff(&thin);
    Eigen::Vector3d extents = 2.0 * box.half_extents;
    std::sort(extents.data(), extents.data() + 3);
    if (angle_between_axes(box.rotation.col(thin), normal) < 3 * M_PI / 180 && std::abs(extents[0] - thickness) < tolerance &&
        std::abs(extents[2] - width) < 0.02 * width) {
      ++out.count;
      out.longest = std::max(out.longest, extents[1]);
      out.points += tree.nodes[static_cast<std::size_t>(leaf)].points.size();
    }
  }
  return out;
}

TEST(BoxDecomposition, OpenLaptopGivesItsBaseAndLidSlabs) {
  const auto* type = oac::sim::find_object_type("laptop");
  ASSERT_NE(type, nullptr);
  for (const double angle_deg : {90.0, 105.0}) {
    auto laptop = oac::sim::make_instance(*type, "laptop");
    laptop.size["lid_angle_deg"] = angle_deg;
    const double width = laptop.size.at("width"), depth = laptop.size.at("depth");
    const double base_t = laptop.size.at("base_thickness"), lid_t = laptop.size.at("lid_thickness");
    const double a = angle_deg * M_PI / 180;
    const Eigen::Vector3d up(0, 0, 1), lid_normal(0, -std::sin(a), std::cos(a));
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const auto points = oac::grasp::object_surface_points(laptop, 2000, seed);
      for (const double t : {0.90, 0.94}) {
        SCOPED_TRACE(std::to_string(angle_deg) + " deg, seed " + std::to_string(seed) + ", t " + std::to_string(t));
        oac::grasp::DecompositionParams params;
        params.gain_threshold = t;
        params.mvbb.seed = seed;
        const auto tree = oac::grasp::decompose(points, params);
        const double cell = 2.0 * tree.nodes[0].box.half_extents.maxCoeff() / params.cells_along_longest_edge;
        // The cut lies on a grid line: a slab box may take up to a cell of the other slab.
        const SlabLeaf base = slab_leaves(tree, up, base_t, width, 0.001);
        const SlabLeaf lid = slab_leaves(tree, lid_normal, lid_t, width, angle_deg == 90 ? cell : 0.001);
        EXPECT_GE(base.count, 1);
        EXPECT_GE(lid.count, 1);
        if (angle_deg == 90) {
          // Two leaves, or three when the base's strip under the lid comes off the lid's box.
          EXPECT_LE(tree.leaves().size(), 3u);
          EXPECT_GE(base.points + lid.points, 0.9 * points.size());
          EXPECT_GT(base.longest, depth - 2 * cell);
          EXPECT_GT(lid.longest, depth - cell);
        } else {
          EXPECT_GE(tree.leaves().size(), 4u) << "the diagonal root box: pieces around the hinge";
          EXPECT_GT(base.longest, 0.5 * depth);
          EXPECT_GT(lid.longest, 0.5 * depth);
          EXPECT_LT(base.longest, depth - 2 * cell);
          EXPECT_LT(lid.longest, depth - 2 * cell);
          EXPECT_GE(base.points + lid.points, 0.5 * points.size());
        }
      }
    }
  }
}

TEST(PointCloud, PublishedModelsLoad) {
  ASSERT_FALSE(models().empty());
  for (const auto& m : models()) {
    EXPECT_GT(m.points.size(), 400u) << m.name;
    if (m.name == "bunny00") {
      EXPECT_GT(m.points.size(), 30000u);
    }
  }
}

// The published meshes come from Debian packages tools/setup.sh installs;
// without them the model tests would quietly cover less.
TEST(Mvbb, PublishedMeshesAreInstalled) {
  EXPECT_FALSE(oac::grasp::cgal_data_tarball().empty()) << "CGAL's data.tar.gz is missing: install libcgal-dev (tools/setup.sh)";
  EXPECT_TRUE(std::filesystem::exists(kDuck)) << kDuck << " is missing: install assimp-testmodels (tools/setup.sh)";
  EXPECT_GE(models().size(), 14u);
}

#ifndef OACBENCH_HAVE_CGAL
TEST(Mvbb, CgalReferenceIsBuilt) { FAIL() << "CGAL was not found at configure time: install libcgal-dev (tools/setup.sh)"; }
#endif

#ifdef OACBENCH_HAVE_CGAL
double cgal_obb_volume(const PointCloud& points) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_3> cgal_points;
  for (const auto& p : points) cgal_points.emplace_back(p.x(), p.y(), p.z());
  K::Aff_transformation_3 rotation;
  CGAL::oriented_bounding_box(cgal_points, rotation, CGAL::parameters::random_seed(0));
  // The transformation turns the optimal box into an axis-aligned one.
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = rotation.m(i, j);
  std::vector<int> all(points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return oac::grasp::box_in_frame(points, all, r.transpose()).volume();
}

TEST(Mvbb, WithinTenPercentOfCgalOnTheMedianModel) {
  ASSERT_FALSE(models().empty());
  std::vector<double> ratios;
  for (const auto& model : models()) {
    const double ours = oac::grasp::approximate_mvbb(model.points).volume();
    const double cgal = cgal_obb_volume(model.points);
    ratios.push_back(ours / cgal);
    std::printf("  %-10s %6zu points  approx/CGAL volume %.4f\n", model.name.c_str(), model.points.size(), ratios.back());
    // CGAL's box is (near) optimal; ours cannot be much smaller.
    EXPECT_GT(ratios.back(), 0.98) << model.name;
  }
  std::sort(ratios.begin(), ratios.end());
  const double median = ratios[ratios.size() / 2];
  EXPECT_LE(median, 1.10);
}
#endif

}  // namespace
