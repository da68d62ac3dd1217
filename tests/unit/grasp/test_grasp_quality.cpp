// GraspIt's ε and V (src/grasp/grasp_quality.hpp), issue 6 "Quality",
// against answers computed by hand or by a method that does not use qhull.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/QR>

#include "grasp/grasp_quality.hpp"

namespace {

using oac::grasp::Contact;
using oac::grasp::force_closure_quality;
using oac::grasp::grasp_quality;
using oac::grasp::may_be_force_closure;
using oac::grasp::GraspQuality;
using oac::grasp::Wrench;
using oac::grasp::wrench_space_quality;

// Contacts at the six face centres of the unit cube centred at `centre`,
// normals inward, every face turned by `rotation`. With `explicit_tangent`,
// each contact's cone frame is GraspIt's frame of the unrotated cube, turned
// with it (so the edges are fixed in the object); otherwise GraspIt's
// world-axis rule applies.
std::vector<Contact> cube_grasp(double mu, const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity(),
                                const Eigen::Vector3d& centre = Eigen::Vector3d::Zero(), bool explicit_tangent = false,
                                double phase = 0.0) {
  std::vector<Contact> contacts;
  for (int k = 0; k < 3; ++k) {
    for (int s = -1; s <= 1; s += 2) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      p(k) = 0.5 * s;
      const Eigen::Vector3d n = -p.normalized();
      // GraspIt's tangentX of the unrotated contact, turned by `phase` about n.
      const Eigen::Vector3d t0 = std::abs(n.x()) > 0.5 ? n.cross(Eigen::Vector3d::UnitZ()).normalized()
                                                       : n.cross(Eigen::Vector3d::UnitX()).normalized();
      const Eigen::Vector3d t = Eigen::AngleAxisd(phase, n) * t0;
      Contact c;
      c.position = rotation * p + centre;
      c.normal = rotation * n;
      c.friction = mu;
      if (explicit_tangent || phase != 0.0) c.tangent = rotation * t;
      contacts.push_back(c);
    }
  }
  return contacts;
}

// r_max of the unit cube about its centre: half the space diagonal.
const double kCubeRadius = std::sqrt(3.0) / 2.0;

std::vector<Wrench> all_wrenches(const std::vector<Contact>& contacts, const Eigen::Vector3d& com, double r_max) {
  std::vector<Wrench> out;
  for (const auto& c : contacts) {
    const auto w = oac::grasp::contact_wrenches(c, com, r_max, 8);
    out.insert(out.end(), w.begin(), w.end());
  }
  return out;
}

