#pragma once
// Point clouds from published meshes, the "Inputs" of [C] §IV-A: the vertices
// of a mesh (as [C] used the vertices of its four simulated models, Table I),
// or area-weighted samples of its surface.
//
// Sources: a small OFF reader (the CGAL sample meshes of Debian's
// libcgal-dev / libcgal-demo, which ship them inside data.tar.gz, read here
// straight from the tarball so that no mesh is copied into the tree), and
// assimp for everything else (the Collada duck of assimp-testmodels).
#include <array>
#include <cstdint>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "sim/model_builder.hpp"  // ModelPtr
#include "sim/objects.hpp"

namespace oac::grasp {

using PointCloud = std::vector<Eigen::Vector3d>;

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // polygons are fanned into triangles
};

// OFF (also COFF/NOFF/STOFF headers, '#' comments, colours after the face
// indices). Errors throw std::runtime_error "<source>:<line>: <what>".
TriangleMesh parse_off(std::istream& in, const std::string& source_name);
TriangleMesh read_off(const std::string& path);

// .off through read_off; anything else through assimp (all meshes of the
// scene, node transforms applied). Throws std::runtime_error naming the file.
TriangleMesh read_mesh(const std::string& path);

// The bytes of one member of a .tar.gz (ustar or GNU tar), e.g.
// ("/usr/share/doc/libcgal-dev/data.tar.gz", "data/meshes/bunny00.off").
// Throws std::runtime_error when the archive cannot be read or the member is
// missing.
std::string read_tar_gz_member(const std::string& tarball, const std::string& member);
// Several members in one pass over the archive (decompressing is the cost).
std::map<std::string, std::string> read_tar_gz_members(const std::string& tarball, const std::vector<std::string>& members);
// read_tar_gz_member + parse_off; errors name "tarball:member:line".
TriangleMesh read_off_from_tar_gz(const std::string& tarball, const std::string& member);

// The CGAL data tarball of this machine (libcgal-dev, else libcgal-demo), or
// "" when neither is installed.
std::string cgal_data_tarball();

// The vertices, without the duplicates some exporters write (exactly equal
// coordinates), in first-seen order.
PointCloud mesh_vertices(const TriangleMesh& mesh);

// `count` points uniform on the surface (triangles chosen by area, then
// uniform barycentric coordinates); std::mt19937_64 seeded with `seed`.
PointCloud sample_surface(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed);

// --- The project's objects (src/sim/objects.hpp) ----------------------------

// The surface of every geom of body `body_id` and of the bodies below it,
// in that body's frame, as triangles: boxes exactly, spheres, ellipsoids,
// cylinders and capsules tessellated with `segments` around the axis (and
// segments / 2 from pole to pole), meshes as they are. `data` must hold the
// result of mj_forward (geom_xpos / geom_xmat are read). Planes and height
// fields are skipped.
TriangleMesh body_surface(const mjModel* model, const mjData* data, int body_id, int segments = 32);

// An object of the project's set (e.g. make_instance(*find_object_type("mug"),
// "mug")) compiled alone and sampled: `count` area-weighted points on its
// geoms' surfaces, in its body frame (origin at the bottom centre of its
// footprint). Overlapping geoms give points inside the object too; a
// camera would not see those.
PointCloud object_surface_points(const sim::ObjectInstance& instance, std::size_t count, std::uint64_t seed);
// The surface those points are sampled from (body_surface of the object
// compiled alone), in its body frame.
TriangleMesh object_surface_mesh(const sim::ObjectInstance& instance);
// The model that mesh is read from: the instance alone, fixed at the world
// origin, with the scene's default classes.
sim::ModelPtr object_points_model(const sim::ObjectInstance& instance);

// The models of the box-decomposition measurements ([C] Table I and the CGAL
// comparison, docs/boxes.md): the vertices of CGAL's sample meshes bunny00,
// homer, duck (assimp's Collada duck), elephant, cow, mushroom, camel, hand,
// pig, then `object_samples` surface samples of our mug, can, box, phone and
// laptop. A model
// whose package is not installed is left out (tests check they are there).
struct NamedCloud {
  std::string name;
  PointCloud points;
};
// The mesh of one of them (a CGAL mesh, the duck, or object_surface_mesh of
// our object), in its own units; std::invalid_argument for another name.
TriangleMesh reference_mesh(const std::string& name);
// Their names, in that order.
const std::vector<std::string>& reference_model_names();
std::vector<NamedCloud> reference_models(std::size_t object_samples = 2000, std::uint64_t seed = 1);
// Only the named ones, in the order given (a CGAL mesh read alone, not the
// whole set); std::invalid_argument for a name not among them.
std::vector<NamedCloud> reference_models(const std::vector<std::string>& names, std::size_t object_samples = 2000,
                                         std::uint64_t seed = 1);

}  // namespace oac::grasp
