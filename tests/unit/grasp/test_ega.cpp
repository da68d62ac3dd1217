// EGAs (thesis §5.1, [A] §5-8), contour similarity (thesis §4.4) and the
// hypothesis ranking, on synthetic primitives with known answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "grasp/ega.hpp"
#include "grasp/selection.hpp"
#include "vision/contours.hpp"
#include "vision/relations.hpp"

using namespace oac;
using namespace oac::grasp;
using vision::Primitive3D;

namespace {

constexpr double kPi = 3.14159265358979323846;
// The stereo rig's default position (sim::StereoCameraSpec), above and in
// front of the table.
const Eigen::Vector3d kCamera{1.30, -0.45, 0.85};

Primitive3D p3(Eigen::Vector3d position, Eigen::Vector3d orientation) {
  Primitive3D p;
  p.position = position;
  p.orientation = orientation.normalized();
  return p;
}

// The hypotheses of one EGA type, as pointers into `hs`: `hs` must outlive
// the result.
std::vector<const EgaHypothesis*> of_type(const std::vector<EgaHypothesis>& hs, int type) {
  std::vector<const EgaHypothesis*> out;
  for (const auto& h : hs)
    if (h.ega_type == type) out.push_back(&h);
  return out;
}
// Pointers into a temporary dangle at the end of the full expression (a
// heap-use-after-free that passes by luck without AddressSanitizer), so a
// temporary is refused at compile time: name the hypotheses first.
std::vector<const EgaHypothesis*> of_type(std::vector<EgaHypothesis>&& hs, int type) = delete;

// How many hypotheses are of one EGA type; safe on a temporary.
std::size_t count_of_type(const std::vector<EgaHypothesis>& hs, int type) {
  return static_cast<std::size_t>(
      std::count_if(hs.begin(), hs.end(), [type](const EgaHypothesis& h) { return h.ega_type == type; }));
}

Eigen::Vector3d x_of(const EgaHypothesis& h) { return h.grasp.tcp.linear().col(0); }
Eigen::Vector3d y_of(const EgaHypothesis& h) { return h.grasp.tcp.linear().col(1); }
Eigen::Vector3d z_of(const EgaHypothesis& h) { return h.grasp.tcp.linear().col(2); }

void expect_rotation(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d r = pose.linear();
  EXPECT_TRUE((r.transpose() * r).isApprox(Eigen::Matrix3d::Identity(), 1e-9));
  EXPECT_NEAR(r.determinant(), 1.0, 1e-9);
}

// Two parallel edges along X on the plane z = top, `gap` apart along Y: a box
// top seen from above.
std::pair<Primitive3D, Primitive3D> parallel_edges(double gap, double top = 0.0, double x = 0.5) {
  return {p3({x, -gap / 2, top}, {1, 0, 0}), p3({x, gap / 2, top}, {1, 0, 0})};
}

}  // namespace

// --- popovic2008 -------------------------------------------------------------

TEST(PopovicEga, BoxTopGivesADownwardEga1AcrossTheEdges) {
  const auto [a, b] = parallel_edges(0.040);
  const auto hs = popovic_egas(a, b, kCamera);
  const auto ega1 = of_type(hs, 1);
  ASSERT_EQ(ega1.size(), 1u);
  const EgaHypothesis& h = *ega1[0];
  expect_rotation(h.grasp.tcp);
  EXPECT_TRUE(z_of(h).isApprox(Eigen::Vector3d(0, 0, -1), 1e-9));  // fingers point down
  EXPECT_TRUE(x_of(h).isApprox(Eigen::Vector3d(0, 1, 0), 1e-9));   // X along D, joining the edges
  EXPECT_TRUE(h.grasp.tcp.translation().isApprox(Eigen::Vector3d(0.5, 0, 0), 1e-12));  // P_p
  EXPECT_EQ(h.grasp.type, GraspType::closing);
  EXPECT_GT(h.grasp.initial_opening, 0.040);  // eq. 5.3: d_p < d <= d_max
  EXPECT_LE(h.grasp.initial_opening, 0.068);
  EXPECT_EQ(h.grasp.label, "EGA1");
  EXPECT_FALSE(h.grasp.pinch);
  EXPECT_NEAR(h.grasp.score, 1.0, 1e-9);  // vertical ranks highest
  // 40 mm also gives the two EGA3 and two EGA4, no EGA2 (below 50 mm).
  EXPECT_TRUE(of_type(hs, 2).empty());
  EXPECT_EQ(of_type(hs, 3).size(), 2u);
  EXPECT_EQ(of_type(hs, 4).size(), 2u);
  EXPECT_EQ(hs.size(), 5u);
}

