#pragma once
// The pieces the files of the parametric object set share (sim/objects.hpp is
// the interface; this header is private to src/sim). An object type is a list
// of MuJoCo primitive geoms ("parts") computed from an instance's sizes:
// - objects_geometry.cpp: the parts' shapes (rotations, volumes, bounding
//   radii) and the building blocks the builders compose (ring walls, discs,
//   handles);
// - object_builders.cpp: each type's parts, its circular edges and its entry
//   in the type table (parameters, defaults, bounds, source);
// - objects_spec.cpp: an instance's body and meshes in a model spec, from
//   its parts;
// - objects.cpp: the registry that binds the three together behind
//   ObjectType's function objects.
// The body and the bounding radius are both derived from the one parts list,
// so they cannot disagree.
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/objects.hpp"

namespace oac::sim::object_parts {

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  // w x y z

constexpr Quat kIdentity{1, 0, 0, 0};

enum class Shape { box, cylinder, capsule, sphere, ellipsoid };

// One geom of an object, in the body frame.
struct Part {
  std::string name;             // suffix after "obj_<instance>_"
  Shape shape = Shape::box;
  Vec3 size{0, 0, 0};           // MuJoCo's size semantics (half sizes)
  Vec3 pos{0, 0, 0};
  Quat quat = kIdentity;
  double mass_weight = 0;       // share of the body mass: the part's volume
  std::optional<std::array<double, 4>> rgba;  // only where the thesis names another colour
  // MuJoCo geom group; -1: the "object" class's (2, drawn). 3 is not drawn.
  int group = -1;
  // A visual-only smooth ring (a mesh, no collisions, no mass) over the box
  // segments of a round wall; see add_wall.
  struct Ring { double r_bottom = 0, r_top = 0, z0 = 0, z1 = 0, wall = 0; };
  std::optional<Ring> visual_ring;
};

// The segments of a drawn smooth ring: within 0.12 % of the radius (0.05 mm
// on a 40 mm mug), so an edge of the rendered brim is round to a tenth of a
// pixel at 1 m.
constexpr int kVisualRingSegments = 64;

// ---------------------------------------------------------------------------
// Geometry (objects_geometry.cpp)

Quat quat_mul(const Quat& a, const Quat& b);
Quat axis_angle(const Vec3& axis, double angle);
// The rotation taking +Z onto the unit vector `dir`.
Quat z_onto(const Vec3& dir);
double norm(const Vec3& v);
double volume(Shape shape, const Vec3& s);
// Radius of the sphere about the geom centre that MuJoCo itself uses (geom_rbound).
double part_rbound(const Part& p);
// A part whose share of the body mass is its volume.
Part make_part(std::string name, Shape shape, Vec3 size, Vec3 pos, Quat quat = kIdentity);
// "07" for 7: the segment numbers in part names.
std::string two_digits(int i);
// The radius about the body origin that holds every part.
double parts_bounding_radius(const std::vector<Part>& parts);

// The building blocks of the builders; each appends its parts to `parts`.
// A conical (or cylindrical) wall of `segments` tilted boxes, drawn as a
// smooth ring (the definition says why).
void add_wall(std::vector<Part>& parts, const std::string& prefix, double r_bottom, double r_top,
              double z0, double z1, double wall, int segments);
// A flat disc (bottom or lid) of outer radius `radius` from z0 to z0 + thickness.
void add_disc(std::vector<Part>& parts, const std::string& name, double radius, double z0,
              double thickness);
// A capsule from a to b.
Part capsule_between(std::string name, const Vec3& a, const Vec3& b, double radius);
// A D-shaped handle on the +X side of a wall, as an arc of capsules.
void add_arc_handle(std::vector<Part>& parts, double r_low, double r_high, double wall, double z_low,
                    double z_high, double reach, double tube_radius, int pieces = 8);

// ---------------------------------------------------------------------------
// Types (object_builders.cpp)

// Sizes of one instance with the type's defaults behind them.
class Sizes {
 public:
  Sizes(const ObjectType& type, const ObjectInstance& inst) : type_(type), inst_(inst) {}
  double operator()(const std::string& name) const {
    if (auto it = inst_.size.find(name); it != inst_.size.end()) return it->second;
    for (const auto& p : type_.params)
      if (p.name == name) return p.default_value;
    throw std::logic_error("object type '" + type_.name + "' has no parameter '" + name + "'");
  }

 private:
  const ObjectType& type_;
  const ObjectInstance& inst_;
};

using PartBuilder = std::vector<Part> (*)(const Sizes&);

struct TypeSpec {
  ObjectType type;
  PartBuilder build;
};

// Every type with its parts builder, in the order object_types() lists them.
std::vector<TypeSpec> type_specs();
// The circular edges of an instance of `type` (scoring only), from the same
// sizes its builder uses.
std::vector<ObjectCircle> circles_of(const std::string& type, const Sizes& s);

// ---------------------------------------------------------------------------
// The instance in a model spec (objects_spec.cpp)

// The body of an instance made of `parts` under `parent`, its mass shared by
// volume; the geoms take the spec's default class "object".
mjsBody* add_body(mjSpec* spec, mjsBody* parent, const ObjectInstance& inst, const std::vector<Part>& parts);
// The assets an instance's geoms refer to (its smooth rings' meshes).
void add_assets(mjSpec* spec, const ObjectInstance& inst, const std::vector<Part>& parts);
// The elastic cup's sprung wall pieces, which parts cannot express (bodies
// on slide joints), added to its base's body.
void add_elastic_cup_wall(mjSpec* spec, mjsBody* base, const ObjectInstance& inst, const Sizes& s, double wall_mass);

}  // namespace oac::sim::object_parts
