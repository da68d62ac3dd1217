#include "vision/point_segmentation.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <tuple>
#include <stdexcept>
#include <unordered_map>

#include "core/numeric.hpp"
#include "core/rng.hpp"

namespace oac::vision {

namespace {

std::size_t count_inliers(const std::vector<Eigen::Vector3d>& points, const Plane& plane, double band) {
  std::size_t n = 0;
  for (const auto& p : points)
    if (std::abs(plane.signed_distance(p)) <= band) ++n;
  return n;
}

std::vector<std::size_t> collect_inliers(const std::vector<Eigen::Vector3d>& points, const Plane& plane, double band) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (std::abs(plane.signed_distance(points[i])) <= band) out.push_back(i);
  return out;
}

struct VoxelKey {
  std::int64_t x, y, z;
  bool operator==(const VoxelKey& o) const { return x == o.x && y == o.y && z == o.z; }
  bool operator<(const VoxelKey& o) const { return std::tie(x, y, z) < std::tie(o.x, o.y, o.z); }
};
struct VoxelHash {
  std::size_t operator()(const VoxelKey& k) const {
    return static_cast<std::size_t>(splitmix64(static_cast<std::uint64_t>(k.x) * 73856093ULL ^
                                               static_cast<std::uint64_t>(k.y) * 19349663ULL ^
                                               static_cast<std::uint64_t>(k.z) * 83492791ULL));
  }
};

}  // namespace

Plane fit_plane_least_squares(const std::vector<Eigen::Vector3d>& points, const std::vector<std::size_t>& indices,
                              const Eigen::Vector3d& towards) {
  if (indices.size() < 3) throw std::invalid_argument("fit_plane_least_squares: fewer than 3 points");
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i : indices) mean += points[i];
  mean /= static_cast<double>(indices.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i : indices) {
    const Eigen::Vector3d d = points[i] - mean;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3d n = eig.eigenvectors().col(0);  // smallest eigenvalue first
  if (n.dot(towards) < 0) n = -n;
  Plane plane;
  plane.normal = n.normalized();
  plane.offset = -plane.normal.dot(mean);
  return plane;
}

PlaneFit fit_plane_ransac(const std::vector<Eigen::Vector3d>& points, const PlaneFitParams& params) {
  PlaneFit fit;
  if (points.size() < 3) return fit;
  const double min_cos = std::cos(params.max_tilt_deg * kPi / 180);
  const Eigen::Vector3d expected = params.expected_normal.normalized();
  Rng rng(params.seed, "plane_ransac");
  std::size_t best_count = 0;
  Plane best;
  double needed = params.max_iterations;
  for (int it = 0; it < params.max_iterations && (it < params.min_iterations || it < needed); ++it) {
    const auto a = points[rng.below(points.size())], b = points[rng.below(points.size())],
               c = points[rng.below(points.size())];
    Eigen::Vector3d n = (b - a).cross(c - a);
    const double norm = n.norm();
    if (norm < 1e-9) continue;
    n /= norm;
    if (n.dot(expected) < 0) n = -n;
    if (n.dot(expected) < min_cos) continue;
    Plane candidate{n, -n.dot(a)};
    const std::size_t count = count_inliers(points, candidate, params.inlier_distance);
    if (count > best_count) {
      best_count = count;
      best = candidate;
      const double w = static_cast<double>(count) / static_cast<double>(points.size());
      const double miss = 1 - w * w * w;
      needed = miss <= 0 ? 0 : miss >= 1 ? params.max_iterations : std::log(1 - params.confidence) / std::log(miss);
    }
  }
  if (best_count < 3) return fit;
  // Refine twice: least squares on the inliers, then on the refined plane's inliers.
  Plane plane = best;
  for (int round = 0; round < 2; ++round) {
    const auto inliers = collect_inliers(points, plane, params.inlier_distance);
    if (inliers.size() < 3) break;
    const Plane refined = fit_plane_least_squares(points, inliers, expected);
    if (refined.normal.dot(expected) < min_cos) break;
    plane = refined;
  }
  fit.found = true;
  fit.plane = plane;
  fit.inliers = collect_inliers(points, plane, params.inlier_distance);
  double ss = 0;
  for (std::size_t i : fit.inliers) ss += std::pow(plane.signed_distance(points[i]), 2);
  fit.rms = fit.inliers.empty() ? 0 : std::sqrt(ss / static_cast<double>(fit.inliers.size()));
  return fit;
}