TEST(PopovicEga, HundredMillimetreGapGivesEga2AndEga3NotEga1) {
  const auto [a, b] = parallel_edges(0.100);
  const auto hs = popovic_egas(a, b, kCamera, {}, 7, 9);
  EXPECT_TRUE(of_type(hs, 1).empty());
  const auto ega2 = of_type(hs, 2);
  ASSERT_EQ(ega2.size(), 1u);
  EXPECT_EQ(ega2[0]->grasp.type, GraspType::opening);
  EXPECT_NEAR(ega2[0]->grasp.initial_opening, 0.0, 1e-12);  // d_min
  EXPECT_TRUE(z_of(*ega2[0]).isApprox(Eigen::Vector3d(0, 0, -1), 1e-9));
  const auto ega3 = of_type(hs, 3);
  ASSERT_EQ(ega3.size(), 2u);
  for (const auto* h : ega3) {
    expect_rotation(h->grasp.tcp);
    EXPECT_TRUE(z_of(*h).isApprox(Eigen::Vector3d(0, 0, -1), 1e-9));
    EXPECT_NEAR(std::abs(y_of(*h).x()), 1.0, 1e-9);  // Y along the edge
    EXPECT_NEAR(h->grasp.initial_opening, 0.068, 1e-12);  // min(d_p - ft, d_max)
    EXPECT_TRUE(h->grasp.pinch);
  }
  // One at each parent, provenance filled in.
  EXPECT_TRUE(ega3[0]->grasp.tcp.translation().isApprox(a.position, 1e-12));
  EXPECT_EQ(ega3[0]->primitive_at, 7);
  EXPECT_TRUE(ega3[1]->grasp.tcp.translation().isApprox(b.position, 1e-12));
  EXPECT_EQ(ega3[1]->primitive_at, 9);
  EXPECT_EQ(ega3[1]->primitive_i, 7);
  EXPECT_EQ(ega3[1]->primitive_j, 9);
}

TEST(PopovicEga, Ega3OpeningPutsTheInnerFingerMidway) {
  const auto [a, b] = parallel_edges(0.050);
  const auto hs = popovic_egas(a, b, kCamera);
  const auto ega3 = of_type(hs, 3);
  ASSERT_EQ(ega3.size(), 2u);
  // Finger centre at d/2 + ft/2 = d_p/2 from the TCP.
  EXPECT_NEAR(ega3[0]->grasp.initial_opening / 2 + kFingerWidth / 2, 0.025, 1e-12);
}

TEST(PopovicEga, DistanceLimits) {
  const auto count = [](double gap, int type) {
    const auto [a, b] = parallel_edges(gap);
    return count_of_type(popovic_egas(a, b, kCamera), type);
  };
  EXPECT_EQ(count(0.004, 1), 0u);  // below 5 mm: the same edge
  EXPECT_EQ(count(0.004, 4), 0u);
  EXPECT_EQ(count(0.006, 1), 1u);
  EXPECT_EQ(count(0.057, 1), 1u);
  EXPECT_EQ(count(0.059, 1), 0u);
  EXPECT_EQ(count(0.049, 2), 0u);
  EXPECT_EQ(count(0.107, 2), 1u);
  EXPECT_EQ(count(0.109, 2), 0u);
  EXPECT_EQ(count(0.029, 3), 0u);
  EXPECT_EQ(count(0.031, 3), 2u);
  EXPECT_EQ(count(0.500, 3), 2u);  // no upper limit
}

TEST(PopovicEga, CameraRayChoosesTheNormal) {
  const auto [a, b] = parallel_edges(0.040);
  const auto plane_above = common_plane(a, b, kCamera);
  ASSERT_TRUE(plane_above);
  EXPECT_TRUE(plane_above->normal.isApprox(Eigen::Vector3d(0, 0, 1), 1e-9));
  // The same pair seen from below: the visible side faces down, the fingers
  // approach upward.
  const Eigen::Vector3d below{0.5, 0.0, -1.0};
  const auto plane_below = common_plane(a, b, below);
  ASSERT_TRUE(plane_below);
  EXPECT_TRUE(plane_below->normal.isApprox(Eigen::Vector3d(0, 0, -1), 1e-9));
  EXPECT_LT(plane_below->normal.dot(plane_below->position - below), 0);
  const auto seen_from_below = popovic_egas(a, b, below);
  const auto ega1 = of_type(seen_from_below, 1);
  ASSERT_EQ(ega1.size(), 1u);
  EXPECT_TRUE(z_of(*ega1[0]).isApprox(Eigen::Vector3d(0, 0, 1), 1e-9));
  // A vertical face seen from +X (the camera side): normal +X, approach -X.
  const auto c = p3({0.5, -0.02, 0.0}, {0, 0, 1}), d = p3({0.5, 0.02, 0.0}, {0, 0, 1});
  const auto side = common_plane(c, d, kCamera);
  ASSERT_TRUE(side);
  EXPECT_TRUE(side->normal.isApprox(Eigen::Vector3d(1, 0, 0), 1e-9));
}

