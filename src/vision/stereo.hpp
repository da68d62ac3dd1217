#pragma once
// From 2D primitives to 3D ([A] §4, thesis §4.1 and §4.4): stereo
// correspondences along the epipolar lines of the calibrated pair, the
// reconstruction of position and orientation with its uncertainty, the
// oracle_depth reconstruction from a true depth buffer, 3D links and ordered
// 3D contours.
#include <vector>

#include <opencv2/core.hpp>

#include "render/calibration.hpp"
#include "vision/primitives.hpp"

namespace oac::vision {

struct StereoParams {
  // Candidates: a right primitive whose line crosses the left primitive's
  // epipolar line at min_intersection_angle or more must cross it within
  // `along_edge_px` of its position (primitives sit about 5 px apart along an
  // edge, so the true correspondence point is usually between two right
  // primitives; 3 px is a bit over half that spacing); one whose line runs
  // closer to the epipolar line must lie within `epipolar_band_px` of it.
  double epipolar_band_px = 1.5;
  double along_edge_px = 3.0;
  // Depth range of the left camera (z, m) in which matches are searched.
  double min_depth = 0.3;
  double max_depth = 3.0;
  // Orientation difference beyond which a candidate is rejected outright. A
  // short baseline (0.12 m at 1 m) turns an edge little between the views
  // unless it recedes steeply in depth.
  double max_orientation_difference = 20.0 * CV_PI / 180.0;
  // The multi-modal similarity ([A] §4, Krüger & Felsberg 2004): a weighted
  // mean of orientation, phase and colour (three sides) similarities, each in
  // [0, 1]. The source does not publish its weights; equal weights.
  double weight_orientation = 1.0;
  double weight_phase = 1.0;
  double weight_colour = 1.0;
  double min_similarity = 0.8;
  // Uniqueness (left-right consistency for sparse line primitives): two left
  // primitives whose best matches fall on one right primitive's line less
  // than `conflict_distance_px` apart claim the same right image point; only
  // the more similar keeps its match. Neighbours along one edge, whose
  // correspondence points lie a sample spacing apart on the shared right
  // line, do not conflict.
  bool left_right_consistency = true;
  double conflict_distance_px = 2.0;
  // Below this angle between the right line and the epipolar line the line
  // intersection is not used for sub-pixel correspondence (it is
  // ill-conditioned); the foot of the right position on the epipolar line is.
  double min_intersection_angle = 5.0 * CV_PI / 180.0;
  // Uncertainty model: the standard deviation of a 2D primitive's position
  // across its edge (px) and of its orientation (rad), propagated through
  // triangulation and plane intersection.
  // The source gives neither; on the rendered boxes of tests/unit/vision/test_stereo.cpp
  // the extractor's errors against the projected true edges were about
  // 0.06 px (median) and 0.15 px (90th percentile) across the edge, 1 deg and
  // 2 deg in orientation.
  double position_sigma_px = 0.15;
  double orientation_sigma = 1.5 * CV_PI / 180.0;
};

// One accepted stereo match.
struct StereoMatch {
  int left = -1, right = -1;
  cv::Point2d left_point, right_point;  // the corresponding sub-pixel points
  double similarity = 0;
};

// F with x_right^T F x_left = 0 for homogeneous pixels.
cv::Matx33d fundamental_matrix(const render::StereoCalibration& calib);

// The multi-modal similarity of two primitives in [0, 1] (0 when the
// orientation difference exceeds the limit). Undirected orientations are
// aligned first: when the two direction vectors point opposite ways, b's left
// and right sides and the sign of its phase are swapped before comparing.
double stereo_similarity(const Primitive2D& a, const Primitive2D& b, const StereoParams& params = {});

// Correspondences left -> right ([A] §4, thesis §4.1): epipolar band, depth
// range, multi-modal similarity over the threshold, best candidate (ties, and
// near ties within 0.02, go to the right sample nearest the correspondence
// point), unique. Matches come in the order of the left primitives.
// The right primitives are indexed by the angle of their epipolar plane about
// the baseline, so the search costs O(n log n + candidates).
std::vector<StereoMatch> match_stereo(const std::vector<Primitive2D>& left, const std::vector<Primitive2D>& right,
                                      const render::StereoCalibration& calib, const StereoParams& params = {});

// The 3D primitive of one correspondence: Λ by triangulation, Θ by
// intersecting the planes through each camera centre and its 2D line, phase
// and colours from the left primitive, and the uncertainty (position
// covariance and angular uncertainty of Θ) from the StereoParams sigmas.
Primitive3D reconstruct_match(const StereoMatch& match, const std::vector<Primitive2D>& left,
                              const std::vector<Primitive2D>& right, const render::StereoCalibration& calib,
                              const StereoParams& params = {});

// match_stereo followed by reconstruct_match for every match, in the order of
// the left primitives.
std::vector<Primitive3D> reconstruct_stereo(const std::vector<Primitive2D>& left,
                                            const std::vector<Primitive2D>& right,
                                            const render::StereoCalibration& calib, const StereoParams& params = {});

// oracle_depth: the 3D primitive from the true left depth buffer (metres
// along the optical axis, 0 where no surface; StereoFrame::left_depth).
struct DepthParams {
  // Pixels sampled around the primitive: up to `half_length_px` along its
  // line and `half_width_px` across it.
  double half_length_px = 4.0;
  double half_width_px = 1.0;
  // In each step along the line the nearest surface is taken (an edge on an
  // occluding contour belongs to the occluder, as stereo would see it); a 3D
  // line is fitted to the largest set of these points within
  // `outlier_distance` of a line through two of them, and the primitive
  // rejected when that set has fewer than `min_points`.
  double outlier_distance = 0.004;
  int min_points = 4;
  double min_depth = 0.05;
  double max_depth = 5.0;
};

// Position: the fitted 3D line's point nearest the ray through the left
// primitive; orientation: the line's direction. right_index stays -1; the
// uncertainty is the fit's (residual RMS as an isotropic position sigma, and
// residual / extent as the angular one).
std::vector<Primitive3D> reconstruct_with_depth(const std::vector<Primitive2D>& left, const cv::Mat& left_depth,
                                                const render::StereoCalibration& calib,
                                                const DepthParams& params = {});

// 3D links (thesis §4.4).
struct Link3DParams {
  // Only for primitives without a right match (oracle_depth): a left 2D link
  // is kept in 3D when the two primitives are at most `max_distance` apart and
  // their orientations at most `max_angle` apart, because a 2D link across a
  // depth discontinuity (an edge passing in front of another) must not join
  // two surfaces. Stereo matches use the thesis's rule alone.
  double max_distance = 0.03;                 // m
  double max_angle = 30.0 * CV_PI / 180.0;    // rad
  // Stereo matches: the right primitives of two left-linked primitives count
  // as linked when a chain of at most this many right links joins them. The
  // two images sample an edge at different points about 5 px apart, so two
  // left neighbours' correspondence points can fall on right primitives one
  // sample apart (a shared right primitive is 0, neighbours 1) or, where the
  // edge runs near the epipolar line and several right samples lie in the
  // band, two apart: the left neighbours 5 px apart then still correspond to
  // right points about 5 px apart on one right contour. 1 is the thesis's
  // rule as written (thesis §4.4). Only for pairs that are both flagged
  // near-epipolar (link_primitives_3d's last argument); elsewhere the
  // thesis's rule (on the complex scenes the longer reach everywhere merged
  // contours and halved the reflex's successes). Default 1 for the contours:
  // with 2 their reflex successes in the quick suite fell from 41 to 27 and
  // the brim grasps from 29 to 26 (docs/vision.md). The near-epipolar fit
  // walks two-hop links all the same (SmoothingParams::epipolar_right_link_hops),
  // which is what brings the rendered boxes' medians within 5 mm / 5 deg.
  int right_link_hops = 1;
};

// Per 3D primitive: 1 when its left 2D line lies within `max_angle` (rad) of
// the left epipolar line through its position (0 without a left primitive).
std::vector<char> near_epipolar_flags(const std::vector<Primitive3D>& primitives, const std::vector<Primitive2D>& left,
                                      const render::StereoCalibration& calib, double max_angle);

// Two 3D primitives are linked when their left 2D primitives are linked and
// their right 2D primitives are linked or the same one (thesis §4.4; see
// match_stereo for shared right primitives), "linked" on the right read as
// joined by at most Link3DParams::right_link_hops right links when both are
// flagged in `near_epipolar` (empty: every pair counts as flagged). When either has no right
// match the left link and the Link3DParams check decide.
Links link_primitives_3d(const std::vector<Primitive3D>& primitives, const Links& left_links,
                         const Links& right_links, const Link3DParams& params = {},
                         const std::vector<char>& near_epipolar = {});

// Smoothing of the 3D primitives along their contours (thesis §5.2: "position
// and orientation of the 3D primitives is smoothed [PWK06]"). With a 0.12 m
// baseline at 1 m a 1 deg error of either 2D orientation turns Θ by 10-30 deg
// (the two back-projected planes meet at about 7 deg), while the positions are
// good to a millimetre; so Θ is re-estimated from the positions of the
// primitive's neighbours along its 3D links.
struct SmoothingParams {
  int hops = 5;                              // link steps walked from the primitive
  // The walk stops at a primitive whose left 2D orientation differs by more
  // than this from the start's: a corner, where the contour turns.
  double max_turn = 20.0 * CV_PI / 180.0;
  int min_points = 4;                        // the primitive included; else it is left as it is
  // Points farther than this from the first line fit (mismatches) are dropped
  // before the second.
  double outlier_distance = 0.005;           // m

