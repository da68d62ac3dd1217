// An object instance from its parts, in a model spec: the body with its
// geoms and masses, the meshes of its smooth rings, and the elastic cup's
// sprung wall.
#include <cmath>

#include "core/numeric.hpp"
#include "sim/model_builder.hpp"
#include "sim/objects_parts.hpp"

namespace oac::sim::object_parts {
namespace {

size_t size_count(Shape s) {
  switch (s) {
    case Shape::box: return 3;
    case Shape::cylinder: return 2;
    case Shape::capsule: return 2;
    case Shape::sphere: return 1;
    case Shape::ellipsoid: return 3;
  }
  return 3;
}

// The closed mesh of a smooth ring (outer and inner face, top and bottom
// annulus), vertices in the body frame, faces counter-clockwise seen from
// outside. Each face set has its own vertices so MuJoCo does not smooth the
// normals across the brim's edge.
struct RingMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> faces;
};

RingMesh ring_mesh(const Part::Ring& r) {
  const int n = kVisualRingSegments;
  RingMesh mesh;
  std::vector<Vec3>& v = mesh.vertices;
  auto at = [](double radius, double theta, double z) { return Vec3{radius * std::cos(theta), radius * std::sin(theta), z}; };
  // Four rings of 2n vertices: outer face (bottom, top), inner face, top annulus, bottom annulus.
  const double ob = r.r_bottom, ot = r.r_top, ib = r.r_bottom - r.wall, it = r.r_top - r.wall;
  for (int i = 0; i < n; ++i) {
    const double th = 2 * kPi * i / n;
    v.push_back(at(ob, th, r.z0)); v.push_back(at(ot, th, r.z1));   // outer: 4i, 4i+1 (block 0)
  }
  for (int i = 0; i < n; ++i) {
    const double th = 2 * kPi * i / n;
    v.push_back(at(ib, th, r.z0)); v.push_back(at(it, th, r.z1));   // inner (block 1)
  }
  for (int i = 0; i < n; ++i) {
    const double th = 2 * kPi * i / n;
    v.push_back(at(ot, th, r.z1)); v.push_back(at(it, th, r.z1));   // top (block 2)
  }
  for (int i = 0; i < n; ++i) {
    const double th = 2 * kPi * i / n;
    v.push_back(at(ob, th, r.z0)); v.push_back(at(ib, th, r.z0));   // bottom (block 3)
  }
  std::vector<std::array<int, 3>>& f = mesh.faces;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    auto idx = [&](int block, int k, int which) { return block * 2 * n + 2 * k + which; };
    // Outer face, normal outwards: (bottom i, bottom j, top j), (bottom i, top j, top i).
    f.push_back({idx(0, i, 0), idx(0, j, 0), idx(0, j, 1)});
    f.push_back({idx(0, i, 0), idx(0, j, 1), idx(0, i, 1)});
    // Inner face, normal towards the axis: the opposite winding.
    f.push_back({idx(1, i, 0), idx(1, j, 1), idx(1, j, 0)});
    f.push_back({idx(1, i, 0), idx(1, i, 1), idx(1, j, 1)});
    // Top annulus, normal up: (outer i, outer j, inner j), (outer i, inner j, inner i).
    f.push_back({idx(2, i, 0), idx(2, j, 0), idx(2, j, 1)});
    f.push_back({idx(2, i, 0), idx(2, j, 1), idx(2, i, 1)});
    // Bottom annulus, normal down.
    f.push_back({idx(3, i, 0), idx(3, j, 1), idx(3, j, 0)});
    f.push_back({idx(3, i, 0), idx(3, i, 1), idx(3, j, 1)});
  }
  return mesh;
}

// A value as the MJCF text gave it to MuJoCo (see as_written), with the
// text's rounded zeros.
double written(double v, int digits) { return std::abs(v) < 1e-13 ? 0.0 : as_written(v, digits); }

template <size_t N>
void set_written(double* target, const std::array<double, N>& v, size_t count, int digits = 10) {
  for (size_t i = 0; i < count; ++i) target[i] = written(v[i], digits);
}

void set_rgba(float target[4], const std::array<double, 4>& rgba, int digits) {
  for (int i = 0; i < 4; ++i) target[i] = static_cast<float>(as_written(rgba[i], digits));
}

