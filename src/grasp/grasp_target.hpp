#pragma once
// The object a hand grasp is evaluated on (Huebner et al. [C] §IV-B: the
// models grasped in GraspIt!): its mesh in metres, its centre of mass (the
// point the spherical grasps aim at and the torques of ε and V are taken
// about) and GraspIt's max radius r_max (the torque scale of the wrenches,
// grasp_quality.hpp); and the mesh cut into the convex patches MuJoCo can
// collide (hand_evaluator.hpp builds its model from them).
//
// MuJoCo collides a mesh by its convex hull, so a non-convex surface is
// given to it as convex patches: the triangles grouped by the cell of their
// centroids, one mesh geom per group; concavities smaller than a cell are
// filled (docs/boxes.md, "Object geometry").
#include <vector>

#include <Eigen/Core>

#include "grasp/point_cloud.hpp"

namespace oac::grasp {

// The object of a grasp evaluation, in metres.
struct GraspTarget {
  TriangleMesh mesh;
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();
  double r_max = 0;  // largest distance from the centre of mass to a vertex (GraspIt's max radius)
};
// Centre of mass of the solid when the mesh is closed (signed tetrahedra,
// uniform density), else the area-weighted centroid of the surface.
GraspTarget make_grasp_target(TriangleMesh mesh);
// The mesh scaled about the origin so that its largest axis-aligned extent is
// `size` (m).
TriangleMesh scaled_to_size(const TriangleMesh& mesh, double size);
// The triangles' vertices grouped by the cell of their centroids (cubic cells
// of edge `cell`), one vertex list per non-empty cell, in cell order; with
// `thickness` > 0 each vertex also appears moved that far against its
// triangle's normal (inward for outward-oriented meshes), so that flat
// patches have a volume.
std::vector<std::vector<Eigen::Vector3d>> surface_patches(const TriangleMesh& mesh, double cell, double thickness = 0);

}  // namespace oac::grasp
