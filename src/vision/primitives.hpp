#pragma once
// The multi-modal primitives of the early cognitive vision representation
// ([A] §4, thesis §4.1): sparse edge descriptors in each image (2D) and their
// stereo reconstructions (3D), with the links and contours that group them
// (thesis §4.4). These are plain data; the functions that make them live in
// primitives2d.hpp (extraction, 2D links), stereo.hpp (matching,
// reconstruction, 3D links, contours) and relations.hpp (co-planarity,
// collinearity, co-colority, contour similarity).
#include <Eigen/Core>

#include <vector>

#include <opencv2/core.hpp>

namespace oac::vision {

// Colours are RGB in [0, 1] (not OpenCV's BGR order).
using Colour = cv::Vec3f;

// A local image patch where the signal is intrinsically one-dimensional.
//
// Conventions:
// - `position` in OpenCV pixels: (0,0) is the centre of the top-left pixel,
//   u right, v down.
// - `orientation` in [0, pi): the direction t = (cos θ, sin θ) of the edge line
//   in (u, v) coordinates. An edge has no arrow, so θ and θ + pi are the same
//   edge; every stored value is reduced to [0, pi).
// - "left" and "right" are the two sides of the edge as seen walking along t
//   on the displayed image (v down): the left side lies in the direction
//   n_left = (sin θ, -cos θ), the right side in -n_left.
// - `phase` in (-pi, pi]: the local phase of the signal across the edge, taken
//   along n_left: 0 is a bright line on a darker surround, pi (or -pi) a dark
//   line, +pi/2 a step from dark (right side) to bright (left side), -pi/2 the
//   opposite step. Line-like means |cos(phase)| > |sin(phase)|.
struct Primitive2D {
  cv::Point2d position;
  double orientation = 0;
  double phase = 0;
  double magnitude = 0;        // local energy (amplitude of the quadrature pair), grey levels
  Colour colour_left{0, 0, 0}, colour_middle{0, 0, 0}, colour_right{0, 0, 0};
};

// Undirected links between primitives of one list: links[i] holds the
// indices j (sorted, no duplicates, no i) linked to i. Symmetric.
using Links = std::vector<std::vector<int>>;

// A spatial primitive Π = {Λ, Θ, Ω, (c_l, c_m, c_r)} in the robot base frame.
struct Primitive3D {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();     // Λ, m
  Eigen::Vector3d orientation = Eigen::Vector3d::UnitX(); // Θ, unit; sign arbitrary
  double phase = 0;                                       // Ω, from the left image's primitive
  Colour colour_left{0, 0, 0}, colour_middle{0, 0, 0}, colour_right{0, 0, 0};  // as seen in the left image
  int left_index = -1;         // the 2D primitive in the left image it was made from
  int right_index = -1;        // and its match in the right image (-1: none, e.g. oracle modes)
  double match_similarity = 0; // multi-modal similarity of the stereo match, [0, 1]
  // Reconstruction uncertainty: position covariance (m^2) from the matching's
  // sub-pixel uncertainty propagated through triangulation, and the angular
  // uncertainty of Θ (rad). Edges along the epipolar line have a large one.
  Eigen::Matrix3d position_covariance = Eigen::Matrix3d::Zero();
  double orientation_uncertainty = 0;
};

// A 3D contour (thesis §4.4): at least 3 primitives joined by 3D links through
// transitivity, ordered along the contour (thesis's two-pass ordering).
struct Contour3D {
  std::vector<int> primitives;  // indices into the Primitive3D list, in order
};

// Everything one perception pass produces from a stereo pair.
struct SceneRepresentation {
  std::vector<Primitive2D> left, right;
  Links left_links, right_links;
  std::vector<Primitive3D> primitives;
  Links links_3d;
  std::vector<Contour3D> contours;
};

}  // namespace oac::vision