// Independent of qhull: the smallest origin-to-facet distance of conv(W),
// over the facets that contain W[anchor]. Every facet of a 6D polytope holds
// six affinely independent vertices, so it holds the anchor and four others
// spanning a 4-flat with it; the hyperplanes {x : v·x = 1} through those
// five points form a pencil v = v0 + t d, each other wrench w_i bounds t
// (t d·w_i <= 1 - v0·w_i), and a facet of the pencil is an end of the
// feasible t interval. So enumerating the C(n-1, 4) 4-flats through the
// anchor and taking both ends of each interval finds every such facet.
// Returns +inf if none (the origin not strictly inside).
double nearest_facet_through(const std::vector<Wrench>& W, std::size_t anchor) {
  const std::size_t n = W.size();
  std::vector<std::size_t> others;
  for (std::size_t i = 0; i < n; ++i)
    if (i != anchor) others.push_back(i);
  double best = std::numeric_limits<double>::infinity();
  const std::size_t m = others.size();
  Eigen::Matrix<double, 6, 5> At;
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b)
      for (std::size_t c = b + 1; c < m; ++c)
        for (std::size_t e = c + 1; e < m; ++e) {
          const std::size_t idx[5] = {anchor, others[a], others[b], others[c], others[e]};
          for (int j = 0; j < 5; ++j) At.col(j) = W[idx[j]];
          const Eigen::HouseholderQR<Eigen::Matrix<double, 6, 5>> qr(At);
          const Eigen::Matrix<double, 5, 5> R = qr.matrixQR().topLeftCorner<5, 5>().triangularView<Eigen::Upper>();
          double rmin = std::abs(R(0, 0)), rmax = rmin;
          for (int j = 1; j < 5; ++j) {
            rmin = std::min(rmin, std::abs(R(j, j)));
            rmax = std::max(rmax, std::abs(R(j, j)));
          }
          if (rmin < 1e-9 * rmax) continue;  // the five are linearly dependent
          const Eigen::Matrix<double, 6, 6> Q = qr.householderQ();
          // A = R^T Q1^T with A's rows the five wrenches: A v = 1.
          const Eigen::Matrix<double, 5, 1> y =
              R.transpose().triangularView<Eigen::Lower>().solve(Eigen::Matrix<double, 5, 1>::Ones());
          const Wrench v0 = Q.leftCols<5>() * y;
          const Wrench d = Q.col(5);
          double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
          bool feasible = true;
          for (std::size_t i = 0; i < n && feasible; ++i) {
            if (i == idx[0] || i == idx[1] || i == idx[2] || i == idx[3] || i == idx[4]) continue;
            const double slope = d.dot(W[i]);
            const double room = 1.0 - v0.dot(W[i]);
            if (std::abs(slope) < 1e-12) {
              feasible = room > -1e-9;
            } else if (slope > 0) {
              hi = std::min(hi, room / slope);
            } else {
              lo = std::max(lo, room / slope);
            }
          }
          if (!feasible || lo > hi + 1e-9) continue;
          if (std::isfinite(lo)) best = std::min(best, 1.0 / (v0 + lo * d).norm());
          if (std::isfinite(hi)) best = std::min(best, 1.0 / (v0 + hi * d).norm());
        }
  return best;
}

// --- The symmetric 6-contact cube grasp ------------------------------------
//
// Unit cube, centre of mass at its centre, contacts at the face centres:
// r = s/2 e_k (k = x, y, z; s = ±1), n = -s e_k, r_max = √3/2, μ = 0.5.
// With GraspIt's frames every face's tangent t1 is a cube axis, so the 8
// edges τ are the axis and diagonal directions of the face. Edge wrenches:
//   w = [-s e_k + μ τ ;  (s/2) e_k × μ τ / r_max].
// Take the pure-torque direction u* = [0; b], b = (1, 1, -1)/√3 (any body
// diagonal). Then u*·w = (μ s / (2 r_max)) τ·(b × e_k) <= μ |b × e_k| / √3
// = μ √(2/3) / √3 = μ √2 / 3, with equality where τ = ±(b × e_k)/|b × e_k|,
// a face diagonal, which is one of the 8 edges. So u* supports the hull at
// distance μ √2/3 (for μ = 0.5: 0.2357022604) and ε <= μ √2/3. That nothing
// is nearer (ε = μ √2/3 exactly) is checked by nearest_facet_through: the
// cube's 48 symmetries (reflections act as diag(R, -R) on wrenches, an
// isometry) map the wrench set onto itself with two orbits (axis edges and
// diagonal edges), so the nearest facet contains, up to symmetry, wrench 0
// (an axis edge of face -x) or wrench 1 (a diagonal edge of face -x).

TEST(GraspQuality, SymmetricCubeGraspEpsilonByHand) {
  const double mu = 0.5;
  const double by_hand = mu * std::sqrt(2.0) / 3.0;
  const auto q = grasp_quality(cube_grasp(mu), Eigen::Vector3d::Zero(), kCubeRadius);
  EXPECT_TRUE(q.force_closure);
  EXPECT_EQ(q.wrenches, 48);
  EXPECT_NEAR(q.epsilon, by_hand, 1e-9);
  EXPECT_GT(q.volume, 0.0);
  // The weakest direction is a pure torque about a body diagonal.
  EXPECT_NEAR(q.weakest_direction.head<3>().norm(), 0.0, 1e-9);
  for (int d = 3; d < 6; ++d) EXPECT_NEAR(std::abs(q.weakest_direction(d)), 1.0 / std::sqrt(3.0), 1e-9);
}