mjtGeom geom_type(Shape s) {
  switch (s) {
    case Shape::box: return mjGEOM_BOX;
    case Shape::cylinder: return mjGEOM_CYLINDER;
    case Shape::capsule: return mjGEOM_CAPSULE;
    case Shape::sphere: return mjGEOM_SPHERE;
    case Shape::ellipsoid: return mjGEOM_ELLIPSOID;
  }
  return mjGEOM_BOX;
}

// The wall of the elastic cup: `rings` rows of `segments` wall pieces, each
// on a radial slide joint with a spring whose stiffness falls linearly from
// the bottom row to the top ([D] §III-D: "more rigid close to the cup
// bottom"; MuJoCo has no shell elements, docs/tactile.md). The pieces do not
// touch each other (contype 2, conaffinity 1), only what presses them.
struct WallPiece {
  Vec3 pos;
  double quat_w, quat_z;  // about the cup's axis
};
struct WallPieces {
  int rings = 0, segments = 0;
  double thickness = 0, half_height = 0, piece_mass = 0, armature = 0;
  std::vector<double> stiffness, damping, half_arc;  // per row
  std::vector<WallPiece> pieces;                     // row by row
  const WallPiece& piece(int row, int segment) const { return pieces[static_cast<size_t>(row * segments + segment)]; }
};

WallPieces elastic_cup_wall_pieces(const Sizes& s, double wall_mass) {
  WallPieces w;
  w.rings = static_cast<int>(std::lround(s("rings")));
  w.segments = static_cast<int>(std::lround(s("segments")));
  const double h = s("height"), r_top = s("radius"), r_bottom = s("base_radius");
  w.thickness = s("wall");
  const double k_top = s("stiffness_top"), k_bottom = s("stiffness_bottom");
  const double row = (h - 0.004) / w.rings;
  w.half_height = 0.48 * row;
  w.piece_mass = wall_mass / (w.rings * w.segments);
  // A piece weighs a fraction of a gram: alone on its spring it would ring
  // at a period of a few time steps. The joint's armature (a numerical
  // mass along the slide) slows it to about 20 steps, and the damping is
  // critical for that (a plastic wall does not ring).
  w.armature = 0.02;
  for (int i = 0; i < w.rings; ++i) {
    const double z = 0.004 + (i + 0.5) * row;
    const double radius = r_bottom + (r_top - r_bottom) * z / h - w.thickness / 2;
    const double k = k_bottom + (k_top - k_bottom) * (i + 0.5) / w.rings;
    w.stiffness.push_back(k);
    w.damping.push_back(2.0 * std::sqrt(k * (w.piece_mass + w.armature)));
    w.half_arc.push_back(0.47 * 2 * kPi * radius / w.segments);
    for (int j = 0; j < w.segments; ++j) {
      const double a = 2 * kPi * (j + 0.5) / w.segments;
      w.pieces.push_back({{radius * std::cos(a), radius * std::sin(a), z}, std::cos(a / 2), std::sin(a / 2)});
    }
  }
  return w;
}

}  // namespace

mjsBody* add_body(mjSpec* spec, mjsBody* parent, const ObjectInstance& inst, const std::vector<Part>& parts) {
  if (!(inst.mass > 0)) throw std::invalid_argument("object '" + inst.name + "': mass must be > 0");
  double total_weight = 0;
  for (const auto& p : parts) total_weight += p.mass_weight;
  const mjsDefault* object_class = require_default(spec, "object");

  const std::string prefix = "obj_" + inst.name;
  mjsBody* body = mjs_addBody(parent, nullptr);
  set_name(body->element, prefix);
  set_written(body->pos, inst.pose.pos, 3);
  set_written(body->quat, inst.pose.quat, 4);
  if (!inst.fixed) set_name(mjs_addFreeJoint(body)->element, prefix + "_joint");

  size_t last_solid = 0;
  for (size_t i = 0; i < parts.size(); ++i)
    if (!parts[i].visual_ring) last_solid = i;
  double assigned = 0;
  for (size_t i = 0; i < parts.size(); ++i) {
    const Part& p = parts[i];
    mjsGeom* geom = mjs_addGeom(body, object_class);
    set_name(geom->element, prefix + "_" + p.name);
    if (p.visual_ring) {
      geom->type = mjGEOM_MESH;
      set_string(geom->meshname, prefix + "_" + p.name);
      geom->contype = 0;
      geom->conaffinity = 0;
      geom->mass = 0;
      set_rgba(geom->rgba, p.rgba.value_or(inst.rgba), 6);
      continue;
    }
    // The last solid part takes the remainder so the masses sum to inst.mass.
    const double mass = i != last_solid ? inst.mass * p.mass_weight / total_weight : inst.mass - assigned;
    assigned += mass;
    geom->type = geom_type(p.shape);
    set_written(geom->size, p.size, size_count(p.shape));
    set_written(geom->pos, p.pos, 3);
    if (p.quat != kIdentity) set_written(geom->quat, p.quat, 4);
    if (p.group >= 0) geom->group = p.group;
    geom->mass = as_written(mass, 17);
    geom->friction[0] = written(inst.friction, 10);
    geom->friction[1] = 0.01;
    geom->friction[2] = 0.0005;
    set_rgba(geom->rgba, p.rgba.value_or(inst.rgba), 6);
  }
  return body;
}