TEST(PopovicEga, Ega4FingersPointToTheOtherPrimitive) {
  for (const double gap : {0.02, 0.1}) {
    // Also with the primitives' orientations flipped and the pair swapped.
    for (const double sign : {1.0, -1.0}) {
      for (const bool swap : {false, true}) {
        auto [a, b] = parallel_edges(gap);
        a.orientation *= sign;
        if (swap) std::swap(a, b);
        const auto hs = popovic_egas(a, b, kCamera);
        const auto ega4 = of_type(hs, 4);
        ASSERT_EQ(ega4.size(), 2u);
        for (const auto* h : ega4) {
          expect_rotation(h->grasp.tcp);
          const Eigen::Vector3d at = h->grasp.tcp.translation();
          const Eigen::Vector3d other = (at - a.position).norm() < 1e-12 ? b.position : a.position;
          EXPECT_GT(z_of(*h).dot((other - at).normalized()), 0.999);
          EXPECT_NEAR(std::abs(x_of(*h).z()), 1.0, 1e-9);  // X = ±n_p
          EXPECT_NEAR(std::abs(y_of(*h).x()), 1.0, 1e-9);  // Y = projected Θ
          EXPECT_EQ(h->grasp.type, GraspType::closing);
          EXPECT_NEAR(h->grasp.initial_opening, 0.068, 1e-12);  // the constant
        }
      }
    }
  }
}

TEST(PopovicEga, SwitchFactorAveragesAntiparallelOrientations) {
  // Θ_j = -Θ_i: n_i = -n_j; without sw the sum would vanish.
  const auto a = p3({0.5, -0.02, 0}, {1, 0, 0});
  const auto b = p3({0.5, 0.02, 0}, {-1, 0, 0});
  const auto plane = common_plane(a, b, kCamera);
  ASSERT_TRUE(plane);
  EXPECT_EQ(plane->switch_factor, -1.0);
  EXPECT_TRUE(plane->normal.isApprox(Eigen::Vector3d(0, 0, 1), 1e-9));
  // Slightly non-co-planar (each tilted 4 deg the other way about D) and
  // antiparallel: the average lies between the two planes, not across them.
  const double t = 4 * kPi / 180;
  const auto c = p3({0.5, -0.02, 0}, {std::cos(t), 0, std::sin(t)});
  const auto d = p3({0.5, 0.02, 0}, {-std::cos(t), 0, std::sin(t)});
  const auto tilted = common_plane(c, d, kCamera);
  ASSERT_TRUE(tilted);
  EXPECT_EQ(tilted->switch_factor, -1.0);
  EXPECT_GT(tilted->normal.dot(Eigen::Vector3d(0, 0, 1)), 0.999);
  // Same-direction orientations keep sw = 1.
  EXPECT_EQ(common_plane(a, p3(b.position, {1, 0, 0}), kCamera)->switch_factor, 1.0);
  // The EGA1 of the antiparallel pair is the same as of the parallel one.
  const auto antiparallel = popovic_egas(a, b, kCamera);
  const auto ega1 = of_type(antiparallel, 1);
  ASSERT_EQ(ega1.size(), 1u);
  EXPECT_TRUE(z_of(*ega1[0]).isApprox(Eigen::Vector3d(0, 0, -1), 1e-9));
}

TEST(PopovicEga, OrthogonalityRejectsEga1And2ButNotEga3And4) {
  // Θ at 45 deg to D: |Θ · D| = 0.71 > C.
  const auto a = p3({0.5, -0.02, 0}, {1, 1, 0});
  const auto b = p3({0.5, 0.02, 0}, {1, 1, 0});
  const auto hs = popovic_egas(a, b, kCamera);
  EXPECT_TRUE(of_type(hs, 1).empty());
  EXPECT_EQ(of_type(hs, 4).size(), 2u);
  const auto wide = popovic_egas(p3({0.5, -0.04, 0}, {1, 1, 0}), p3({0.5, 0.04, 0}, {1, 1, 0}), kCamera);
  EXPECT_TRUE(of_type(wide, 2).empty());
  EXPECT_EQ(of_type(wide, 3).size(), 2u);
  // Within C (10 deg off perpendicular: |Θ · D| = 0.17) EGA1 is produced;
  // a smaller C rejects it.
  const double t = 10 * kPi / 180;
  const auto c = p3({0.5, -0.02, 0}, {std::cos(t), std::sin(t), 0});
  const auto d = p3({0.5, 0.02, 0}, {std::cos(t), std::sin(t), 0});
  EXPECT_EQ(count_of_type(popovic_egas(c, d, kCamera), 1), 1u);
  PopovicEgaParams strict;
  strict.orthogonality_c = 0.1;
  EXPECT_EQ(count_of_type(popovic_egas(c, d, kCamera, strict), 1), 0u);
}