TEST(GraspQuality, SymmetricCubeGraspEpsilonMatchesFacetEnumeration) {
  const double mu = 0.5;
  const auto W = all_wrenches(cube_grasp(mu), Eigen::Vector3d::Zero(), kCubeRadius);
  ASSERT_EQ(W.size(), 48u);
  // Wrench 0 and 1: face -x (s = -1, k = x), edges j = 0 (along t1 = axis)
  // and j = 1 (45°, a diagonal): one of each symmetry orbit.
  const double enumerated = std::min(nearest_facet_through(W, 0), nearest_facet_through(W, 1));
  EXPECT_NEAR(enumerated, mu * std::sqrt(2.0) / 3.0, 1e-9);
  const auto q = wrench_space_quality(W);
  EXPECT_NEAR(q.epsilon, enumerated, 1e-9);
}

TEST(GraspQuality, EdgesOffTheFaceAxesByEnumeration) {
  // The 8 edges turned by 22.5° on every face: one symmetry orbit (the
  // face's reflections now swap the edges pairwise), so one anchor suffices.
  // No closed form claimed; qhull against the facet enumeration.
  const double mu = 0.5;
  const auto contacts = cube_grasp(mu, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), true, std::numbers::pi / 8);
  const auto W = all_wrenches(contacts, Eigen::Vector3d::Zero(), kCubeRadius);
  const double enumerated = nearest_facet_through(W, 0);
  const auto q = grasp_quality(contacts, Eigen::Vector3d::Zero(), kCubeRadius);
  EXPECT_TRUE(q.force_closure);
  EXPECT_NEAR(q.epsilon, enumerated, 1e-9);
  // Its 8-gons sit between the circles of radius μ cos(π/8) and μ; the
  // aligned hull is linear in μ (μ√2/3), so ε lies in that band.
  EXPECT_LT(q.epsilon, mu * std::sqrt(2.0) / 3.0 / std::cos(std::numbers::pi / 8) + 1e-12);
  EXPECT_GT(q.epsilon, mu * std::cos(std::numbers::pi / 8) * std::sqrt(2.0) / 3.0 - 1e-12);
}

TEST(GraspQuality, CubeGraspInvariantUnderRigidMotion) {
  const double mu = 0.5;
  const auto reference = grasp_quality(cube_grasp(mu), Eigen::Vector3d::Zero(), kCubeRadius);
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) * Eigen::AngleAxisd(-1.1, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const Eigen::Vector3d t(0.31, -2.5, 0.8);
  // Cone edges fixed in the object: ε and V must not change.
  const auto moved = grasp_quality(cube_grasp(mu, R, t, true), t, kCubeRadius);
  EXPECT_TRUE(moved.force_closure);
  EXPECT_NEAR(moved.epsilon, reference.epsilon, 1e-9);
  EXPECT_NEAR(moved.volume, reference.volume, 1e-9 * reference.volume);
  // Translation alone with GraspIt's world-axis frames: also unchanged.
  const auto shifted = grasp_quality(cube_grasp(mu, Eigen::Matrix3d::Identity(), t), t, kCubeRadius);
  EXPECT_NEAR(shifted.epsilon, reference.epsilon, 1e-9);
  // Rotated with GraspIt's world-axis frames, the edge phase changes with the
  // pose; ε stays inside the cos(π/8) band of the aligned value.
  const auto world_frames = grasp_quality(cube_grasp(mu, R, t), t, kCubeRadius);
  EXPECT_TRUE(world_frames.force_closure);
  EXPECT_LT(world_frames.epsilon, reference.epsilon / std::cos(std::numbers::pi / 8) + 1e-12);
  EXPECT_GT(world_frames.epsilon, reference.epsilon * std::cos(std::numbers::pi / 8) - 1e-12);
}

// --- Grasps that are not force closure -------------------------------------

TEST(GraspQuality, TwoAntipodalPointContactsAreNotForceClosure) {
  // Two point contacts with friction on opposite faces: every edge wrench
  // has r ∥ x, so r × f has no x component and no torque about the line
  // joining the contacts can be resisted; the wrenches span 5 dimensions.
  std::vector<Contact> contacts(2);
  contacts[0].position = {0.5, 0, 0};
  contacts[0].normal = {-1, 0, 0};
  contacts[1].position = {-0.5, 0, 0};
  contacts[1].normal = {1, 0, 0};
  for (auto& c : contacts) c.friction = 1.0;
  const auto q = grasp_quality(contacts, Eigen::Vector3d::Zero(), kCubeRadius);
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.epsilon, 0.0);
  EXPECT_EQ(q.volume, 0.0);
  EXPECT_EQ(q.wrenches, 16);
  for (const auto& w : all_wrenches(contacts, Eigen::Vector3d::Zero(), kCubeRadius)) EXPECT_NEAR(w(3), 0.0, 1e-15);
}

