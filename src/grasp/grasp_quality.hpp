#pragma once
// Grasp quality ε and V as GraspIt! defines them (Miller and Allen; the two
// "standard grasp quality measures that come with GraspIt!" of [C] §IV-B):
//
//  * each contact is a point contact with friction whose Coulomb cone is
//    linearised by `friction_edges` edges (GraspIt's PointContact: 8),
//      f_j = n + μ (cos θ_j t1 + sin θ_j t2),  θ_j = 2π j / edges,
//    with unit NORMAL force, as GraspIt's Contact::wrenchFromFrictionEdge
//    ("normal force normalised here to 1N"): the edge length is then
//    sqrt(1 + μ²). Normalising the edge length instead would shrink the
//    normal force as μ grows, so more friction could lower ε; with a unit
//    normal force the cone at μ1 < μ2 lies inside the cone at μ2 and ε, V are
//    non-decreasing in μ (a test checks it);
//  * wrench w = [f; (r × f) / r_max], r = contact − centre of mass, r_max the
//    largest distance from the centre of mass to a vertex of the object
//    (GraspIt's GraspableBody::getMaxRadius) so torques are in force units;
//  * the L1 grasp wrench space (GraspIt's L1GWS::build) is the convex hull of
//    the union of all edge wrenches of all contacts, origin not added;
//  * ε = the distance from the origin to the nearest hull facet when the
//    origin is strictly inside (force closure), V = the 6D hull volume.
//
// Conventions (ours where GraspIt differs, said so):
//  * not force closure: force_closure = false and epsilon = 0 (GraspIt's
//    QualEpsilon returns -1; 0 is what [C] Fig. 6 implies by drawing only
//    "force-closure grasps (ε > 0)"). "Strictly inside" means every facet is
//    farther than `closure_tolerance` from the origin.
//  * volume is the hull volume whenever the hull is full-dimensional, force
//    closure or not (GraspIt's QualVolume returns hullVolume either way).
//  * degenerate hulls (no contacts, fewer than 7 affinely independent
//    wrenches, a flat hull e.g. two point contacts, or every qhull option
//    set in `qhull_attempts` failing):
//    not force closure, volume 0, no exception.
//
// Thread-safe: reentrant qhull (libqhull_r), one qhT per call.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace oac::grasp {

struct Contact {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  // Unit normal pointing INTO the object (the direction the finger pushes).
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double friction = 0.0;  // Coulomb coefficient μ
  // Optional first tangent of the cone frame (projected onto the tangent
  // plane). Zero: GraspIt's rule (t1 = n × x̂, or n × ẑ when n ∥ x̂), which
  // ties the phase of the 8 edges to the world axes. Give a tangent fixed in
  // the object to make ε exactly invariant under moving the object.
  Eigen::Vector3d tangent = Eigen::Vector3d::Zero();
};

struct QualityParams {
  int friction_edges = 8;  // GraspIt's PointContact::setUpFrictionEdges
  // Origin-to-facet distance (wrench units: normal force 1) below which the
  // origin counts as on the boundary, i.e. not force closure.
  double closure_tolerance = 1e-9;
  // qhull option sets after "qhull ", tried in order until one succeeds
  // (a set that fails with a precision or topology error is retried with
  // the next; all failing counts as degenerate):
  //  1. "Pp Q0 FA": no pre-merging, so every facet is a simplex (coplanar
  //     points give several simplicial facets on one hyperplane, which have
  //     the same offset and add up to the same volume). 2-3x faster than
  //     set 2 on the merged contacts of real hand grasps (docs/performance.md).
  //     Pp no precision warnings, FA area and volume (totvol) inside qhull's
  //     error trap. Without merging qhull cannot repair a facet that
  //     roundoff made non-convex; it checks flipped facets and convexity at
  //     the end whenever it met a precision event, and an error there hands
  //     over to set 2. Checked against set 2 (tests/unit/grasp/test_grasp_quality.cpp,
  //     bench_sphere_speed): ε within 1e-12, V within 1e-9 relative, the
  //     same verdict, on the hand grasps of five models, random grasps and
  //     the coplanar cube, cross-polytope and hypercube sets; measured
  //     differences are ~1e-16 in ε and ~1e-14 relative in V. Only the facet
  //     count differs (simplices instead of merged facets).
  //  2. "Pp Qx FA": qhull's own default from 5-d on, said explicitly:
  //     Qx exact pre-merges (coplanar facets merged only when roundoff
  //     makes them non-convex; the symmetric wrench sets of real grasps are
  //     full of coplanar points).
  //  3. GraspIt's GWS::buildHyperplanesFromWrenches "Pp n Qx C-0.0001" (less
  //     its print flag 'n', plus FA): also pre-merges facets whose centrums
  //     are within 1e-4. Not earlier because that moves V by ~1e-5 relative,
  //     is slower here, and on 2 of 30 random 16-contact grasps it failed
  //     with a qhull error (GraspIt would call those not force closure)
  //     where set 2 succeeds; ε agreed to 1e-9 wherever both ran.
  // Not 'QJ': joggling would turn a flat (degenerate) wrench set into a thin
  // full-dimensional hull with tiny ε > 0 and V > 0, i.e. report force
  // closure for grasps that have none (and it moves ε by ~1e-10, V by ~1e-9
  // relative, slower than Q0). Not 'Qt': triangulating merged facets
  // changes neither offsets nor volume, only costs time.
  std::vector<std::string> qhull_attempts = {"Pp Q0 FA", "Pp Qx FA", "Pp Qx C-0.0001 FA"};
};

