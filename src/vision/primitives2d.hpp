#pragma once
// Sparse 2D multi-modal primitives from one image ([A] §4, thesis §4.1,
// [KLW04]) and the 2D links between them by good continuation (thesis §4.4,
// [PWK06]). Conventions of the fields (orientation, left/right, phase) are
// those of primitives.hpp.
//
// The filter pair (one scale σ, on the grey image smoothed by G_σ):
//   odd  o = S_o ∇f · n_left            S_o = σ √(2π): a step of height A gives |o| = A
//   even e = -S_e n^T H n               S_e = S_o σ / √2
// with H the Hessian of the smoothed image and n the edge normal. S_e / S_o
// makes the two filters' amplitude responses equal at the peak frequency
// √2/σ of the even (second-derivative-of-Gaussian) band-pass, so (e, o) is a
// quadrature pair there: phase = atan2(o, e), magnitude = √(o² + e²) (local
// energy). A bright line gives e > 0, o = 0 (phase 0); a step brighter on the
// left gives o > 0, e = 0 at the edge (phase +π/2).
//
// The energy tensor T = S_o² ∇f ∇f^T + S_e² H H^T (a boundary tensor), smoothed
// over ρ, gives the edge normal (its principal eigenvector) and the intrinsic
// dimensionality test (coherence (λ1 - λ2) / (λ1 + λ2)); its trace is the
// squared energy whose maximum across the edge locates the primitive.
#include <vector>

#include <opencv2/core.hpp>

#include "vision/primitives.hpp"

namespace oac::vision {

struct PrimitiveParams {
  // [A] §4: primitives about 5 px apart along an edge.
  double spacing_px = 5.0;
  // Scale σ of the filter pair (px). The source's filter scale is not given;
  // 1.5 px keeps 5 px spaced primitives on edges 8 px apart separate.
  double sigma_px = 1.5;
  // Integration scale ρ of the energy tensor (px).
  double tensor_sigma_px = 1.0;
  // Minimum local energy (grey levels, 0-255 scale; a step of height A has
  // energy A). Not given by the source.
  double energy_threshold = 15.0;
  // Before filtering, a pixel further than this (grey levels) outside the
  // range of its eight neighbours takes its 3 x 3 median: no edge makes one
  // (a shadow-map speckle or impulse noise does). The energy threshold's 15
  // grey levels (ours); 0 leaves every pixel as it is.
  double isolated_pixel_threshold = 15.0;
  // Intrinsic dimensionality test: minimum coherence of the energy tensor in
  // [0, 1] (1 for a straight edge, 0 for an isotropic corner or blob).
  double min_coherence = 0.6;
  // Side colours are averaged around position ± colour_offset_px · n_left,
  // over ± colour_half_length_px along the edge; the middle colour over the
  // same length on the edge.
  double colour_offset_px = 3.0;
  double colour_half_length_px = 1.5;
};

// Sparse primitives of a BGR CV_8UC3 image (throws std::invalid_argument for
// another type). Candidates are the maxima of local energy across the edge
// above `energy_threshold` that pass the coherence test; primitives are then
// taken about `spacing_px` apart along each chain of candidates, at the
// sub-pixel energy maximum. Pixels closer to the border than the filters reach
// give none. Deterministic: the order is that of the chains in raster order.
std::vector<Primitive2D> extract_primitives(const cv::Mat& bgr, const PrimitiveParams& p = {});

struct LinkParams {
  // Proximity: at most this far apart (px); about 2 x PrimitiveParams::spacing_px.
  double max_distance_px = 10.0;
  // Collinearity (vision::collinearity) at least this: (|α_i| + |α_j|) / 2 <= 15°.
  double min_collinearity = 0.74;
  // Co-circularity: the signed angles α_i, α_j of the two lines with the
  // joining line nearly opposite, |α_i + α_j| / 2 <= this (rad), and each
  // |α| <= max_cocircular_angle (rad), which bounds the curvature.
  double max_cocircular_asymmetry = 0.15;
  double max_cocircular_angle = 0.5;
  // Colour similarity: after aligning the two edge directions, the RGB
  // distance / √3 of the left sides and of the right sides at most this.
  double max_colour_distance = 0.25;
  // Phase similarity: after aligning directions (a flip of t negates the
  // phase), the wrapped phase difference at most this (rad).
  double max_phase_difference = 0.8;
};

// Good-continuation links (thesis §4.4): i and j are linked when they are close,
// collinear or co-circular, and similar in colour and phase. Of the candidates
// each primitive keeps only the nearest ahead (along +t) and the nearest behind
// (-t), so a primitive links to its neighbours along the edge and not across to
// a parallel one; the result is the symmetric union of these choices.
Links link_primitives(const std::vector<Primitive2D>& prims, const LinkParams& p = {});

}  // namespace oac::vision
