#pragma once
// The compiled model of objects of the parametric set, element by element,
// against tests/data/objects/golden.txt. The golden file was written once from
// the MJCF text the objects were built from before they became specs (the
// text writer, objects_mjcf.cpp's body_mjcf, assets_mjcf and elastic_cup_wall,
// was removed after that): see tests/data/objects/README.md. Each object is a
// block of lines naming its bodies, geoms, joints and meshes with their
// values in the shortest text that reads back to the same bits, so that a block equals the golden one only if
// the model's values are the same to the bit.
#include <mujoco/mujoco.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sim/model_builder.hpp"
#include "sim/objects.hpp"
#include "sim/workcell.hpp"

namespace oac::test {

inline const std::string kObjectGoldenFile = std::string(OACBENCH_SOURCE_DIR) + "/tests/data/objects/golden.txt";

// One instance of every object type, in a grid over the cell, turned a
// little so that no rotation is the identity, every seventh one fixed.
inline std::vector<sim::ObjectInstance> one_of_every_type() {
  std::vector<sim::ObjectInstance> out;
  int i = 0;
  for (const sim::ObjectType& type : sim::object_types()) {
    // Appended piecewise: "t" + a temporary string trips GCC 12's -Wrestrict (a false positive).
    std::string name = std::to_string(i);
    name.insert(0, 1, 't');
    name += "_" + type.name;
    sim::ObjectInstance inst = sim::make_instance(type, name);
    inst.pose.pos = {0.2 + 0.15 * (i % 5), -0.4 + 0.2 * (i / 5), -0.2};
    const double yaw = 0.3 * i;
    inst.pose.quat = {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
    inst.fixed = i % 7 == 3;
    out.push_back(inst);
    ++i;
  }
  return out;
}

// Eight objects the randomiser draws from the whole set (seed 42): sizes,
// masses, colours and poses off the defaults.
inline sim::RandomiserSpec randomiser_of_every_type() {
  sim::RandomiserSpec r;
  r.count = 8;
  for (const sim::ObjectType& type : sim::object_types()) r.pool.push_back(type.name);
  return r;
}
inline std::vector<sim::ObjectInstance> randomised_objects() {
  return sim::randomiser_objects(randomiser_of_every_type(), 42);
}

// The objects the golden file holds.
inline std::vector<sim::ObjectInstance> golden_objects() {
  std::vector<sim::ObjectInstance> out = one_of_every_type();
  for (const auto& inst : randomised_objects()) out.push_back(inst);
  return out;
}

namespace golden_detail {

// The shortest text that reads back as the same double (or float): equal
// text, equal bits.
template <typename T>
std::string exact(T v) {
  char buf[40];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;
  return std::string(buf, end);
}

template <typename T>
std::string values(const T* v, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) {
    s += ' ';
    s += exact(v[i]);
  }
  return s;
}

inline std::string name_of(const mjModel* m, mjtObj type, int id) {
  if (id < 0) return "-";
  const char* n = mj_id2name(m, type, id);
  std::string out = n ? n : std::to_string(id);
  if (!n) out.insert(0, 1, '#');
  return out;
}

// FNV-1a over the bytes: a mesh's hundreds of vertices in one number.
inline std::uint64_t checksum(const void* data, std::size_t bytes) {
  std::uint64_t h = 1469598103934665603ull;
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

}  // namespace golden_detail

// The block of object `name` (body "obj_<name>" and the bodies under it) in `m`.
inline std::string object_block(const mjModel* m, const std::string& name) {
  using namespace golden_detail;
  const int root = mj_name2id(m, mjOBJ_BODY, ("obj_" + name).c_str());
  if (root < 0) return "no body obj_" + name + "\n";
  std::ostringstream o;
  o << "object " << name << "\n";
  for (int b = 0; b < m->nbody; ++b) {
    bool under = false;
    for (int a = b; a > 0; a = m->body_parentid[a])
      if (a == root) under = true;
    if (!under) continue;
    o << "body " << name_of(m, mjOBJ_BODY, b) << " parent " << name_of(m, mjOBJ_BODY, m->body_parentid[b])
      << " pos" << values(m->body_pos + 3 * b, 3) << " quat" << values(m->body_quat + 4 * b, 4) << " ipos"
      << values(m->body_ipos + 3 * b, 3) << " iquat" << values(m->body_iquat + 4 * b, 4) << " mass "
      << exact(m->body_mass[b]) << " inertia" << values(m->body_inertia + 3 * b, 3) << " joints " << m->body_jntnum[b]
      << "\n";
    for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      const int dof = m->jnt_dofadr[j];
      o << "joint " << name_of(m, mjOBJ_JOINT, j) << " type " << m->jnt_type[j] << " limited "
        << int(m->jnt_limited[j]) << " range" << values(m->jnt_range + 2 * j, 2) << " axis"
        << values(m->jnt_axis + 3 * j, 3) << " stiffness " << exact(m->jnt_stiffness[j]) << " damping "
        << exact(m->dof_damping[dof]) << " armature " << exact(m->dof_armature[dof]) << "\n";
    }
    for (int g = m->body_geomadr[b]; g >= 0 && g < m->body_geomadr[b] + m->body_geomnum[b]; ++g) {
      o << "geom " << name_of(m, mjOBJ_GEOM, g) << " type " << m->geom_type[g] << " contype " << m->geom_contype[g]
        << " conaffinity " << m->geom_conaffinity[g] << " condim " << m->geom_condim[g] << " group "
        << m->geom_group[g] << " size" << values(m->geom_size + 3 * g, 3) << " pos" << values(m->geom_pos + 3 * g, 3)
        << " quat" << values(m->geom_quat + 4 * g, 4) << " friction" << values(m->geom_friction + 3 * g, 3)
        << " solref" << values(m->geom_solref + mjNREF * g, mjNREF) << " solimp"
        << values(m->geom_solimp + mjNIMP * g, mjNIMP) << " margin " << exact(m->geom_margin[g]) << " rgba"
        << values(m->geom_rgba + 4 * g, 4) << " rbound " << exact(m->geom_rbound[g]);
      if (m->geom_type[g] == mjGEOM_MESH) {
        const int mesh = m->geom_dataid[g];
        const int nv = m->mesh_vertnum[mesh], nf = m->mesh_facenum[mesh];
        o << " mesh " << name_of(m, mjOBJ_MESH, mesh) << " vertices " << nv << " faces " << nf << " checksum "
          << std::hex << checksum(m->mesh_vert + 3 * m->mesh_vertadr[mesh], sizeof(float) * 3 * nv) << " "
          << checksum(m->mesh_face + 3 * m->mesh_faceadr[mesh], sizeof(int) * 3 * nf) << std::dec;
      }
      o << "\n";
    }
  }
  return o.str();
}

// The golden block of an object drawn at the origin (the randomiser's
// objects are), with its body at `pos` instead, where the workcell stages it
// above the cell: the position as the objects' text gave it (10 significant
// digits, 0 below 1e-13).
inline std::string golden_at(std::string block, const std::array<double, 3>& pos) {
  const std::string origin = " pos 0 0 0 quat ";
  const auto at = block.find(origin);
  if (at == std::string::npos) return "not drawn at the origin:\n" + block;
  std::string moved = " pos";
  for (double v : pos) {
    moved += ' ';
    moved += golden_detail::exact(std::abs(v) < 1e-13 ? 0.0 : sim::as_written(v, 10));
  }
  block.replace(at, origin.size(), moved + " quat ");
  return block;
}

// The blocks of the golden file by object name.
inline std::map<std::string, std::string> golden_blocks() {
  std::ifstream in(kObjectGoldenFile);
  std::map<std::string, std::string> out;
  std::string line, current;
  while (std::getline(in, line)) {
    if (line.rfind("object ", 0) == 0) current = line.substr(7);
    if (!current.empty()) out[current] += line + "\n";
  }
  return out;
}

}  // namespace oac::test
