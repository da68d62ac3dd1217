#pragma once
// The brim grasp of [B] §3.2 (Başeski et al.): a cylindrical object grasped on
// the brim of its upper circle, one finger inside and one outside the wall.
// The grasps on one circle are a one-dimensional manifold over the angle t
// (eq. 6); which t is tried is left to the exploration cycle's reachability
// and collision checks (IK + FCL, experiments::plan_grasp), in the order
// given by the hypotheses' scores: the standard t first, then ever farther
// from it (docs/circles.md).
#include <Eigen/Geometry>

#include <vector>

#include "grasp/hypothesis.hpp"

namespace oac::grasp {

// A circle in the robot base frame, eq. (4): R cos t u + R sin t (n x u) + c.
struct BrimCircle {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit; flipped to point up (out of the opening) if needed
  double radius = 0;                                   // m
};

struct BrimParams {
  double depth = 0.02;          // h of eq. (6): how far below the brim the finger ends go ([B] §3.3: 2 cm)
  // [B] places its gripper frame at the end of the fingers (Fig. 8(c)); our
  // TCP lies 18 mm back from them along Z_TCP (docs/models.md, thesis Fig. 5.2).
  double tcp_to_finger_end = 0.018;
  int samples = 16;             // t sampled every 360/samples degrees
  double max_opening = 0.068;   // d_max: the PG70's stroke
  double min_opening = 0.020;   // no brim grasp opens less (ours: room for a 4-8 mm wall and the approach error)
};

// u of eq. (4) for the standard configuration t = 0: the in-plane direction
// from the centre towards `towards` (the robot base), so the standard grasp
// takes the near side of the brim, where the arm reaches with its wrist
// above the object. Any in-plane direction when `towards` is along n.
Eigen::Vector3d standard_u(const BrimCircle& c, const Eigen::Vector3d& towards);

// The gripper opening for a brim of radius R: [B] writes d = max(2R, d_max);
// the opening the gripper can use is at most d_max, and with the TCP on the
// wall an opening above 2R would put the inner finger past the centre, closer
// to the opposite wall than to its own: d = clamp(2R, min_opening, d_max).
double brim_opening(double radius, const BrimParams& p = {});

// The brim grasp at angle t (eq. 6): the finger ends at p = R cos t u +
// R sin t (n x u) + c - n h, z_G = -n (fingers pointing into the opening's
// plane from above), y_G = cos t u + sin t (n x u) (radial). Our TCP frame
// closes the fingers along X_TCP (hypothesis.hpp), so X_TCP = y_G, Z_TCP =
// z_G, Y_TCP = Z x X, and the TCP lies tcp_to_finger_end above p.
GraspHypothesis brim_grasp(const BrimCircle& c, const Eigen::Vector3d& u, double t, const BrimParams& p = {});

// `samples` grasps around the circle, t = 0 first and then alternately
// either side of it (t = +d, -d, +2d, ...); scores decrease in that order
// from `score_base`, so the cycle tries the standard t unless it is
// unreachable or in collision. Labelled "brim".
std::vector<GraspHypothesis> brim_grasps(const BrimCircle& c, const Eigen::Vector3d& towards, const BrimParams& p = {},
                                         double score_base = 0);

}  // namespace oac::grasp
