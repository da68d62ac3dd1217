#pragma once
// The oracle_edges perception mode (issue 4, "oracle modes, to split an error
// into perception and action"): 3D primitives sampled from the TRUE visible
// edges of the objects, with the same fields, links and contours as the
// robot's own perception, so the grasp reflex can run on them unchanged. This
// reads simulator geometry and is named oracle on purpose (DESIGN.md, "The
// one rule"): it is an upper bound for the perception, not the robot's.
//
// How the edges are found (the topology from an image of the truth, the
// geometry from the analytic geoms):
// 1. Every left-image pixel near an object is back-projected with the true
//    depth buffer and given to the object geom on whose surface it lies
//    (analytic distance functions of box, cylinder, capsule, sphere,
//    ellipsoid), with that geom's true surface normal.
// 2. Neighbouring pixels are on two sides of an edge when they belong to
//    different bodies (or one to none: floor, robot, background), when their
//    normals differ by more than `crease_angle` (a crease), or when they lie
//    across a depth discontinuity of one body (the chord between their points
//    leaves the body's surface). The nearer side of such a pair is an edge
//    candidate (an occluded surface has no edge there).
// 3. A candidate is snapped to an analytic edge feature of its geom that
//    passes between the two pixels: a box edge, a cylinder rim, the
//    silhouette generators of a cylinder or capsule from the left camera, the
//    silhouette circle of a sphere, ellipsoid or capsule cap; the point is the
//    one projecting between the pixels (not the nearest in 3D, which lies
//    pixels away along an edge seen at a grazing angle). Feature points buried
//    in another geom of the same body, or hidden, are refused.
// 4. Snapped points are ordered along each feature, cut at gaps, coincident
//    runs of two geoms (e.g. a carton's body and roof meeting on one line)
//    are merged, and runs that continue each other (the straight top edges of
//    a ring of wall boxes, a rim split at the angle wrap) are joined into
//    chains; corners (turns beyond `join_angle`) end a chain.
// 5. Each chain is sampled every `spacing_px` of its image length ([A] §4:
//    primitives about 5 px apart) into a Primitive3D on the true edge and its
//    Primitive2D projection into the left image, with side colours and a
//    step phase from the left image; consecutive samples are linked, and a
//    chain of at least `min_contour_size` samples is a contour.
//
// Round walls (sim/objects_geometry.cpp, add_wall) are rings of congruent thin boxes; they stand
// for a smooth wall, so a seam between two segments is no edge: between
// congruent geoms of one body the normal must turn by more than
// `segment_crease_angle`, and a segment's side faces (those buried in a
// congruent neighbour: the fins a flared ring leaves exposed where its
// segments overlap) take the normal of the segment's nearest other face.
// The silhouette of a ring stays an edge (it is an occluding contour).
//
// Not sampled: creases between two geoms that are an edge of neither (where a
// cup's inner wall meets its bottom disc, where a handle enters a wall), and
// mesh, plane and height-field geoms.
#include <mujoco/mujoco.h>

#include <vector>

#include "render/calibration.hpp"
#include "render/stereo_renderer.hpp"
#include "vision/primitives.hpp"