TEST(PopovicEga, DepthOffsetMovesTheTcpAlongZ) {
  const auto [a, b] = parallel_edges(0.040);
  PopovicEgaParams p;
  p.tcp_depth_offset = 0.01;
  for (const auto& h : popovic_egas(a, b, kCamera, p)) {
    const auto reference = popovic_egas(a, b, kCamera);
    const auto same = std::find_if(reference.begin(), reference.end(), [&](const EgaHypothesis& r) {
      return r.ega_type == h.ega_type && r.primitive_at == h.primitive_at;
    });
    ASSERT_NE(same, reference.end());
    EXPECT_TRUE((h.grasp.tcp.translation() - same->grasp.tcp.translation()).isApprox(0.01 * z_of(h), 1e-12));
  }
}

TEST(PopovicEga, DegeneratePairsGiveNothing) {
  // Coincident, and both along the joining line.
  EXPECT_TRUE(popovic_egas(p3({0.5, 0, 0}, {1, 0, 0}), p3({0.5, 0, 0}, {0, 1, 0}), kCamera).empty());
  EXPECT_TRUE(popovic_egas(p3({0.5, 0, 0}, {1, 0, 0}), p3({0.6, 0, 0}, {1, 0, 0}), kCamera).empty());
}

// --- contour similarity and the thesis pipeline ------------------------------

namespace {

// A scene with two straight contours of n_a and n_b primitives along X, a
// `gap` apart in Y on the plane z = top, each primitive with a left-image 2D
// primitive. In the image the first contour lies above (smaller v); the
// surface between them is `inner`, outside `outer`.
vision::SceneRepresentation two_contours(int n_a, int n_b, double gap, Eigen::Vector3d origin = {0.5, 0, 0},
                                         vision::Colour inner_b = {0.8f, 0.1f, 0.1f}) {
  const vision::Colour inner{0.8f, 0.1f, 0.1f}, outer{0.2f, 0.6f, 0.2f};
  vision::SceneRepresentation s;
  const auto add_contour = [&](int n, double y, double v, bool first) {
    vision::Contour3D c;
    for (int k = 0; k < n; ++k) {
      const double along = 0.1 * k / std::max(1, n - 1);
      vision::Primitive2D q;
      q.position = {100.0 + 400.0 * along, v};
      q.orientation = 0;
      // The first contour faces the second with its right side (below it in
      // the image), the second faces the first with its left side.
      q.colour_left = first ? outer : inner_b;
      q.colour_right = first ? inner : outer;
      Primitive3D p = p3(origin + Eigen::Vector3d(along - 0.05, y, 0), {1, 0, 0});
      p.left_index = static_cast<int>(s.left.size());
      s.left.push_back(q);
      c.primitives.push_back(static_cast<int>(s.primitives.size()));
      s.primitives.push_back(p);
    }
    s.contours.push_back(c);
  };
  add_contour(n_a, -gap / 2, 200, true);
  add_contour(n_b, gap / 2, 260, false);
  return s;
}

}  // namespace

TEST(ContourSimilarity, EqualLengthsAssociateOneToOneAlignedByDirection) {
  auto s = two_contours(5, 5, 0.04);
  std::reverse(s.contours[1].primitives.begin(), s.contours[1].primitives.end());
  const auto pairs = vision::associate_contours(s.contours[0], s.contours[1], s.primitives);
  ASSERT_EQ(pairs.size(), 5u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(pairs[k].first, k);
    EXPECT_EQ(pairs[k].second, 5 + k);  // re-reversed: begin with begin
  }
}

TEST(ContourSimilarity, ShorterContourElementsTakeRunsOfTheLonger) {
  const auto s = two_contours(3, 9, 0.04);
  const auto pairs = vision::associate_contours(s.contours[0], s.contours[1], s.primitives);
  ASSERT_EQ(pairs.size(), 9u);  // N_t = the longer's length
  for (int m = 0; m < 9; ++m) {
    EXPECT_EQ(pairs[m].first, m / 3);  // each of the 3 takes 9/3 = 3, in order
    EXPECT_EQ(pairs[m].second, 3 + m);
  }
  // Swapped arguments keep (a, b) order in each pair.
  const auto swapped = vision::associate_contours(s.contours[1], s.contours[0], s.primitives);
  ASSERT_EQ(swapped.size(), 9u);
  EXPECT_EQ(swapped[4].first, 3 + 4);
  EXPECT_EQ(swapped[4].second, 1);
  // Uneven ratio: 4 and 10: runs of 2, 3, 2, 3 (floor(k 10 / 4)).
  const auto uneven = two_contours(4, 10, 0.04);
  const auto u = vision::associate_contours(uneven.contours[0], uneven.contours[1], uneven.primitives);
  ASSERT_EQ(u.size(), 10u);
  std::map<int, int> runs;
  for (const auto& [i, j] : u) ++runs[i];
  EXPECT_EQ(runs[0], 2);
  EXPECT_EQ(runs[1], 3);
  EXPECT_EQ(runs[2], 2);
  EXPECT_EQ(runs[3], 3);
}

