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
  //  1. "Pp Qx FA": qhull's own default from 5-d on, said explicitly:
  //     Qx exact pre-merges (coplanar facets merged only when roundoff
  //     makes them non-convex; the symmetric wrench sets of real grasps are
  //     full of coplanar points), Pp no precision warnings, FA compute area
  //     and volume (totvol) inside qhull's own error trap.
  //  2. GraspIt's GWS::buildHyperplanesFromWrenches "Pp n Qx C-0.0001" (less
  //     its print flag 'n', plus FA): also pre-merges facets whose centrums
  //     are within 1e-4. Not first because that moves V by ~1e-5 relative,
  //     is slower here, and on 2 of 30 random 16-contact grasps it failed
  //     with a qhull error (GraspIt would call those not force closure)
  //     where set 1 succeeds; ε agreed to 1e-9 wherever both ran.
  // Not 'QJ': joggling would turn a flat (degenerate) wrench set into a thin
  // full-dimensional hull with tiny ε > 0 and V > 0, i.e. report force
  // closure for grasps that have none. Not 'Qt': triangulating merged facets
  // changes neither offsets nor volume, only costs time. Not 'Q0' (no
  // merging): 2x faster but may give wrong facets on coplanar input.
  std::vector<std::string> qhull_attempts = {"Pp Qx FA", "Pp Qx C-0.0001 FA"};
};

using Wrench = Eigen::Matrix<double, 6, 1>;

struct GraspQuality {
  bool force_closure = false;
  double epsilon = 0.0;  // 0 unless force_closure
  double volume = 0.0;   // 0 for degenerate (flat) wrench spaces
  int wrenches = 0;      // edge wrenches that went into the hull
  int facets = 0;        // hull facets (0 when degenerate)
  int qhull_runs = 0;    // option sets tried (0: rejected as flat before qhull)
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

}  // namespace oac::grasp