void add_assets(mjSpec* spec, const ObjectInstance& inst, const std::vector<Part>& parts) {
  for (const auto& p : parts) {
    if (!p.visual_ring) continue;
    const RingMesh ring = ring_mesh(*p.visual_ring);
    std::vector<float> vertices;
    vertices.reserve(3 * ring.vertices.size());
    for (const auto& v : ring.vertices)
      for (double x : v) vertices.push_back(static_cast<float>(written(x, 7)));
    std::vector<int> faces;
    faces.reserve(3 * ring.faces.size());
    for (const auto& f : ring.faces) faces.insert(faces.end(), f.begin(), f.end());
    mjsMesh* mesh = mjs_addMesh(spec, nullptr);
    set_name(mesh->element, "obj_" + inst.name + "_" + p.name);
    mjs_setFloat(mesh->uservert, vertices.data(), static_cast<int>(vertices.size()));
    mjs_setInt(mesh->userface, faces.data(), static_cast<int>(faces.size()));
  }
}

void add_elastic_cup_wall(mjSpec* spec, mjsBody* base, const ObjectInstance& inst, const Sizes& s, double wall_mass) {
  const WallPieces wall = elastic_cup_wall_pieces(s, wall_mass);
  const mjsDefault* object_class = require_default(spec, "object");
  for (int i = 0; i < wall.rings; ++i) {
    for (int j = 0; j < wall.segments; ++j) {
      const WallPiece& w = wall.piece(i, j);
      const std::string name = "obj_" + inst.name + "_wall_" + std::to_string(i) + "_" + std::to_string(j);
      mjsBody* body = mjs_addBody(base, nullptr);
      set_name(body->element, name);
      // Not a "simple body": MuJoCo 4 gives a simple body the inverse weight
      // 1/mass (12000 here), without its joint's 20 g armature, and the
      // contact's regularisation grows with it: a 2.5 N push sank 2.4 mm into
      // a piece instead of 0.013 mm, and the squeeze's stiffness fell from
      // 8.2 to 2.7 N/mm at the bottom (docs/tactile.md, "The plastic cup").
      body->simple = 0;
      for (int k = 0; k < 3; ++k) body->pos[k] = as_written(w.pos[k], 9);
      body->quat[0] = as_written(w.quat_w, 9);
      body->quat[1] = 0;
      body->quat[2] = 0;
      body->quat[3] = as_written(w.quat_z, 9);
      mjsJoint* joint = mjs_addJoint(body, nullptr);
      set_name(joint->element, name);
      joint->type = mjJNT_SLIDE;
      set3(joint->axis, {1, 0, 0});
      joint->stiffness[0] = as_written(wall.stiffness[i], 9);
      joint->damping[0] = as_written(wall.damping[i], 9);
      joint->limited = mjLIMITED_TRUE;
      joint->range[0] = -0.02;
      joint->range[1] = 0.003;
      joint->armature = as_written(wall.armature, 9);
      mjsGeom* geom = mjs_addGeom(body, object_class);
      set_name(geom->element, name);
      geom->type = mjGEOM_BOX;
      geom->size[0] = as_written(wall.thickness / 2, 9);
      geom->size[1] = as_written(wall.half_arc[i], 9);
      geom->size[2] = as_written(wall.half_height, 9);
      geom->mass = as_written(wall.piece_mass, 9);
      geom->friction[0] = as_written(inst.friction, 9);
      geom->friction[1] = 0.01;
      geom->friction[2] = 0.0005;
      geom->contype = 2;
      geom->conaffinity = 1;
      set_rgba(geom->rgba, inst.rgba, 3);
    }
  }
}

}  // namespace oac::sim::object_parts
