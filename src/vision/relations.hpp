#pragma once
// The relations between primitives of [A] §4 and thesis §4.2-4.3.
//
// Collinearity and co-colority are computed on the 2D projections (the left
// image's primitives), because the 3D reconstruction is too uncertain for them
// ([A] §4); co-planarity on the 3D primitives.
#include "vision/primitives.hpp"

namespace oac::vision {

// The unit normal pointing to the left side of an edge of orientation θ
// (primitives.hpp): (sin θ, -cos θ).
cv::Point2d left_normal(double orientation);

// The angle (rad, in [-pi/2, pi/2]) between an undirected line of orientation
// θ and the undirected line along `v`.
double line_angle(double orientation, const cv::Point2d& v);

// [A] §4: col(π_i, π_j) = 1 - |sin((|α_i| + |α_j|) / 2)|, with α_i, α_j the
// angles between each primitive's line and the line joining their positions
// ([A] Fig. 3(b)). 1 for two primitives on one straight line; 0 for two
// parallel primitives side by side. Coincident positions give 1 when the
// orientations agree (the joining line is then taken along π_i).
double collinearity(const Primitive2D& a, const Primitive2D& b);

// The colour of the side of `a` that faces `b`: left when b lies on a's left
// (left_normal · (b - a) >= 0), right otherwise.
Colour facing_colour(const Primitive2D& a, const Primitive2D& b);

// [A] §4, thesis eq. 4.1: coc = 1 - d_c(c_i, c_j) on the facing sides. d_c is
// the Euclidean RGB distance divided by sqrt(3), so coc lies in [0, 1] (the
// source does not say how it scales RGB; this keeps 1 - d_c meaningful).
double cocolority(const Primitive2D& a, const Primitive2D& b);

// [A] §4, thesis eq. 4.3: cop = 1 - |proj_{Θj x v_ij}(Θi x v_ij)|.
// Read literally with unnormalised vectors the value depends on the lengths
// and is 1 - |Θi x v| for two co-planar primitives; the relation it names is
// the agreement of the two planes each primitive spans with the joining line
// v_ij. We take unit normals n_i = Θi x v / |Θi x v|, n_j likewise, and the
// component of n_i perpendicular to n_j: cop = 1 - |n_i - proj_{n_j}(n_i)|
// = 1 - sin φ, φ the angle between the planes (docs/vision.md). 1 when
// co-planar, 0 when the planes are perpendicular. A primitive along v (within
// 3°) spans no plane; any plane through it contains the other, so cop is 1.
double coplanarity(const Primitive3D& a, const Primitive3D& b);

// sin 3°: below this |Θ x v̂| a primitive is taken to lie along the joining
// line (coplanarity). Two primitives of one straight edge then count as
// co-planar instead of spanning an arbitrary plane out of their few degrees of
// reconstruction noise.
inline constexpr double kAlongLineSine = 0.052335956242943835;

}  // namespace oac::vision
