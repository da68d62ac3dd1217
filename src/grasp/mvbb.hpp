#pragma once
// Approximate minimum-volume bounding box (MVBB) of a 3D point set after
// Barequet and Har-Peled ([C] §III-A, its ref. [14], as in Har-Peled's gdiam
// `gdiam_approx_mvbb_grid_sample`), the box primitive of Huebner et al. [C]:
//
//  1. a random sample of `sample_size` points ([C] §IV-A: 200);
//  2. an approximate diameter direction d1 of the sample, d2 the approximate
//     diameter direction of the sample projected onto the plane normal to d1,
//     d3 = d1 x d2;
//  3. the grid of directions i d1 + j d2 + k d3, i, j, k in [-g, g] ([C]
//     §IV-A: g = 3); per direction the sample is projected onto the normal
//     plane and the minimum-area rectangle of its 2D convex hull (rotating
//     calipers) gives a box; the smallest box wins;
//  4. refinement: re-fit perpendicular to each axis of the current box until
//     the volume stops falling;
//  5. the box, kept in its frame, is grown to contain every input point;
//  6. (ours) polishing: the support points of the whole cloud along the 26
//     directions of the box join the sample, and 4-5 run again while the
//     grown box shrinks (`polish_rounds`; 0 turns it off).
//
// Deterministic for a given seed (std::mt19937_64; no global RNG).
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace oac::grasp {

struct OrientedBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  // Columns are the box axes: orthonormal, right-handed (det = +1).
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();

  double volume() const { return 8.0 * half_extents.prod(); }
  // Box-frame coordinates of a world point.
  Eigen::Vector3d to_local(const Eigen::Vector3d& p) const { return rotation.transpose() * (p - center); }
  // `tolerance` is relative to the largest half extent (round-off of the
  // frame change), plus an absolute 1e-12.
  bool contains(const Eigen::Vector3d& p, double tolerance = 1e-9) const;
  std::array<Eigen::Vector3d, 8> corners() const;
};

struct MvbbParams {
  int grid_size = 3;               // [C] §IV-A: "we keep it small at 3"
  std::size_t sample_size = 200;   // [C] §IV-A: "sets of 200 points"
  int max_refinement_rounds = 10;  // gdiam-style re-fitting; stops earlier once no axis improves
  // Ours (step 6 above): re-fit with the cloud's support points added to the
  // sample; 0 gives [14]'s sample-then-grow box.
  int polish_rounds = 3;
  std::uint64_t seed = 0;
};

// Throws std::invalid_argument on an empty cloud. Degenerate clouds (one
// point, collinear, coplanar) give boxes with zero extents.
OrientedBox approximate_mvbb(const std::vector<Eigen::Vector3d>& points, const MvbbParams& params = {});
// The same on the subset `indices` of `points` (no copy of the cloud).
OrientedBox approximate_mvbb(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices,
                             const MvbbParams& params = {});

// The tightest box with the axes `rotation` (columns; made right-handed)
// around the points.
OrientedBox box_in_frame(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices,
                         const Eigen::Matrix3d& rotation);

// Minimum-area enclosing rectangle of 2D points (convex hull + rotating
// calipers). Returns the unit direction of one rectangle side and the area.
struct MinAreaRectangle {
  Eigen::Vector2d direction{1.0, 0.0};
  double area = 0.0;
};
MinAreaRectangle min_area_rectangle(std::vector<Eigen::Vector2d> points);

}  // namespace oac::grasp
