#include "grasp/point_cloud.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <zlib.h>

#include "core/paths.hpp"
#include "sim/model_builder.hpp"
#include "sim/world.hpp"

namespace oac::grasp {
namespace {

[[noreturn]] void fail_at(const std::string& source, int line, const std::string& what) {
  throw std::runtime_error(source + ":" + std::to_string(line) + ": " + what);
}

// Reads the next line that is not blank and not a comment; false at the end.
bool next_content_line(std::istream& in, std::string& line, int& line_number) {
  while (std::getline(in, line)) {
    ++line_number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TriangleMesh parse_off(std::istream& in, const std::string& source_name) {
  std::string line;
  int line_number = 0;
  if (!next_content_line(in, line, line_number)) fail_at(source_name, line_number, "empty file, expected an OFF header");
  std::istringstream header(line);
  std::string keyword;
  header >> keyword;
  // The counts may follow the keyword on the same line ("OFF 8 6 0").
  if (keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0)
    fail_at(source_name, line_number, "expected an OFF header, found '" + keyword + "'");
  if (keyword.find("4") != std::string::npos || keyword.find("n") == 0)
    fail_at(source_name, line_number, "only 3D OFF is supported, found '" + keyword + "'");
  long vertex_count = -1, face_count = -1;
  if (!(header >> vertex_count)) {
    if (!next_content_line(in, line, line_number)) fail_at(source_name, line_number, "missing the vertex/face counts");
    header = std::istringstream(line);
    header >> vertex_count;
  }
  if (!(header >> face_count) || vertex_count < 0 || face_count < 0)
    fail_at(source_name, line_number, "expected '<vertices> <faces> <edges>' counts");

  TriangleMesh mesh;
  mesh.vertices.reserve(static_cast<std::size_t>(vertex_count));
  for (long v = 0; v < vertex_count; ++v) {
    if (!next_content_line(in, line, line_number))
      fail_at(source_name, line_number, "file ends after " + std::to_string(v) + " of " + std::to_string(vertex_count) + " vertices");
    std::istringstream fields(line);
    Eigen::Vector3d p;
    if (!(fields >> p.x() >> p.y() >> p.z())) fail_at(source_name, line_number, "expected three vertex coordinates");
    if (!p.allFinite()) fail_at(source_name, line_number, "vertex coordinate is not finite");
    mesh.vertices.push_back(p);
  }
  for (long f = 0; f < face_count; ++f) {
    if (!next_content_line(in, line, line_number))
      fail_at(source_name, line_number, "file ends after " + std::to_string(f) + " of " + std::to_string(face_count) + " faces");
    std::istringstream fields(line);
    int corners = 0;
    if (!(fields >> corners) || corners < 1) fail_at(source_name, line_number, "expected a face corner count");
    std::vector<int> index(static_cast<std::size_t>(corners));
    for (int& i : index) {
      if (!(fields >> i)) fail_at(source_name, line_number, "expected " + std::to_string(corners) + " vertex indices");
      if (i < 0 || i >= vertex_count)
        fail_at(source_name, line_number, "vertex index " + std::to_string(i) + " out of range [0, " + std::to_string(vertex_count) + ")");
    }
    for (int k = 1; k + 1 < corners; ++k) mesh.triangles.push_back({index[0], index[k], index[k + 1]});
  }
  return mesh;
}

TriangleMesh read_off(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return parse_off(in, path);
}

TriangleMesh read_mesh(const std::string& path) {
  const std::string extension = std::filesystem::path(path).extension().string();
  if (extension == ".off" || extension == ".OFF") return read_off(path);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw std::runtime_error(path + ": assimp: " + importer.GetErrorString());
  TriangleMesh mesh;
  // Walk the node tree so that each mesh lands where the file puts it.
  std::vector<std::pair<const aiNode*, aiMatrix4x4>> stack{{scene->mRootNode, scene->mRootNode->mTransformation}};
  while (!stack.empty()) {
    auto [node, transform] = stack.back();
    stack.pop_back();
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      const aiMesh* part = scene->mMeshes[node->mMeshes[m]];
      const int base = static_cast<int>(mesh.vertices.size());
      for (unsigned v = 0; v < part->mNumVertices; ++v) {
        const aiVector3D p = transform * part->mVertices[v];
        mesh.vertices.emplace_back(p.x, p.y, p.z);
      }
      for (unsigned f = 0; f < part->mNumFaces; ++f) {
        const aiFace& face = part->mFaces[f];
        for (unsigned k = 1; k + 1 < face.mNumIndices; ++k)
          mesh.triangles.push_back({base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[k]),
                                    base + static_cast<int>(face.mIndices[k + 1])});
      }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c)
      stack.emplace_back(node->mChildren[c], transform * node->mChildren[c]->mTransformation);
  }
  if (mesh.vertices.empty()) throw std::runtime_error(path + ": assimp: no vertices in the scene");
  return mesh;
}

std::map<std::string, std::string> read_tar_gz_members(const std::string& tarball, const std::vector<std::string>& members) {
  gzFile file = gzopen(tarball.c_str(), "rb");
  if (file == nullptr) throw std::runtime_error(tarball + ": cannot open");
  struct Closer {
    gzFile f;
    ~Closer() { gzclose(f); }
  } closer{file};
  auto read_exactly = [&](char* out, std::size_t n) {
    std::size_t done = 0;
    while (done < n) {
      const int got = gzread(file, out + done, static_cast<unsigned>(std::min<std::size_t>(n - done, 1u << 30)));
      if (got <= 0) return false;
      done += static_cast<std::size_t>(got);
    }
    return true;
  };
  std::map<std::string, std::string> found;
  std::string long_name;  // GNU tar's 'L' record names the next member
  char header[512];
  while (read_exactly(header, sizeof header)) {
    if (std::all_of(header, header + 512, [](char c) { return c == 0; })) break;  // end-of-archive block
    const std::size_t size = std::strtoull(std::string(header + 124, 12).c_str(), nullptr, 8);
    const char type = header[156];
    std::string name = long_name;
    long_name.clear();
    if (name.empty()) {
      name.assign(header, strnlen(header, 100));
      if (std::string(header + 257, 5) == "ustar" && header[345] != 0)
        name = std::string(header + 345, strnlen(header + 345, 155)) + "/" + name;
    }
    const std::size_t padded = (size + 511) / 512 * 512;
    std::string data;
    const bool wanted = type == 'L' || ((type == '0' || type == 0) && std::find(members.begin(), members.end(), name) != members.end());
    if (wanted) {
      data.resize(padded);
      if (!read_exactly(data.data(), padded)) break;
      data.resize(size);
      if (type == 'L') {
        long_name.assign(data.c_str());
        continue;
      }
      found[name] = std::move(data);
      if (found.size() == members.size()) return found;
      continue;
    }
    if (gzseek(file, static_cast<z_off_t>(padded), SEEK_CUR) < 0) break;
  }
  for (const auto& m : members)
    if (!found.count(m)) throw std::runtime_error(tarball + ": no member '" + m + "'");
  return found;
}

std::string read_tar_gz_member(const std::string& tarball, const std::string& member) {
  return read_tar_gz_members(tarball, {member}).at(member);
}

TriangleMesh read_off_from_tar_gz(const std::string& tarball, const std::string& member) {
  std::istringstream in(read_tar_gz_member(tarball, member));
  return parse_off(in, tarball + ":" + member);
}

std::string cgal_data_tarball() {
  for (const char* candidate : {"/usr/share/doc/libcgal-dev/data.tar.gz", "/usr/share/doc/libcgal-demo/data.tar.gz"})
    if (std::filesystem::exists(candidate)) return candidate;
  return "";
}

PointCloud mesh_vertices(const TriangleMesh& mesh) {
  PointCloud points;
  points.reserve(mesh.vertices.size());
  auto less = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  };
  std::map<Eigen::Vector3d, bool, decltype(less)> seen(less);
  for (const auto& v : mesh.vertices)
    if (seen.emplace(v, true).second) points.push_back(v);
  return points;
}

PointCloud sample_surface(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed) {
  std::vector<double> cumulative_area;
  cumulative_area.reserve(mesh.triangles.size());
  double total = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    total += 0.5 * (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).norm();
    cumulative_area.push_back(total);
  }
  if (total <= 0.0) throw std::invalid_argument("sample_surface: the mesh has no area");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  PointCloud points;
  points.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double pick = unit(rng) * total;
    const std::size_t t = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(cumulative_area.begin(), cumulative_area.end(), pick) - cumulative_area.begin()),
        mesh.triangles.size() - 1);
    double u = unit(rng), v = unit(rng);
    if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;  // fold the square onto the triangle
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d& a = mesh.vertices[tri[0]];
    points.push_back(a + u * (mesh.vertices[tri[1]] - a) + v * (mesh.vertices[tri[2]] - a));
  }
  return points;
}