TEST(ContourSimilarity, CoplanarCocolourContoursAreSimilarOthersNot) {
  const auto s = two_contours(5, 7, 0.04);
  EXPECT_NEAR(vision::contour_similarity(s, s.contours[0], s.contours[1]), 1.0, 1e-12);
  // The second contour's facing side blue: not co-colour.
  const auto blue = two_contours(5, 7, 0.04, {0.5, 0, 0}, {0.1f, 0.1f, 0.9f});
  EXPECT_NEAR(vision::contour_similarity(blue, blue.contours[0], blue.contours[1]), 0.0, 1e-12);
  EXPECT_TRUE(vision::similar_contour_pairs(blue).empty());
  // Tilt the second contour's primitives 60 deg out of the plane: not co-planar.
  auto skew = two_contours(5, 5, 0.04);
  for (int i : skew.contours[1].primitives) skew.primitives[i].orientation = Eigen::Vector3d(0.5, 0, std::sqrt(0.75));
  EXPECT_LT(vision::contour_similarity(skew, skew.contours[0], skew.contours[1]), 0.5);
  // Parent primitive: the middle one.
  EXPECT_EQ(vision::parent_primitive(s.contours[1]), s.contours[1].primitives[3]);
}

TEST(PopovicPipeline, SimilarContoursToParentsToEgas) {
  const auto s = two_contours(5, 7, 0.04);
  const auto r = popovic_hypotheses(s, kCamera);
  EXPECT_EQ(r.contours, 2);
  EXPECT_EQ(r.similar_contour_pairs, 1);
  EXPECT_EQ(r.parent_pairs, 1);
  EXPECT_EQ(r.discarded_parent_pairs, 0);
  ASSERT_EQ(r.hypotheses.size(), 5u);  // EGA1, 2 x EGA3, 2 x EGA4
  for (const auto& h : r.hypotheses) {
    EXPECT_EQ(h.primitive_i, s.contours[0].primitives[2]);
    EXPECT_EQ(h.primitive_j, s.contours[1].primitives[3]);
    EXPECT_EQ(h.contour_i, 0);
    EXPECT_EQ(h.contour_j, 1);
  }
  const auto g = generate_egas(s, kCamera);
  EXPECT_EQ(g.hypotheses.size(), 5u);
  EXPECT_EQ(g.popovic_stats.parent_pairs, 1);
}

TEST(PopovicPipeline, RegionOfInterestDiscardsParentPairs) {
  // Near the robot base (x = 0.1) and below the ROI's floor margin.
  for (const Eigen::Vector3d& origin : {Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0.5, 0, -0.245)}) {
    const auto s = two_contours(5, 5, 0.04, origin);
    const auto r = popovic_hypotheses(s, kCamera);
    EXPECT_EQ(r.similar_contour_pairs, 1);
    EXPECT_EQ(r.parent_pairs, 0);
    EXPECT_EQ(r.discarded_parent_pairs, 1);
    EXPECT_TRUE(r.hypotheses.empty());
  }
  RegionOfInterest roi;
  EXPECT_TRUE(roi.contains({0.5, 0, -0.2}));
  EXPECT_TRUE(roi.contains({0.5, 0, -0.235}));  // a plate's rim, 15 mm above the floor
  EXPECT_FALSE(roi.contains({0.5, 0, -0.245}));
}

// --- aarno2007 ---------------------------------------------------------------

TEST(AarnoEga, EightPerPairAtMost) {
  const auto [a, b] = parallel_edges(0.040);
  const auto es = aarno_egas(a, b, kCamera);
  ASSERT_EQ(es.size(), 8u);
  std::map<int, int> per_type;
  for (const auto& e : es) ++per_type[e.type];
  EXPECT_EQ(per_type, (std::map<int, int>{{1, 2}, {2, 1}, {3, 2}, {4, 2}, {5, 1}}));
  // 100 mm: EGA5's δ = 110 mm exceeds the PG70, dropped.
  const auto [c, d] = parallel_edges(0.100);
  EXPECT_EQ(aarno_egas(c, d, kCamera).size(), 7u);
  AarnoEgaParams keep_all;
  keep_all.drop_infeasible = false;
  EXPECT_EQ(aarno_egas(c, d, kCamera, keep_all).size(), 8u);
}