TEST(GraspQuality, FrictionlessCubeGraspIsNotForceClosure) {
  // μ = 0: six normal forces ±e_k through the centre of mass, no torque at
  // all, so no torque can be resisted (the wrenches span only force space).
  const auto q = grasp_quality(cube_grasp(0.0), Eigen::Vector3d::Zero(), kCubeRadius);
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.epsilon, 0.0);
  EXPECT_EQ(q.volume, 0.0);
}

TEST(GraspQuality, OneSidedGraspIsNotForceClosureButHasVolume) {
  // Four contacts on the lower cap of the unit sphere, 30° from the south
  // pole, normals toward the centre: n_z = cos 30° = 0.866 and with μ = 0.5
  // every edge force has f_z >= 0.866 - 0.5 sin 30° > 0. The hyperplane
  // f_z = 0 separates the origin from all wrenches, so no force closure,
  // yet the normals differ, the hull is 6D and V > 0 (GraspIt reports it).
  // (Identical normals would put every wrench on n·f = 1: a flat hull.)
  std::vector<Contact> contacts;
  for (int i = 0; i < 4; ++i) {
    const double azimuth = 0.5 * std::numbers::pi * i + 0.3;
    const double polar = std::numbers::pi / 6;
    const Eigen::Vector3d p(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), -std::cos(polar));
    Contact c;
    c.position = p;
    c.normal = -p;
    c.friction = 0.5;
    contacts.push_back(c);
  }
  for (const auto& w : all_wrenches(contacts, Eigen::Vector3d::Zero(), 1.0)) ASSERT_GT(w(2), 0.6);
  const auto q = grasp_quality(contacts, Eigen::Vector3d::Zero(), 1.0);
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.epsilon, 0.0);
  EXPECT_GT(q.volume, 0.0);
  EXPECT_GT(q.facets, 0);
}

TEST(GraspQuality, DegenerateInputsDoNotCrash) {
  // All contacts at one point (various normals): wrenches [f; r × f / r_max]
  // are a linear image of 3D forces, a 3D set.
  std::vector<Contact> one_point;
  for (const Eigen::Vector3d& n : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 1, 1),
                                  Eigen::Vector3d(-1, 0, 0.2), Eigen::Vector3d(0.3, -1, 0)}) {
    Contact c;
    c.position = {0.2, 0.1, 0.5};
    c.normal = n.normalized();
    c.friction = 0.7;
    one_point.push_back(c);
  }
  const auto q = grasp_quality(one_point, Eigen::Vector3d::Zero(), 1.0);
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.volume, 0.0);
  EXPECT_EQ(q.wrenches, 40);

  EXPECT_FALSE(grasp_quality({}, Eigen::Vector3d::Zero(), 1.0).force_closure);
  EXPECT_EQ(grasp_quality({}, Eigen::Vector3d::Zero(), 1.0).wrenches, 0);
  EXPECT_FALSE(grasp_quality({one_point[0]}, Eigen::Vector3d::Zero(), 1.0).force_closure);
  // The same contact repeated: identical wrenches.
  EXPECT_FALSE(grasp_quality(std::vector<Contact>(10, one_point[0]), Eigen::Vector3d::Zero(), 1.0).force_closure);
  // Nonsense radius and zero normals give no wrenches rather than NaN.
  EXPECT_EQ(grasp_quality(cube_grasp(0.5), Eigen::Vector3d::Zero(), 0.0).wrenches, 0);
  Contact zero_normal;
  zero_normal.normal = Eigen::Vector3d::Zero();
  EXPECT_EQ(grasp_quality({zero_normal}, Eigen::Vector3d::Zero(), 1.0).wrenches, 0);
}