namespace {

// Revolves the profile (radius, z) about the z axis into triangles.
void add_revolved(const std::vector<Eigen::Vector2d>& profile, int segments, const Eigen::Vector3d& scale,
                  const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation, TriangleMesh& mesh) {
  const int base = static_cast<int>(mesh.vertices.size());
  for (const auto& rz : profile)
    for (int s = 0; s < segments; ++s) {
      const double a = 2.0 * M_PI * s / segments;
      const Eigen::Vector3d local(rz.x() * std::cos(a), rz.x() * std::sin(a), rz.y());
      mesh.vertices.push_back(rotation * local.cwiseProduct(scale) + translation);
    }
  for (int k = 0; k + 1 < static_cast<int>(profile.size()); ++k)
    for (int s = 0; s < segments; ++s) {
      const int a = base + k * segments + s, b = base + k * segments + (s + 1) % segments;
      const int c = a + segments, d = b + segments;
      mesh.triangles.push_back({a, b, d});
      mesh.triangles.push_back({a, d, c});
    }
}

std::vector<Eigen::Vector2d> arc(double z_offset, double from, double to, int steps) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i <= steps; ++i) {
    const double phi = from + (to - from) * i / steps;
    out.emplace_back(std::sin(phi), std::cos(phi) + z_offset);
  }
  return out;
}

}  // namespace