TEST(AarnoEga, ParametersOfEachType) {
  const auto [a, b] = parallel_edges(0.040);
  for (const auto& e : aarno_egas(a, b, kCamera)) {
    const GraspHypothesis g = to_hypothesis(e);
    expect_rotation(g.tcp);
    // [A] §5: only EGA4 is judged by its side tactile sensors (R_fc).
    EXPECT_EQ(g.side_contact_expected, e.type == 4);
    const Eigen::Vector3d z = g.tcp.linear().col(2), x = g.tcp.linear().col(0);
    const Eigen::Vector3d p(e.x, e.y, e.z);
    switch (e.type) {
      case 1:  // pinch on one edge from above: fingers across the edge
        EXPECT_TRUE(z.isApprox(Eigen::Vector3d(0, 0, -1), 1e-9));
        EXPECT_NEAR(std::abs(x.y()), 1.0, 1e-9);
        EXPECT_TRUE(g.pinch);
        break;
      case 2:
      case 5:  // between the edges from above, fingers joining along d
        EXPECT_TRUE(p.isApprox(Eigen::Vector3d(0.5, 0, 0), 1e-12));
        EXPECT_TRUE(z.isApprox(Eigen::Vector3d(0, 0, -1), 1e-9));
        EXPECT_NEAR(std::abs(x.y()), 1.0, 1e-9);
        EXPECT_EQ(g.type, e.type == 2 ? GraspType::opening : GraspType::closing);
        if (e.type == 5) {
          EXPECT_NEAR(e.delta, 0.050, 1e-12);  // |d| + Δ
        }
        break;
      case 3:
      case 4: {  // approach along d, fingers above and below the plane
        const Eigen::Vector3d at = e.at == 0 ? a.position : b.position;
        const Eigen::Vector3d other = e.at == 0 ? b.position : a.position;
        EXPECT_GT(z.dot((other - at).normalized()), 0.999);
        EXPECT_NEAR(std::abs(x.z()), 1.0, 1e-9);
        const double below = e.type == 4 ? 0.010 : 0.0;  // ε
        EXPECT_TRUE(p.isApprox(at - Eigen::Vector3d(0, 0, below), 1e-12));
        EXPECT_EQ(g.pinch, e.type == 3);
        break;
      }
      default:
        ADD_FAILURE() << "type " << e.type;
    }
  }
}

TEST(AarnoEga, SevenParametersRoundTrip) {
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -0.5, 0.8).normalized())).toRotationMatrix();
  const AarnoEga e = aarno_parameters(3, {0.1, 0.2, 0.3}, r, 0.05);
  EXPECT_TRUE(aarno_rotation(e).isApprox(r, 1e-12));
  const GraspHypothesis g = to_hypothesis(e, 0.01);
  EXPECT_TRUE(g.tcp.translation().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3) + 0.01 * r.col(2), 1e-12));
  EXPECT_EQ(g.label, "EGA3");
  EXPECT_NEAR(g.initial_opening, 0.05, 1e-15);
}

namespace {

// The four 100 mm top edges of a box (20 primitives each, 3D-linked in chains)
// and one vertical edge down a corner, not co-planar with two of them.
vision::SceneRepresentation box_edges() {
  vision::SceneRepresentation s;
  const auto add_edge = [&](Eigen::Vector3d from, Eigen::Vector3d to) {
    const int first = static_cast<int>(s.primitives.size());
    for (int k = 0; k < 20; ++k) {
      s.primitives.push_back(p3(from + (to - from) * (k + 0.5) / 20.0, to - from));
      s.links_3d.emplace_back();
      if (k > 0) {
        s.links_3d[first + k].push_back(first + k - 1);
        s.links_3d[first + k - 1].push_back(first + k);
      }
    }
  };
  const double x0 = 0.45, x1 = 0.55, y0 = -0.05, y1 = 0.05;
  add_edge({x0, y0, 0}, {x1, y0, 0});
  add_edge({x1, y0, 0}, {x1, y1, 0});
  add_edge({x1, y1, 0}, {x0, y1, 0});
  add_edge({x0, y1, 0}, {x0, y0, 0});
  add_edge({x1, y1, 0}, {x1, y1, -0.1});
  for (auto& l : s.links_3d) std::sort(l.begin(), l.end());
  return s;
}

}  // namespace

TEST(AarnoGrouping, SmallAndLargeGroups) {
  const auto s = box_edges();
  const Grouping g = group_primitives(s);
  ASSERT_EQ(g.large_groups.size(), 5u);
  for (const auto& group : g.large_groups) EXPECT_EQ(group.size(), 20u);
  EXPECT_EQ(g.small_groups[0], (std::vector<int>{0, 1}));
  EXPECT_EQ(g.small_groups[5], (std::vector<int>{5, 4, 6}));
  EXPECT_EQ(g.large_group[25], 1);
  GroupingParams big;
  big.min_large_group_size = 21;  // every group too small
  EXPECT_TRUE(group_primitives(s, big).large_groups.empty());
}