std::vector<std::vector<std::size_t>> voxel_clusters(const std::vector<Eigen::Vector3d>& points,
                                                     const ClusterParams& params) {
  if (!(params.voxel_size > 0)) throw std::invalid_argument("voxel_clusters: voxel_size must be > 0");
  std::unordered_map<VoxelKey, std::vector<std::size_t>, VoxelHash> voxels;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d q = points[i] / params.voxel_size;
    voxels[{static_cast<std::int64_t>(std::floor(q.x())), static_cast<std::int64_t>(std::floor(q.y())),
            static_cast<std::int64_t>(std::floor(q.z()))}]
        .push_back(i);
  }
  // Breadth-first over occupied voxels in key order, so components and their
  // point order do not depend on the hash table's iteration order.
  std::vector<VoxelKey> keys;
  keys.reserve(voxels.size());
  for (const auto& [k, v] : voxels) keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  std::unordered_map<VoxelKey, int, VoxelHash> label;
  struct Component { std::vector<std::size_t> points; VoxelKey first; };
  std::vector<Component> components;
  for (const VoxelKey& seed : keys) {
    if (label.count(seed)) continue;
    const int id = static_cast<int>(components.size());
    components.push_back({{}, seed});
    std::deque<VoxelKey> queue{seed};
    label[seed] = id;
    while (!queue.empty()) {
      const VoxelKey k = queue.front();
      queue.pop_front();
      const auto& members = voxels.at(k);
      components[id].points.insert(components[id].points.end(), members.begin(), members.end());
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const VoxelKey n{k.x + dx, k.y + dy, k.z + dz};
            if ((dx || dy || dz) && voxels.count(n) && !label.count(n)) {
              label[n] = id;
              queue.push_back(n);
            }
          }
    }
  }
  std::vector<std::vector<std::size_t>> out;
  std::stable_sort(components.begin(), components.end(), [](const Component& a, const Component& b) {
    return a.points.size() != b.points.size() ? a.points.size() > b.points.size() : a.first < b.first;
  });
  for (auto& c : components) {
    if (c.points.size() < params.min_points) continue;
    std::sort(c.points.begin(), c.points.end());
    out.push_back(std::move(c.points));
  }
  return out;
}

std::vector<Eigen::Vector3d> radius_filter(const std::vector<Eigen::Vector3d>& points, double radius, int min_neighbours) {
  if (!(radius > 0)) throw std::invalid_argument("radius_filter: radius must be > 0");
  std::unordered_map<VoxelKey, std::vector<std::size_t>, VoxelHash> cells;
  auto key = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = p / radius;
    return VoxelKey{static_cast<std::int64_t>(std::floor(q.x())), static_cast<std::int64_t>(std::floor(q.y())),
                    static_cast<std::int64_t>(std::floor(q.z()))};
  };
  for (std::size_t i = 0; i < points.size(); ++i) cells[key(points[i])].push_back(i);
  const double r2 = radius * radius;
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const VoxelKey k = key(points[i]);
    int n = 0;
    for (int dx = -1; dx <= 1 && n < min_neighbours; ++dx)
      for (int dy = -1; dy <= 1 && n < min_neighbours; ++dy)
        for (int dz = -1; dz <= 1 && n < min_neighbours; ++dz) {
          const auto it = cells.find({k.x + dx, k.y + dy, k.z + dz});
          if (it == cells.end()) continue;
          for (std::size_t j : it->second)
            if (j != i && (points[j] - points[i]).squaredNorm() <= r2 && ++n >= min_neighbours) break;
        }
    if (n >= min_neighbours) out.push_back(points[i]);
  }
  return out;
}

std::vector<Eigen::Vector3d> voxel_downsample(const std::vector<Eigen::Vector3d>& points, double voxel_size) {
  if (!(voxel_size > 0)) throw std::invalid_argument("voxel_downsample: voxel_size must be > 0");
  std::map<VoxelKey, std::pair<Eigen::Vector3d, int>> voxels;
  for (const auto& p : points) {
    const Eigen::Vector3d q = p / voxel_size;
    auto& v = voxels[{static_cast<std::int64_t>(std::floor(q.x())), static_cast<std::int64_t>(std::floor(q.y())),
                      static_cast<std::int64_t>(std::floor(q.z()))}];
    if (v.second == 0) v.first.setZero();
    v.first += p;
    ++v.second;
  }
  std::vector<Eigen::Vector3d> out;
  out.reserve(voxels.size());
  for (const auto& [k, v] : voxels) out.push_back(v.first / v.second);
  return out;
}

SegmentedScene segment_objects(const std::vector<Eigen::Vector3d>& points, const SegmentationParams& params) {
  SegmentedScene scene;
  scene.input_points = points.size();
  std::vector<Eigen::Vector3d> inside;
  inside.reserve(points.size());
  for (const auto& p : points)
    if (params.workspace.contains(p)) inside.push_back(p);
  scene.workspace_points = inside.size();
  scene.support = fit_plane_ransac(inside, params.plane);
  if (!scene.support.found) throw std::runtime_error("segment_objects: no support plane among the points");
  std::vector<Eigen::Vector3d> above;
  for (const auto& p : inside) {
    const double h = scene.support.plane.signed_distance(p);
    if (h > params.min_height && h < params.max_height) above.push_back(p);
  }
  scene.above_plane = above.size();
  std::size_t kept = 0;
  for (const auto& cluster : voxel_clusters(above, params.clusters)) {
    std::vector<Eigen::Vector3d> cloud;
    cloud.reserve(cluster.size());
    for (std::size_t i : cluster) cloud.push_back(above[i]);
    if (params.outlier_min_neighbours > 0) cloud = radius_filter(cloud, params.outlier_radius, params.outlier_min_neighbours);
    if (cloud.size() < params.clusters.min_points) continue;
    kept += cloud.size();
    scene.objects.push_back(std::move(cloud));
  }
  scene.dropped_as_noise = above.size() - kept;
  return scene;
}

}  // namespace oac::vision
