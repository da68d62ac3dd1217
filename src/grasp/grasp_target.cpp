// The object of a hand grasp evaluation: centre of mass, r_max, scaling and
// the convex surface patches (grasp_target.hpp; Huebner et al. [C] §IV-B).
#include "grasp/grasp_target.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <Eigen/Geometry>

#include "grasp/grasp_quality.hpp"

namespace oac::grasp {

GraspTarget make_grasp_target(TriangleMesh mesh) {
  if (mesh.vertices.empty() || mesh.triangles.empty()) throw std::invalid_argument("make_grasp_target: empty mesh");
  GraspTarget t;
  // Closed if every undirected edge is shared by exactly two triangles.
  std::map<std::pair<int, int>, int> edges;
  double volume = 0, area = 0;
  Eigen::Vector3d vol_moment = Eigen::Vector3d::Zero(), area_moment = Eigen::Vector3d::Zero();
  for (const auto& tri : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(tri[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(tri[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(tri[2])];
    const double v = a.dot(b.cross(c)) / 6.0;  // signed tetrahedron with the origin
    volume += v;
    vol_moment += v * (a + b + c) / 4.0;
    const double ar = 0.5 * (b - a).cross(c - a).norm();
    area += ar;
    area_moment += ar * (a + b + c) / 3.0;
    for (int k = 0; k < 3; ++k) {
      const int i = tri[static_cast<std::size_t>(k)], j = tri[static_cast<std::size_t>((k + 1) % 3)];
      ++edges[{std::min(i, j), std::max(i, j)}];
    }
  }
  const bool closed = std::all_of(edges.begin(), edges.end(), [](const auto& e) { return e.second == 2; });
  if (closed && std::abs(volume) > 1e-12 * std::pow(std::sqrt(area), 3))
    t.centre_of_mass = vol_moment / volume;
  else
    t.centre_of_mass = area_moment / std::max(area, 1e-300);
  t.r_max = max_radius(mesh.vertices, t.centre_of_mass);
  t.mesh = std::move(mesh);
  return t;
}

TriangleMesh scaled_to_size(const TriangleMesh& mesh, double size) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double extent = (hi - lo).maxCoeff();
  if (!(extent > 0)) throw std::invalid_argument("scaled_to_size: degenerate mesh");
  TriangleMesh out = mesh;
  for (auto& v : out.vertices) v *= size / extent;
  return out;
}

std::vector<std::vector<Eigen::Vector3d>> surface_patches(const TriangleMesh& mesh, double cell, double thickness) {
  std::map<std::tuple<long, long, long>, std::vector<int>> cells;  // ordered: deterministic
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& tri = mesh.triangles[i];
    const Eigen::Vector3d c = (mesh.vertices[static_cast<std::size_t>(tri[0])] + mesh.vertices[static_cast<std::size_t>(tri[1])] +
                               mesh.vertices[static_cast<std::size_t>(tri[2])]) / 3.0;
    cells[{std::lround(std::floor(c.x() / cell)), std::lround(std::floor(c.y() / cell)), std::lround(std::floor(c.z() / cell))}]
        .push_back(static_cast<int>(i));
  }
  std::vector<std::vector<Eigen::Vector3d>> out;
  out.reserve(cells.size());
  for (const auto& [key, tris] : cells) {
    std::vector<Eigen::Vector3d> pts;
    for (int i : tris) {
      const auto& tri = mesh.triangles[static_cast<std::size_t>(i)];
      const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(tri[0])];
      const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(tri[1])];
      const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(tri[2])];
      const Eigen::Vector3d nrm = (b - a).cross(c - a);
      const Eigen::Vector3d unit = nrm.norm() > 0 ? Eigen::Vector3d(nrm.normalized()) : Eigen::Vector3d::Zero();
      for (const auto* v : {&a, &b, &c}) {
        pts.push_back(*v);
        if (thickness > 0) pts.push_back(*v - thickness * unit);
      }
    }
    out.push_back(std::move(pts));
  }
  return out;
}

}  // namespace oac::grasp