TEST(AarnoGrouping, GroupingReducesTheCountAndCountsMatchGeneration) {
  const auto s = box_edges();
  AarnoPipelineParams p;
  const AarnoCounts c = count_aarno_hypotheses(s, p);
  EXPECT_EQ(c.primitives, 100);
  EXPECT_EQ(c.no_grouping, 8 * (100 * 99 / 2));
  // No 2D primitives: co-colority cannot reject.
  EXPECT_EQ(c.no_grouping_col, c.no_grouping);
  EXPECT_LT(c.no_grouping_pl, c.no_grouping);  // the vertical edge is skew to two top edges
  EXPECT_GT(c.no_grouping_pl, 8 * (80 * 79 / 2) - 1);  // the top's 80 are all co-planar
  // Grouped: one pair per pair of the 5 large groups, itself included.
  EXPECT_EQ(c.large_groups, 5);
  EXPECT_EQ(c.grouping, 8 * 15);
  EXPECT_LE(c.grouping_pl, c.grouping);
  EXPECT_GE(c.grouping_pl, 8 * 10);  // the top's 4 groups pair with each other and themselves
  EXPECT_GE(c.no_grouping / c.grouping, 100);
  // Generation gives at most 8 per counted large-group pair.
  const auto hs = aarno_hypotheses(s, kCamera, p);
  EXPECT_LE(static_cast<std::int64_t>(hs.size()), c.grouping_pl_col);
  // The top's 6 cross pairs give 7 each (EGA5 too wide); a straight edge
  // paired with itself spans no plane and gives none.
  EXPECT_GE(hs.size(), 7u * 6u);
  p.grouping.pairs_within_large_group = false;
  EXPECT_EQ(count_aarno_hypotheses(s, p).grouping, 8 * 10);
  // Without grouping the generation is refused above the limit, not built.
  p.use_grouping = false;
  EXPECT_THROW(aarno_hypotheses(s, kCamera, p, 1000), std::length_error);
  const auto gen = generate_egas(s, kCamera, EgaParams{EgaDefinition::aarno2007, {}, {}});
  EXPECT_EQ(gen.hypotheses_no_grouping, gen.aarno_counts.no_grouping_pl_col);
  EXPECT_EQ(gen.hypotheses.size(), hs.size());
}

TEST(AarnoGrouping, SmallGroupRelationNeedsEveryMember) {
  // Tilt primitives of the top edge y = 0.05 (indices 40-59) out of the top's
  // plane. One tilted primitive: its small groups lose co-planarity with the
  // opposite edge, the other members keep the large-group pair. Every other
  // one tilted: every small group of that edge holds a tilted member, so the
  // pair of large groups loses co-planarity although half of its primitives
  // are still co-planar with the opposite edge one by one.
  const Eigen::Vector3d tilted(0.5, 0, std::sqrt(0.75));
  AarnoPipelineParams p;
  auto s = box_edges();
  const auto before = count_aarno_hypotheses(s, p);
  s.primitives[50].orientation = tilted;
  const auto one = count_aarno_hypotheses(s, p);
  EXPECT_LT(one.no_grouping_pl, before.no_grouping_pl);
  EXPECT_EQ(one.grouping_pl, before.grouping_pl);
  for (int i = 40; i < 60; i += 2) s.primitives[i].orientation = tilted;
  const auto alternate = count_aarno_hypotheses(s, p);
  EXPECT_LT(alternate.grouping_pl, before.grouping_pl);
  EXPECT_GT(alternate.no_grouping_pl, 8 * (80 * 79 / 2) - 8 * 10 * 70);  // many single pairs still co-planar
}

TEST(AarnoGrouping, UngroupedCountsAgreeWithTheRelationFunctions) {
  // Random primitives with 2D counterparts: the counts' fast threshold tests
  // must decide as vision::coplanarity / vision::cocolority do.
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  vision::SceneRepresentation s;
  for (int k = 0; k < 120; ++k) {
    // Half of them on one plane, so both outcomes occur.
    const double z = k % 2 ? 0.0 : 0.1 * u(rng) - 0.05;
    Eigen::Vector3d dir(u(rng) - 0.5, u(rng) - 0.5, k % 2 ? 0.0 : u(rng) - 0.5);
    s.primitives.push_back(p3({0.3 + 0.4 * u(rng), -0.2 + 0.4 * u(rng), z}, dir));
    vision::Primitive2D q;
    q.position = {1000 * u(rng), 700 * u(rng)};
    q.orientation = 3.1 * u(rng);
    const float c = k % 3 ? 0.8f : static_cast<float>(u(rng));
    q.colour_left = {c, 0.2f, 0.1f};
    q.colour_right = {static_cast<float>(u(rng)), 0.2f, 0.1f};
    s.primitives.back().left_index = static_cast<int>(s.left.size());
    s.left.push_back(q);
  }
  AarnoPipelineParams p;
  const AarnoCounts c = count_aarno_hypotheses(s, p);
  std::int64_t pl = 0, col = 0, both = 0;
  for (std::size_t i = 0; i < s.primitives.size(); ++i)
    for (std::size_t j = i + 1; j < s.primitives.size(); ++j) {
      const bool a = vision::coplanarity(s.primitives[i], s.primitives[j]) >= p.relations.min_coplanarity;
      const bool b = vision::cocolority(s.left[i], s.left[j]) >= p.relations.min_cocolority;
      pl += a;
      col += b;
      both += a && b;
    }
  EXPECT_GT(pl, 100);
  EXPECT_GT(col, 100);
  EXPECT_LT(both, pl);
  EXPECT_EQ(c.no_grouping_pl, 8 * pl);
  EXPECT_EQ(c.no_grouping_col, 8 * col);
  EXPECT_EQ(c.no_grouping_pl_col, 8 * both);
}