TriangleMesh body_surface(const mjModel* model, const mjData* data, int body_id, int segments) {
  if (body_id < 0 || body_id >= model->nbody) throw std::invalid_argument("body_surface: no body " + std::to_string(body_id));
  segments = std::max(segments, 4);
  Eigen::Matrix3d body_rotation;
  for (int i = 0; i < 9; ++i) body_rotation(i / 3, i % 3) = data->xmat[9 * body_id + i];
  const Eigen::Vector3d body_position(data->xpos[3 * body_id], data->xpos[3 * body_id + 1], data->xpos[3 * body_id + 2]);
  auto in_subtree = [&](int b) {
    for (; b > 0; b = model->body_parentid[b])
      if (b == body_id) return true;
    return b == body_id;
  };
  TriangleMesh mesh;
  for (int g = 0; g < model->ngeom; ++g) {
    if (!in_subtree(model->geom_bodyid[g])) continue;
    Eigen::Matrix3d world_rotation;
    for (int i = 0; i < 9; ++i) world_rotation(i / 3, i % 3) = data->geom_xmat[9 * g + i];
    const Eigen::Vector3d world_position(data->geom_xpos[3 * g], data->geom_xpos[3 * g + 1], data->geom_xpos[3 * g + 2]);
    const Eigen::Matrix3d r = body_rotation.transpose() * world_rotation;
    const Eigen::Vector3d t = body_rotation.transpose() * (world_position - body_position);
    const double* size = model->geom_size + 3 * g;
    const int base = static_cast<int>(mesh.vertices.size());
    switch (model->geom_type[g]) {
      case mjGEOM_BOX: {
        for (int c = 0; c < 8; ++c)
          mesh.vertices.push_back(r * Eigen::Vector3d((c & 1) ? size[0] : -size[0], (c & 2) ? size[1] : -size[1],
                                                      (c & 4) ? size[2] : -size[2]) + t);
        // Two triangles per face, corners indexed by their sign bits.
        constexpr int kFaces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
        for (const auto& f : kFaces) {
          mesh.triangles.push_back({base + f[0], base + f[1], base + f[2]});
          mesh.triangles.push_back({base + f[0], base + f[2], base + f[3]});
        }
        break;
      }
      case mjGEOM_SPHERE:
        add_revolved(arc(0.0, 0.0, M_PI, segments / 2), segments, Eigen::Vector3d::Constant(size[0]), r, t, mesh);
        break;
      case mjGEOM_ELLIPSOID:
        add_revolved(arc(0.0, 0.0, M_PI, segments / 2), segments, Eigen::Vector3d(size[0], size[1], size[2]), r, t, mesh);
        break;
      case mjGEOM_CYLINDER: {
        const double h = size[1] / size[0];  // the profile is scaled by the radius
        add_revolved({{0.0, h}, {1.0, h}, {1.0, -h}, {0.0, -h}}, segments, Eigen::Vector3d::Constant(size[0]), r, t, mesh);
        break;
      }
      case mjGEOM_CAPSULE: {
        const double h = size[1] / size[0];
        std::vector<Eigen::Vector2d> profile = arc(h, 0.0, M_PI / 2, segments / 4);
        const auto lower = arc(-h, M_PI / 2, M_PI, segments / 4);
        profile.insert(profile.end(), lower.begin(), lower.end());
        add_revolved(profile, segments, Eigen::Vector3d::Constant(size[0]), r, t, mesh);
        break;
      }
      case mjGEOM_MESH: {
        const int id = model->geom_dataid[g];
        const int first = model->mesh_vertadr[id];
        for (int v = 0; v < model->mesh_vertnum[id]; ++v) {
          const float* p = model->mesh_vert + 3 * (first + v);
          mesh.vertices.push_back(r * Eigen::Vector3d(p[0], p[1], p[2]) + t);
        }
        for (int f = 0; f < model->mesh_facenum[id]; ++f) {
          const int* face = model->mesh_face + 3 * (model->mesh_faceadr[id] + f);
          mesh.triangles.push_back({base + face[0], base + face[1], base + face[2]});
        }
        break;
      }
      default:
        break;  // planes, height fields: no closed surface
    }
  }
  return mesh;
}