// --- Monotone in μ ----------------------------------------------------------
//
// With unit normal force the edge wrench at μ1 < μ2 is
//   w(μ1) = (1 - μ1/μ2) w(0) + (μ1/μ2) w(μ2),
// and w(0) is the mean of the 8 edge wrenches at μ2 (the edge directions sum
// to zero), so every μ1 wrench lies in the μ2 hull: ε and V cannot fall.

TEST(GraspQuality, MonotoneInFriction) {
  const auto cube = [](double mu) { return grasp_quality(cube_grasp(mu), Eigen::Vector3d::Zero(), kCubeRadius); };
  double last_eps = 0.0, last_vol = 0.0;
  for (double mu = 0.1; mu <= 1.21; mu += 0.1) {
    const auto q = cube(mu);
    EXPECT_TRUE(q.force_closure) << mu;
    EXPECT_NEAR(q.epsilon, mu * std::sqrt(2.0) / 3.0, 1e-9) << mu;  // the closed form holds for every μ
    EXPECT_GE(q.epsilon, last_eps - 1e-12);
    EXPECT_GT(q.volume, last_vol);
    last_eps = q.epsilon;
    last_vol = q.volume;
  }
  // Random 5-contact grasps on a sphere (seeded).
  std::mt19937_64 rng(20080706);
  std::normal_distribution<double> gauss;
  int closures = 0;
  for (int trial = 0; trial < 8; ++trial) {
    std::vector<Contact> contacts(5);
    for (auto& c : contacts) {
      const Eigen::Vector3d p = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
      c.position = p;
      c.normal = -p;
    }
    double prev_eps = 0.0, prev_vol = 0.0;
    for (double mu : {0.2, 0.4, 0.8}) {
      for (auto& c : contacts) c.friction = mu;
      const auto q = grasp_quality(contacts, Eigen::Vector3d::Zero(), 1.0);
      EXPECT_GE(q.epsilon, prev_eps - 1e-4);  // qhull's C-0.0001 merging
      EXPECT_GE(q.volume, prev_vol * (1 - 1e-9));
      prev_eps = q.epsilon;
      prev_vol = q.volume;
      closures += q.force_closure;
    }
  }
  EXPECT_GT(closures, 0);  // the check above is not vacuous
}

TEST(GraspQuality, TorqueScalesWithMaxRadius) {
  // Doubling r_max halves every torque coordinate; for the cube the weakest
  // direction is pure torque, so ε halves too (ε = μ/(2 r_max) √(2/3)).
  const double mu = 0.5;
  const auto q = grasp_quality(cube_grasp(mu), Eigen::Vector3d::Zero(), 2.0 * kCubeRadius);
  EXPECT_NEAR(q.epsilon, 0.5 * mu * std::sqrt(2.0) / 3.0, 1e-9);
}

// --- Hulls with hand-computed ε and V ----------------------------------------

TEST(GraspQuality, SimplexVolumeAndEpsilon) {
  // Vertices e_1..e_6 and -(1,...,1): the origin is their barycentre / 7.
  // V = |det[e_i + 1]| / 6! = det(I + 11ᵀ) / 720 = 7/720. Facet opposite
  // -(1,..,1): Σx = 1, distance 1/√6; facet opposite e_1: -6x_1 + Σ_{j>1} x_j = 1,
  // distance 1/√41 (nearest).
  std::vector<Wrench> W;
  for (int i = 0; i < 6; ++i) W.push_back(Wrench::Unit(i));
  W.push_back(-Wrench::Ones());
  const auto q = wrench_space_quality(W);
  EXPECT_TRUE(q.force_closure);
  EXPECT_NEAR(q.volume, 7.0 / 720.0, 1e-12);
  EXPECT_NEAR(q.epsilon, 1.0 / std::sqrt(41.0), 1e-12);
  EXPECT_EQ(q.facets, 7);
}