TEST(EgaDefinition, Names) {
  EXPECT_EQ(choice_value(kEgaDefinitionNames, "popovic2008"), EgaDefinition::popovic2008);
  EXPECT_EQ(choice_value(kEgaDefinitionNames, "aarno2007"), EgaDefinition::aarno2007);
  EXPECT_STREQ(to_string(EgaDefinition::aarno2007), "aarno2007");
  EXPECT_STREQ(to_string(EgaDefinition::popovic2008), "popovic2008");
  EXPECT_FALSE(choice_value(kEgaDefinitionNames, "x"));
}

// [A] Table 1's names: pl is co-planarity, col co-colority.
TEST(RelationCombination, Names) {
  EXPECT_EQ(choice_value(kRelationCombinationNames, "none"), (RelationCombination{false, false}));
  EXPECT_EQ(choice_value(kRelationCombinationNames, "pl"), (RelationCombination{true, false}));
  EXPECT_EQ(choice_value(kRelationCombinationNames, "col"), (RelationCombination{false, true}));
  EXPECT_EQ(choice_value(kRelationCombinationNames, "pl+col"), (RelationCombination{true, true}));
  EXPECT_FALSE(choice_value(kRelationCombinationNames, "gr"));
}

// --- ranking and selection ---------------------------------------------------

namespace {

GraspHypothesis grasp_at(Eigen::Vector3d position, double tilt_rad) {
  GraspHypothesis g;
  g.tcp = Eigen::Isometry3d::Identity();
  // Fingers down (Z = -z), tilted about X.
  g.tcp.linear() = (Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitX()) *
                    Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
  g.tcp.translation() = position;
  return g;
}

}  // namespace

TEST(Selection, OrientationDistanceKnowsTheGripperSymmetry) {
  const Eigen::Matrix3d a = grasp_at({0, 0, 0}, 0).tcp.linear();
  const Eigen::Matrix3d turned = a * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(orientation_distance(a, turned), 0.0, 1e-9);
  EXPECT_NEAR(orientation_distance(a, grasp_at({0, 0, 0}, 0.3).tcp.linear()), 0.3, 1e-9);
}

TEST(Selection, VerticalityFirstThenDiverseSkipsNearDuplicates) {
  std::vector<GraspHypothesis> hs = {
      grasp_at({0.5, 0, 0}, 0.6),     // 0: tilted, at the same place as 1
      grasp_at({0.5, 0, 0}, 0),       // 1: vertical
      grasp_at({0.505, 0, 0}, 0.05),  // 2: near-duplicate of 1
      grasp_at({0.6, 0, 0}, 0.1),     // 3: elsewhere
  };
  SelectionParams p;
  EXPECT_EQ(rank_hypotheses(hs, p), (std::vector<std::size_t>{1, 2, 3, 0}));
  EXPECT_NEAR(hs[1].score, 1.0, 1e-12);
  EXPECT_NEAR(hs[0].score, std::cos(0.6), 1e-12);
  EXPECT_EQ(select_hypotheses(hs, 2, p), (std::vector<std::size_t>{1, 2}));

  p.method = *choice_value(kSelectionMethodNames, "diverse");
  EXPECT_EQ(rank_hypotheses(hs, p), (std::vector<std::size_t>{1, 3, 0, 2}));  // duplicate 2 last, not dropped
  EXPECT_EQ(select_hypotheses(hs, 2, p), (std::vector<std::size_t>{1, 3}));
  // A failed attempt at 1's pose pushes 1 and 2 behind the others.
  const std::vector<Eigen::Isometry3d> failed = {hs[1].tcp};
  EXPECT_EQ(rank_hypotheses(hs, p, failed), (std::vector<std::size_t>{3, 0, 1, 2}));
  EXPECT_EQ(select_hypotheses(hs, 5, p, failed), (std::vector<std::size_t>{3, 0}));
  EXPECT_FALSE(choice_value(kSelectionMethodNames, "best"));
  EXPECT_STREQ(to_string(SelectionMethod::diverse), "diverse");
}