using Wrench = Eigen::Matrix<double, 6, 1>;

struct GraspQuality {
  bool force_closure = false;
  double epsilon = 0.0;  // 0 unless force_closure
  double volume = 0.0;   // 0 for degenerate (flat) wrench spaces
  int wrenches = 0;      // edge wrenches that went into the hull
  int facets = 0;        // hull facets (0 when degenerate)
  int qhull_runs = 0;    // option sets tried (0: rejected as flat, or separated, before qhull)
  // The hull was not built because a hyperplane through the origin has every
  // wrench strictly on one side (origin_separated): not force closure for
  // certain; volume 0 means "not computed" then.
  bool hull_skipped = false;
  // Outward unit normal of the nearest facet: the direction of the smallest
  // wrench that breaks the grasp (GraspIt's "min wrench"); zero if degenerate.
  Wrench weakest_direction = Wrench::Zero();
};

// The largest distance from the centre of mass to any of the points
// (GraspIt's max radius, taken over the object's vertices). 0 for no points.
double max_radius(const std::vector<Eigen::Vector3d>& vertices, const Eigen::Vector3d& centre_of_mass);

// The `friction_edges` edge wrenches of one contact (unit normal force).
std::vector<Wrench> contact_wrenches(const Contact& contact, const Eigen::Vector3d& centre_of_mass, double r_max,
                                     int friction_edges = 8);

// ε, V of the convex hull of the given wrenches (the L1 GWS when they are the
// union of the contacts' edge wrenches). Exposed for tests with known hulls.
GraspQuality wrench_space_quality(const std::vector<Wrench>& wrenches, const QualityParams& params = {});

// GraspIt's ε and V of a grasp; r_max > 0 (see max_radius).
GraspQuality grasp_quality(const std::vector<Contact>& contacts, const Eigen::Vector3d& centre_of_mass, double r_max,
                           const QualityParams& params = {});

// --- Force closure before the hull ------------------------------------------
//
// Most grasps of a spherical sweep are not force closure, and their 6D hull is
// most of their cost. The origin lies outside conv(W) exactly when some
// hyperplane through the origin has every wrench strictly on one side; the
// point of conv(W) nearest to the origin gives that hyperplane (its normal is
// the point itself). So: the nearest point by Wolfe's minimum-norm-point
// algorithm, then the hyperplane CHECKED on every wrench. The check is what
// makes the answer exact where it says "separated": Wolfe's rounding can only
// make it say "not separated" (then the hull decides, as before).

// The point of the convex hull of `points` nearest to the origin (Wolfe,
// "Finding the nearest point in a polytope", Math. Programming 11, 1976):
// a corral of at most 7 affinely independent points, the affine minimum of
// the corral, and steps back into the simplex when it leaves it.
struct NearestHullPoint {
  Wrench point = Wrench::Zero();
  int corral = 0;       // points holding it at the end (7: the origin is inside)
  int iterations = 0;   // major cycles
  bool converged = false;  // Wolfe's optimality test passed (x·x <= x·p + tol for all p)
};
NearestHullPoint nearest_hull_point(const std::vector<Wrench>& points);

// True when a hyperplane through the origin has every wrench at least
// `margin` (wrench units) on its far side, checked on every wrench: the origin
// lies outside their hull, so there is no force closure (ε would be <= -margin).
// `direction`, if given, receives that hyperplane's unit normal u (u·w <= -margin
// for all w).
bool origin_separated(const std::vector<Wrench>& wrenches, double margin, Wrench* direction = nullptr);

// grasp_quality with the hull skipped for grasps whose wrenches are separated
// from the origin by more than `params.closure_tolerance` (then
// force_closure = false, ε = 0, V = 0 not computed, hull_skipped = true).
// Everywhere else it is grasp_quality itself, so the verdict is always
// grasp_quality's, and ε and V are bit-identical where force closure holds
// (tests/unit/grasp/test_grasp_quality.cpp: FastPathAgreesWithTheFullHull).
GraspQuality force_closure_quality(const std::vector<Contact>& contacts, const Eigen::Vector3d& centre_of_mass, double r_max,
                                   const QualityParams& params = {});

// A necessary condition for force closure, exact where it says no: the
// origin strictly inside the hull of the contacts' edge forces and inside
// that of their edge torques (the 6D hull's two 3D projections). The hand
// evaluator used it before origin_separated, which skips more grasps
// (docs/boxes.md); it stays as a cheap test of its own.
bool may_be_force_closure(const std::vector<Contact>& contacts, const Eigen::Vector3d& centre_of_mass, double r_max,
                          int friction_edges = 8);

}  // namespace oac::grasp