TEST(GraspQuality, CrossPolytopeAndHypercube) {
  std::vector<Wrench> cross;
  for (int i = 0; i < 6; ++i) {
    cross.push_back(Wrench::Unit(i));
    cross.push_back(-Wrench::Unit(i));
  }
  const auto qc = wrench_space_quality(cross);
  EXPECT_TRUE(qc.force_closure);
  EXPECT_NEAR(qc.volume, 64.0 / 720.0, 1e-12);  // 2^6 / 6!
  EXPECT_NEAR(qc.epsilon, 1.0 / std::sqrt(6.0), 1e-12);
  EXPECT_EQ(qc.facets, 64);

  // [-1, 1]^6: 64 vertices, 12 facets of 32 coplanar vertices each (qhull
  // must merge them), V = 2^6, ε = 1.
  std::vector<Wrench> cube;
  for (int mask = 0; mask < 64; ++mask) {
    Wrench w;
    for (int d = 0; d < 6; ++d) w(d) = (mask >> d & 1) ? 1.0 : -1.0;
    cube.push_back(w);
  }
  const auto qh = wrench_space_quality(cube);
  EXPECT_TRUE(qh.force_closure);
  EXPECT_NEAR(qh.volume, 64.0, 1e-9);
  EXPECT_NEAR(qh.epsilon, 1.0, 1e-12);
  // The default's first option set (Q0) does not merge: the 12 facets come
  // as simplices on the same 12 hyperplanes. With merging (Qx) they are 12.
  EXPECT_GT(qh.facets, 12);
  oac::grasp::QualityParams merged;
  merged.qhull_attempts = {"Pp Qx FA"};
  const auto qx = wrench_space_quality(cube, merged);
  EXPECT_EQ(qx.facets, 12);
  EXPECT_NEAR(qx.volume, 64.0, 1e-9);
  EXPECT_NEAR(qx.epsilon, 1.0, 1e-12);

  // Shifted so the origin is outside, then onto a facet: not force closure,
  // same volume (GraspIt reports the volume either way).
  auto outside = cube;
  for (auto& w : outside) w(2) += 1.5;
  const auto qo = wrench_space_quality(outside);
  EXPECT_FALSE(qo.force_closure);
  EXPECT_EQ(qo.epsilon, 0.0);
  EXPECT_NEAR(qo.volume, 64.0, 1e-9);
  auto on_facet = cube;
  for (auto& w : on_facet) w(4) += 1.0;
  EXPECT_FALSE(wrench_space_quality(on_facet).force_closure);
}

TEST(GraspQuality, MaxRadius) {
  const std::vector<Eigen::Vector3d> pts{{1, 0, 0}, {0, -2, 0}, {0.5, 0.5, 0.5}};
  EXPECT_DOUBLE_EQ(oac::grasp::max_radius(pts, Eigen::Vector3d::Zero()), 2.0);
  EXPECT_DOUBLE_EQ(oac::grasp::max_radius(pts, Eigen::Vector3d(0, 1, 0)), 3.0);
  EXPECT_EQ(oac::grasp::max_radius({}, Eigen::Vector3d::Zero()), 0.0);
}

TEST(GraspQuality, EdgeWrenchesHaveUnitNormalForce) {
  Contact c;
  c.position = {0.1, 0.2, 0.3};
  c.normal = Eigen::Vector3d(1, -2, 0.5).normalized();
  c.friction = 0.6;
  const Eigen::Vector3d com(0.05, -0.1, 0.0);
  const auto W = oac::grasp::contact_wrenches(c, com, 0.4, 8);
  ASSERT_EQ(W.size(), 8u);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& w : W) {
    const Eigen::Vector3d f = w.head<3>();
    EXPECT_NEAR(f.dot(c.normal), 1.0, 1e-12);
    EXPECT_NEAR((f - c.normal).norm(), 0.6, 1e-12);  // on the cone's rim
    EXPECT_NEAR((w.tail<3>() - (c.position - com).cross(f) / 0.4).norm(), 0.0, 1e-12);
    mean += f;
  }
  EXPECT_NEAR((mean / 8 - c.normal).norm(), 0.0, 1e-12);
}

// --- Force closure before the hull (nearest_hull_point, origin_separated) ---