  // Edges near the epipolar line (thesis Fig. 7.8, 7.13). Their depth is
  // σ / sin(angle) uncertain per primitive (1-2 cm at 7 deg and 1 m), so a
  // 5-hop neighbourhood (about 6 cm of edge) leaves Θ's depth slope tens of
  // degrees off. For a primitive whose left 2D line is within
  // `epipolar_max_angle` of its epipolar line (0: off), the neighbourhood
  // grows along the links while the left-image positions stay on one straight
  // 2D line (within `straightness_px`), up to `epipolar_hops`, and the line is
  // fitted in the plane through the left camera centre and that 2D line (which
  // the left image fixes well) by weighted least squares on the inverse depths
  // (affine along the image of a 3D line), each weighted by the depth variance
  // the primitive carries (Primitive3D::position_covariance). Θ, Λ (on the
  // primitive's own left ray) and both uncertainties come from that fit.
  double epipolar_max_angle = 20.0 * CV_PI / 180.0;
  int epipolar_hops = 40;
  double straightness_px = 1.0;
  int epipolar_min_points = 6;
  // The right reach (Link3DParams::right_link_hops) of the links along which
  // that stretch grows. Two: where an edge runs near the epipolar line its
  // left neighbours often match right samples one apart, and the thesis's
  // one-link rule breaks the edge into 1-4 primitive pieces, too short for
  // the fit. Only the fit walks these links; the contours keep the 3D links
  // (perceive passes both).
  int epipolar_right_link_hops = 2;
  // Normalised residuals over this (after a robust rescale) are mismatches,
  // dropped before the second fit.
  double epipolar_outlier_sigmas = 3.0;
};

// For each primitive with enough neighbours: Θ := the direction of the line
// fitted (principal axis) to the neighbourhood's positions; Λ := that line's
// point nearest the left camera ray through its left 2D primitive (the image
// position is the precise part); orientation_uncertainty := the fit's slope
// error, the larger of that from the scatter about the line and that from
// the covariance the positions carry (times the neighbours per distinct
// right primitive, whose errors are shared). Near-epipolar primitives with
// a right match (see SmoothingParams) take the longer in-plane fit instead,
// when it has enough points; their
// position_covariance and orientation_uncertainty are then the fit's,
// inflated by the reduced chi-square when the residuals exceed the carried
// uncertainty and by the number of left primitives per distinct right
// primitive (neighbours sharing a right primitive share its error). The fits
// use the unsmoothed positions. Primitives without a left 2D primitive are
// left as they are. `near_epipolar_links` (null: links_3d) are the links the
// near-epipolar fit grows along (one list per primitive, else links_3d).
void smooth_along_links(std::vector<Primitive3D>& primitives, const Links& links_3d,
                        const std::vector<Primitive2D>& left, const render::StereoCalibration& calib,
                        const SmoothingParams& params = {}, const Links* near_epipolar_links = nullptr);

// Removes the 3D links whose left-image primitives turn by more than
// `max_turn` (rad, undirected orientations): a contour is a smooth edge, and a
// link across a box corner (which the primitives' 5 px spacing and the
// corner's blended orientation let through) would make one contour of a whole
// face outline, leaving no pair of distinct contours to grasp between.
void cut_sharp_turns(Links& links, const std::vector<Primitive3D>& primitives, const std::vector<Primitive2D>& left,
                     double max_turn);

// The thesis's two-pass ordering (§4.4) of `members` by the 2D distance of
// `centres[member]`: sort by distance to e0, then again by distance to the
// last element. "e0 picked randomly" is made deterministic: e0 is
// members.front(). Ties keep the input order.
std::vector<int> order_contour(const std::vector<int>& members, const std::vector<cv::Point2d>& centres);

// 3D contours: connected components of `links` with at least `min_size`
// primitives, each ordered by order_contour on the left image positions
// (left[primitives[i].left_index].position), its e0 the component's lowest
// index. Contours come in the order of their lowest index.
std::vector<Contour3D> contours_3d(const std::vector<Primitive3D>& primitives, const Links& links,
                                   const std::vector<Primitive2D>& left, int min_size = 3);

}  // namespace oac::vision