PointCloud object_surface_points(const sim::ObjectInstance& instance, std::size_t count, std::uint64_t seed) {
  return sample_surface(object_surface_mesh(instance), count, seed);
}

sim::ModelPtr object_points_model(const sim::ObjectInstance& instance) {
  const sim::ObjectType* type = sim::find_object_type(instance.type);
  if (type == nullptr) throw std::invalid_argument("object_surface_mesh: no object type '" + instance.type + "'");
  sim::ObjectInstance placed = instance;
  placed.pose = sim::Pose{};
  placed.fixed = true;  // the body frame is then the world frame
  const sim::SpecPtr spec = sim::parse_mjcf_file(mjcf_dir() / "scenes/classes.xml");
  sim::set_string(spec->modelname, "object_points");
  sim::add_objects(spec.get(), {placed});
  return sim::compile_spec(spec.get(), "the surface model of object '" + placed.name + "'");
}

TriangleMesh object_surface_mesh(const sim::ObjectInstance& instance) {
  const sim::ModelPtr model = object_points_model(instance);
  std::unique_ptr<mjData, void (*)(mjData*)> data(mj_makeData(model.get()), mj_deleteData);
  mj_forward(model.get(), data.get());
  const int body = mj_name2id(model.get(), mjOBJ_BODY, ("obj_" + instance.name).c_str());
  if (body < 0) throw std::runtime_error("object_surface_mesh: the model of '" + instance.name + "' has no body obj_" + instance.name);
  return body_surface(model.get(), data.get(), body);
}

TriangleMesh reference_mesh(const std::string& name) {
  static const std::vector<std::string> cgal_meshes = {"bunny00", "homer", "elephant", "cow", "mushroom", "camel", "hand", "pig"};
  if (std::find(cgal_meshes.begin(), cgal_meshes.end(), name) != cgal_meshes.end()) {
    const std::string tarball = cgal_data_tarball();
    if (tarball.empty()) throw std::runtime_error("reference_mesh: '" + name + "' needs libcgal-dev or libcgal-demo (tools/setup.sh)");
    return read_off_from_tar_gz(tarball, "data/meshes/" + name + ".off");
  }
  if (name == "duck") return read_mesh("/usr/share/assimp/models/Collada/duck.dae");
  if (const auto* type = sim::find_object_type(name)) return object_surface_mesh(sim::make_instance(*type, name));
  throw std::invalid_argument("reference_mesh: unknown model '" + name + "'");
}

const std::vector<std::string>& reference_model_names() {
  static const std::vector<std::string> names = {"bunny00", "homer", "duck", "elephant", "cow", "mushroom",
                                                 "camel",   "hand",  "pig",  "mug",      "can", "box",
                                                 "phone",   "laptop"};
  return names;
}

std::vector<NamedCloud> reference_models(const std::vector<std::string>& names, std::size_t object_samples,
                                         std::uint64_t seed) {
  static const std::vector<std::string> cgal_meshes = {"bunny00", "homer", "elephant", "cow", "mushroom", "camel", "hand", "pig"};
  const char* duck = "/usr/share/assimp/models/Collada/duck.dae";
  const auto is_cgal = [&](const std::string& n) { return std::find(cgal_meshes.begin(), cgal_meshes.end(), n) != cgal_meshes.end(); };
  // The CGAL meshes asked for, in one pass over the archive.
  std::map<std::string, std::string> files;
  std::vector<std::string> members;
  for (const auto& n : names)
    if (is_cgal(n)) members.push_back("data/meshes/" + n + ".off");
  const std::string tarball = cgal_data_tarball();
  if (!members.empty() && !tarball.empty()) files = read_tar_gz_members(tarball, members);
  std::vector<NamedCloud> out;
  for (const auto& n : names) {
    if (is_cgal(n)) {
      const std::string member = "data/meshes/" + n + ".off";
      if (!files.count(member)) continue;
      std::istringstream in(files.at(member));
      out.push_back({n, mesh_vertices(parse_off(in, tarball + ":" + member))});
    } else if (n == "duck") {
      if (std::filesystem::exists(duck)) out.push_back({n, mesh_vertices(read_mesh(duck))});
    } else if (const auto* type = sim::find_object_type(n)) {
      out.push_back({n, object_surface_points(sim::make_instance(*type, n), object_samples, seed)});
    } else {
      throw std::invalid_argument("reference_models: unknown model '" + n + "'");
    }
  }
  return out;
}

std::vector<NamedCloud> reference_models(std::size_t object_samples, std::uint64_t seed) {
  return reference_models(reference_model_names(), object_samples, seed);
}

}  // namespace oac::grasp