TEST(NearestHullPoint, KnownNearestPoint) {
  // Every point p has u·p >= 1 and u itself is one of them: conv lies in the
  // half-space u·x >= 1, whose point nearest to the origin is u.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gauss;
  for (int trial = 0; trial < 50; ++trial) {
    Wrench u;
    for (int d = 0; d < 6; ++d) u(d) = gauss(rng);
    u.normalize();
    std::vector<Wrench> points;
    const int n = 8 + trial % 40;
    for (int i = 0; i < n; ++i) {
      Wrench p;
      for (int d = 0; d < 6; ++d) p(d) = gauss(rng);
      p += (1.0 + std::abs(gauss(rng)) - u.dot(p)) * u;  // u·p = 1 + |g|
      points.push_back(p);
    }
    points.insert(points.begin() + trial % n, u);
    const auto nearest = oac::grasp::nearest_hull_point(points);
    EXPECT_TRUE(nearest.converged) << trial;
    EXPECT_LT((nearest.point - u).norm(), 1e-9) << trial;
    Wrench direction;
    ASSERT_TRUE(oac::grasp::origin_separated(points, 1e-9, &direction)) << trial;
    EXPECT_LT((direction + u).norm(), 1e-9) << trial;
  }
}

TEST(NearestHullPoint, OptimalOnRandomSetsAndZeroInside) {
  // Wolfe's optimality condition x·p >= x·x for every p, checked outright; and
  // point sets symmetric about the origin (origin inside) give x = 0.
  std::mt19937_64 rng(5);
  std::normal_distribution<double> gauss;
  int outside = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Wrench> points;
    Wrench shift;
    for (int d = 0; d < 6; ++d) shift(d) = 0.6 * gauss(rng);
    for (int i = 0; i < 10 + trial % 50; ++i) {
      Wrench p;
      for (int d = 0; d < 6; ++d) p(d) = gauss(rng);
      points.push_back(p + shift);
    }
    const auto nearest = oac::grasp::nearest_hull_point(points);
    ASSERT_TRUE(nearest.converged) << trial;
    const Wrench x = nearest.point;
    for (const auto& p : points) EXPECT_GE(x.dot(p), x.squaredNorm() - 1e-10) << trial;
    // The verdict agrees with the hull's (the origin well away from the boundary).
    const auto hull = wrench_space_quality(points);
    if (x.norm() > 1e-6) {
      ++outside;
      EXPECT_FALSE(hull.force_closure) << trial;
      EXPECT_TRUE(oac::grasp::origin_separated(points, 1e-9)) << trial;
    } else {
      EXPECT_TRUE(hull.force_closure || hull.epsilon == 0.0) << trial;
    }
  }
  EXPECT_GT(outside, 50);
  EXPECT_LT(outside, 190);
  // Symmetric sets: the cross-polytope and ± random pairs.
  std::vector<Wrench> cross;
  for (int i = 0; i < 6; ++i) {
    cross.push_back(Wrench::Unit(i));
    cross.push_back(-Wrench::Unit(i));
  }
  EXPECT_LT(oac::grasp::nearest_hull_point(cross).point.norm(), 1e-12);
  EXPECT_FALSE(oac::grasp::origin_separated(cross, 0.0));
  // The origin on the boundary (a facet of the shifted cross-polytope through
  // it) is not "separated" either: no plane has every point strictly beyond.
  auto touching = cross;
  for (auto& w : touching) w(0) += 1.0;
  EXPECT_FALSE(oac::grasp::origin_separated(touching, 1e-9));
}

// Random grasps as the hand makes them: 2-7 contacts spread over a sphere,
// normals roughly inward, μ 0.2-1.0.
std::vector<std::vector<Contact>> random_grasps(int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> mu(0.2, 1.0);
  std::vector<std::vector<Contact>> out;
  for (int g = 0; g < count; ++g) {
    std::vector<Contact> contacts(static_cast<std::size_t>(2 + g % 6));
    for (auto& c : contacts) {
      const Eigen::Vector3d p = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
      c.position = p;
      c.normal = (-p + 0.4 * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng))).normalized();
      c.friction = mu(rng);
    }
    out.push_back(contacts);
  }
  return out;
}