namespace oac::vision {

struct OracleEdgeParams {
  // [A] §4: primitives about 5 px apart along an edge.
  double spacing_px = 5.0;
  // Two surfaces meeting at a larger normal change form an edge (a crease).
  // Not given by the source (an image edge is what the filters see); 35 deg
  // keeps every box edge (90 deg) and the carton's 45-deg roof in.
  double crease_angle = 35.0 * CV_PI / 180.0;
  // Between two congruent geoms of one body (the segments of a ring standing
  // for a round wall: 8-16 boxes in the object set, seams of 22.5-45 deg) the
  // normal must turn by more than this: a seam is not an edge, the brim is.
  double segment_crease_angle = 60.0 * CV_PI / 180.0;
  // Two pixels of one body are across a depth discontinuity when one lies
  // farther than max(depth_jump, depth_jump_px footprints) from the other's
  // tangent plane and the middle of the chord between them is out of the
  // body by more than that and 0.42 of the chord (a crease keeps it within
  // 0.35).
  double depth_jump = 0.003;  // m
  double depth_jump_px = 2.5;
  // The side of an edge pair that is not farther than the other by more than
  // this is a candidate (both sides at a crease, only the occluder at an
  // occluding contour).
  double near_side_tolerance = 0.003;  // m
  // A back-projected pixel lies on a geom when within this of its surface, plus
  // `surface_tolerance_px` footprints, plus the geom's tessellation error in
  // the renderer (MuJoCo draws round geoms with numslices facets).
  double surface_tolerance = 0.001;  // m
  double surface_tolerance_px = 0.75;
  // Snapping: the feature point at most `snap_reach_px` pixels' worth of
  // surface from the pixel's 3D point (footprint / max(|n · ray|, min_slant)
  // per pixel on a slanted surface; sqrt(2 R reach) from a silhouette of a
  // surface of radius R, which the view ray grazes), its projection at most
  // `crossing_tolerance_px` from the segment joining the two pixels of the
  // pair, and not deeper than `buried_tolerance` inside another geom of the
  // same body.
  double snap_reach_px = 2.5;
  double min_slant = 0.02;
  double crossing_tolerance_px = 1.0;
  double buried_tolerance = 0.0003;  // m
  // A feature point is visible when one of the 4 pixels around its
  // projection has a depth not nearer than it by more than this.
  double visibility_tolerance = 0.003;  // m
  // Runs along one feature are cut where consecutive points are farther apart
  // than this in the image.
  double max_gap_px = 3.0;
  // Two run ends are joined into one chain when at most `join_distance_px`
  // apart in the image and their directions turn by at most `join_angle`.
  double join_distance_px = 4.0;
  double join_angle = 35.0 * CV_PI / 180.0;
  // Points of a run within `duplicate_distance` of an already kept run's
  // points and parallel to them within `duplicate_angle` are the same edge.
  double duplicate_distance = 0.001;  // m
  double duplicate_angle = 10.0 * CV_PI / 180.0;
  // Chains shorter than this in the image give no primitive (a real extractor
  // needs that much edge for one primitive too).
  double min_chain_length_px = 5.0;
  int min_contour_size = 3;  // thesis §4.4
  // Side colours as the extractor takes them (PrimitiveParams).
  double colour_offset_px = 3.0;
  double colour_half_length_px = 1.5;
};

// What one pass did (for tests and the report).
struct OracleEdgeStats {
  int object_pixels = 0;       // pixels on a listed object's geom
  int candidate_pairs = 0;     // (candidate pixel, neighbour) pairs across an edge
  int snapped_points = 0;      // candidates snapped to a visible, exposed feature point
  int runs = 0;                // runs along single features, after merging duplicates
  int chains = 0;              // chains sampled (at least min_chain_length_px long)
  double ms = 0;               // wall-clock time of the pass
};

// The scene representation of the true visible edges of `object_bodies`
// (sim::Workcell::object_body) for the state in `d` (kinematics current, the
// state `frame` was rendered from), seen by the left camera of `calib`:
// - primitives[i]: Λ on the true edge, Θ its true direction (signed so that
//   it projects onto scene.left[i]'s direction), phase ±pi/2 by which side is
//   brighter in the left image, side colours of scene.left[i], left_index = i,
//   right_index = -1, match_similarity = 1, zero uncertainty;
// - left[i]: Λ's projection into the left image with the projected direction,
//   colours sampled from frame.left as the extractor does, magnitude = the
//   grey-level step between the two sides;
// - left_links = links_3d: consecutive samples along one chain (a closed
//   chain, e.g. a whole rim, links its last sample to its first);
// - contours: each chain of at least min_contour_size samples, in chain order;
// - right, right_links: empty.
SceneRepresentation oracle_edge_representation(const mjModel* m, const mjData* d,
                                               const std::vector<int>& object_bodies,
                                               const render::StereoFrame& frame,
                                               const render::StereoCalibration& calib,
                                               const OracleEdgeParams& p = {}, OracleEdgeStats* stats = nullptr);

}  // namespace oac::vision
