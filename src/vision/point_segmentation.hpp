#pragma once
// From a scene's 3D points to one cloud per object ([C] Fig. 5(j): "automatically
// pre-segmented"): the support plane (table / floor) fitted from the points by
// RANSAC and refined by least squares, the points above it kept, and those
// grouped into objects by connected components of occupied voxels (Euclidean
// clustering on a voxel grid). Nothing here knows where the floor or the
// objects truly are; only that the base frame's +Z points up (the calibration
// says so) and the region of the workspace where objects may lie.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace oac::vision {

struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, pointing away from the support (up)
  double offset = 0;                                   // n . p + offset = 0 on the plane
  double signed_distance(const Eigen::Vector3d& p) const { return normal.dot(p) + offset; }
};

struct PlaneFitParams {
  double inlier_distance = 0.006;   // m: RANSAC inlier band (half width)
  // RANSAC hypotheses (three points each): stop once a better plane would
  // have been drawn with this confidence, given the best inlier share so far
  // (N = log(1 - p) / log(1 - w^3)), but try at least min and at most max.
  double confidence = 0.999;
  int min_iterations = 50;
  int max_iterations = 3000;
  // Only planes whose normal is within this of the expected one are taken: a
  // side of a big box must not win over the table.
  Eigen::Vector3d expected_normal = Eigen::Vector3d::UnitZ();
  double max_tilt_deg = 15;
  std::uint64_t seed = 1;           // std::mt19937_64; no global RNG
};

struct PlaneFit {
  bool found = false;
  Plane plane;
  std::vector<std::size_t> inliers;  // within inlier_distance of the refined plane
  double rms = 0;                    // m, of the inliers' distances to the refined plane
};

// RANSAC on triples, scored by the inlier count; the best set refined by a
// total least squares fit (the covariance's smallest eigenvector, Eigen), and
// the inliers of the refined plane re-collected and fitted once more.
PlaneFit fit_plane_ransac(const std::vector<Eigen::Vector3d>& points, const PlaneFitParams& params = {});

// Least squares plane through the points (total least squares); normal turned
// towards `towards`.
Plane fit_plane_least_squares(const std::vector<Eigen::Vector3d>& points, const std::vector<std::size_t>& indices,
                              const Eigen::Vector3d& towards = Eigen::Vector3d::UnitZ());

struct ClusterParams {
  double voxel_size = 0.008;        // m: points in face- edge- or corner-adjacent voxels join one cluster
  std::size_t min_points = 60;      // smaller clusters are dropped as noise
};

// Connected components of the occupied voxels (26-neighbourhood), as index
// lists into `points`, largest first (ties: by the smallest voxel key, so the
// order does not depend on the input order's hashing).
std::vector<std::vector<std::size_t>> voxel_clusters(const std::vector<Eigen::Vector3d>& points,
                                                     const ClusterParams& params = {});

// The points with at least `min_neighbours` others within `radius` (a radius
// outlier filter, as PCL's RadiusOutlierRemoval): stereo's stray points
// between an object's edge and the background are sparser than its surface.
std::vector<Eigen::Vector3d> radius_filter(const std::vector<Eigen::Vector3d>& points, double radius, int min_neighbours);

// One point per occupied voxel (the mean of its points), in voxel-key order.
std::vector<Eigen::Vector3d> voxel_downsample(const std::vector<Eigen::Vector3d>& points, double voxel_size);

// The region of the workspace where objects may lie (robot base frame).
struct WorkspaceBox {
  Eigen::Vector3d min{0.25, -1.0, -0.60};
  Eigen::Vector3d max{1.00, 1.0, 0.50};
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
};

struct SegmentationParams {
  WorkspaceBox workspace;
  PlaneFitParams plane;
  double min_height = 0.008;        // m above the plane: lower points count as the plane (noise, foam)
  double max_height = 0.40;         // m above the plane: higher points are not objects on it
  ClusterParams clusters;
  // Radius outlier filter on each cluster (0 neighbours: off).
  double outlier_radius = 0.005;
  int outlier_min_neighbours = 0;
};

struct SegmentedScene {
  PlaneFit support;                 // the fitted plane
  std::size_t input_points = 0, workspace_points = 0, above_plane = 0;
  std::vector<std::vector<Eigen::Vector3d>> objects;  // one cloud per cluster, largest first
  std::size_t dropped_as_noise = 0; // points above the plane in clusters below min_points
};

// Crops to the workspace, fits the support plane, keeps the points between
// min_height and max_height above it and clusters them. Throws
// std::runtime_error when no plane is found.
SegmentedScene segment_objects(const std::vector<Eigen::Vector3d>& points, const SegmentationParams& params = {});

}  // namespace oac::vision
