#pragma once
// Fit-and-split box decomposition of Huebner et al. [C] §III-B to D.
//
// A box is cut only by planes parallel to its faces ([C] §III-B, Fig. 2b).
// The best cut is estimated in 2D ([C] §III-C): the points are projected onto
// grids on the three face planes A, B, C; on each grid the cut line sweeps
// both grid axes, and the split measure theta (eq. 1; six of them, two per
// face) is the summed area of the two cut rectangles (the bounding rectangles
// of the occupied cells on either side) over the area of the whole
// projection rectangle. The smallest theta gives the cut; the points are cut
// by that plane and each side gets its own MVBB ([C] §III-D). The split is
// kept only when the real volume gain of eq. 2,
//
//   Theta* = (V(C1) + V(C2) + V(A \ P)) / (V(P) + V(A \ P)),
//
// stays below the threshold t. Our reading of A: the boxes of the current
// approximation, i.e. the current leaves of the hierarchy (counting inner
// boxes too would count the same volume several times), so Theta* is the
// total box volume after the split over the total before it.
//
// Order: breadth first (a FIFO of boxes still to be tried); a box whose split
// is refused stays a leaf. [C] does not say in which order boxes are tried.
//
// Noise ([C] §III-D: "we do not preserve boxes ... that include a very low
// number of points"): a child with fewer than `min_points` points is dropped,
// its points belong to no leaf (they stay in the parent), and it counts with
// zero volume in Theta*.
#include <cstdint>
#include <vector>

#include "grasp/mvbb.hpp"

namespace oac::grasp {

struct DecompositionParams {
  double gain_threshold = 0.98;  // t; [C] §IV-A, Table I: 0.90, 0.94, 0.98
  // The 2D grid on the face planes. [C] gives no cell size; the cells are
  // square, `cells_along_longest_edge` of them along the longest box edge
  // (so the grid follows each box's scale), unless `cell_size` (> 0, point
  // units) fixes them in absolute terms.
  int cells_along_longest_edge = 32;
  double cell_size = 0.0;
  // [C] gives no number; 10 points is below any part of its Table I models
  // (the smallest cloud, the stapler, has 313 points in 2 boxes).
  std::size_t min_points = 10;
  std::size_t max_leaves = 256;  // a guard; [C]'s largest decomposition has 16 boxes
  MvbbParams mvbb;               // grid 3, sample 200 ([C] §IV-A); the seed is mixed per box
};

// A candidate cut: the plane local[axis] = offset in the frame of the box,
// found on the face grid `face` (the face normal to that box axis).
struct SplitCut {
  int face = -1;     // 0, 1, 2: the grid of the face normal to box axis `face`
  int axis = -1;     // the box axis the cut is normal to (one of the two spanning `face`)
  int cell = -1;     // grid index i of eq. 1: cells [0, i) on one side
  double offset = 0.0;
  double theta = 1.0;  // eq. 1 split measure: (area1 + area2) / area_whole
  bool valid() const { return axis >= 0; }
};

struct BoxNode {
  OrientedBox box;
  std::vector<int> points;  // indices into the input cloud
  int parent = -1;
  int children[2] = {-1, -1};
  int depth = 0;
  SplitCut cut;                 // the best cut tried on this box (invalid: none possible)
  double gain = 1.0;            // Theta* of that cut (eq. 2); 1 when none was tried
  bool split = false;           // true: an inner node (the cut was kept)
  std::size_t noise_points = 0; // points of children dropped as noise
  bool is_leaf() const { return !split; }
};

struct BoxTree {
  std::vector<BoxNode> nodes;  // nodes[0] is the root MVBB
  std::vector<int> leaves() const;
  double leaf_volume() const;
  std::size_t noise_points() const;
};

// Points of each node lying outside that node's box (tolerance as
// OrientedBox::contains), summed over the tree: the issue's `points_outside`
// metric, 0 by construction.
std::size_t points_outside(const BoxTree& tree, const std::vector<Eigen::Vector3d>& points);

// The six split measures of eq. 1 on `box`, the best of them returned. Only
// cuts with points on both sides count. `all_six`, when given, receives the
// best cut per (face, axis) in the order theta_1..theta_6 of eq. 1:
// (A, c), (A, b), (C, a), (C, b), (B, a), (B, c) with A, B, C the faces
// normal to the box axes a = 0, b = 1, c = 2.
SplitCut best_split(const OrientedBox& box, const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices,
                    const DecompositionParams& params, std::vector<SplitCut>* all_six = nullptr);

// The fit-and-split hierarchy of the whole cloud. Deterministic for a given
// params.mvbb.seed. Throws std::invalid_argument on an empty cloud.
BoxTree decompose(const std::vector<Eigen::Vector3d>& points, const DecompositionParams& params = {});

}  // namespace oac::grasp