TEST(GraspQuality, FastPathAgreesWithTheFullHull) {
  // force_closure_quality may skip the hull only for grasps the hull calls
  // "not force closure"; where force closure holds its ε and V are the hull's.
  int closures = 0, skipped = 0, not_closure = 0;
  auto grasps = random_grasps(150, 17);
  grasps.push_back(cube_grasp(0.5));
  grasps.push_back(cube_grasp(0.0));
  grasps.push_back(cube_grasp(0.3, Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix(),
                              Eigen::Vector3d(0.2, -0.1, 0.3)));
  for (std::size_t g = 0; g < grasps.size(); ++g) {
    const auto full = grasp_quality(grasps[g], Eigen::Vector3d::Zero(), 1.0);
    const auto fast = force_closure_quality(grasps[g], Eigen::Vector3d::Zero(), 1.0);
    ASSERT_EQ(fast.force_closure, full.force_closure) << "grasp " << g;
    EXPECT_EQ(fast.epsilon, full.epsilon) << "grasp " << g;
    if (full.force_closure) {
      EXPECT_FALSE(fast.hull_skipped) << "grasp " << g;
      EXPECT_EQ(fast.volume, full.volume) << "grasp " << g;
      ++closures;
    } else {
      ++not_closure;
      if (fast.hull_skipped) {
        ++skipped;
        EXPECT_EQ(fast.volume, 0.0);
        EXPECT_EQ(fast.qhull_runs, 0);
      } else {
        EXPECT_EQ(fast.volume, full.volume) << "grasp " << g;
      }
    }
  }
  EXPECT_GT(closures, 15);
  EXPECT_GT(skipped, 0.8 * not_closure);  // the skip is what makes it fast
}

TEST(GraspQuality, UnmergedHullMatchesMergedHull) {
  // The default's first option set "Pp Q0 FA" against qhull's own 6-d default
  // "Pp Qx FA" (grasp_quality.hpp): same verdict, ε within 1e-12, V within
  // 1e-9 relative, on random grasps and the symmetric cube grasps.
  oac::grasp::QualityParams unmerged, merged;
  unmerged.qhull_attempts = {"Pp Q0 FA"};
  merged.qhull_attempts = {"Pp Qx FA"};
  auto grasps = random_grasps(80, 23);
  for (double mu : {0.2, 0.5, 1.0}) grasps.push_back(cube_grasp(mu));
  grasps.push_back(cube_grasp(0.5, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), true, 0.3));
  int compared = 0;
  for (std::size_t g = 0; g < grasps.size(); ++g) {
    const auto a = grasp_quality(grasps[g], Eigen::Vector3d::Zero(), 1.0, unmerged);
    const auto b = grasp_quality(grasps[g], Eigen::Vector3d::Zero(), 1.0, merged);
    if (a.qhull_runs == 0 || a.facets == 0 || b.facets == 0) continue;  // flat: no hull either way
    ++compared;
    EXPECT_EQ(a.force_closure, b.force_closure) << "grasp " << g;
    EXPECT_NEAR(a.epsilon, b.epsilon, 1e-12) << "grasp " << g;
    EXPECT_NEAR(a.volume, b.volume, 1e-9 * b.volume) << "grasp " << g;
  }
  EXPECT_GT(compared, 60);
}

TEST(GraspQuality, ProjectionTestNeverRejectsAForceClosureGrasp) {
  // may_be_force_closure is a necessary condition: it may only say "no" where
  // the 6D hull says no. Random 2-8 contact grasps on a sphere.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> gauss;
  int closures = 0, rejected = 0;
  for (int g = 0; g < 120; ++g) {
    std::vector<Contact> contacts(static_cast<std::size_t>(2 + g % 7));
    for (auto& c : contacts) {
      const Eigen::Vector3d p = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
      c.position = p;
      c.normal = (-p + 0.3 * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng))).normalized();
      c.friction = 0.5;
    }
    const bool closure = grasp_quality(contacts, Eigen::Vector3d::Zero(), 1.0).force_closure;
    const bool maybe = may_be_force_closure(contacts, Eigen::Vector3d::Zero(), 1.0);
    if (closure) {
      EXPECT_TRUE(maybe) << "grasp " << g;
    }
    closures += closure;
    rejected += !maybe;
  }
  EXPECT_GT(closures, 10);  // both kinds occur
  EXPECT_GT(rejected, 10);
}

}  // namespace
