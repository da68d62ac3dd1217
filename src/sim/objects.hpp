#pragma once
// The parametric object set (office and toy-kitchen objects modelled on the
// thesis's evaluation set, Fig. 7.1). Each type builds one instance into a
// model spec (mjSpec, sim/model_builder.hpp); a mug of another radius is a
// parameter, not a new file.
#include <mujoco/mujoco.h>

#include <array>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace oac::sim {

struct Pose {
  std::array<double, 3> pos{0, 0, 0};
  std::array<double, 4> quat{1, 0, 0, 0};  // w x y z, MuJoCo's order
};

struct ObjectParam {
  std::string name;       // e.g. "radius"
  double default_value;   // SI units (m)
  double min_value;       // inclusive bounds checked by the scenario validator
  double max_value;
  std::string doc;
};

// One object in a scene, with every parameter resolved.
struct ObjectInstance {
  std::string name;                         // unique in the scene; MJCF body "obj_<name>"
  std::string type;                         // an ObjectType name
  std::map<std::string, double> size;       // every ObjectParam of the type
  std::array<double, 4> rgba{0.8, 0.2, 0.2, 1};
  double mass = 0;                          // kg, > 0
  double friction = 0.8;                    // sliding friction coefficient
  Pose pose;                                // of the body frame, in the robot base frame
  bool fixed = false;                       // welded to the world (no free joint)
};

// A circular edge of an object, in its body frame, for scoring circle
// detection ([B]); never an input to a strategy. Open vessels' brims are what
// the brim grasp is for; the other circles (a foot on the floor, a can's
// recessed lid, a bottle's cap or shoulder) are real circles in the images a
// detector may also find, so finding one is not a false circle.
struct ObjectCircle {
  std::string name;                          // "brim", "foot", "lid", "cap", "shoulder"
  std::array<double, 3> centre{0, 0, 0};     // m, body frame
  std::array<double, 3> normal{0, 0, 1};     // unit, body frame
  // The edge as seen: a rim has the wall's outer and inner face (both
  // radii); a flat disc's edge has one (inner = outer).
  double outer_radius = 0, inner_radius = 0;
  bool brim = false;
};

struct ObjectType {
  std::string name;
  std::string description;
  std::string source;                       // e.g. "thesis Fig. 7.1, object 1"
  std::vector<ObjectParam> params;
  double default_mass;                      // kg
  double default_friction;
  std::array<double, 4> default_rgba;
  // The body of one instance, built in a model spec under `parent` (the world
  // body for a scene object): geoms in the spec's class "object", a free
  // joint unless fixed. The body's total mass equals inst.mass. The body
  // frame origin is at the bottom centre of the object's resting footprint,
  // Z up when upright. add_assets adds the assets it refers to (meshes),
  // which must be in the spec before the body is compiled.
  std::function<mjsBody*(mjSpec*, mjsBody* parent, const ObjectInstance&)> add_body;
  std::function<void(mjSpec*, const ObjectInstance&)> add_assets;
  // Radius of a bounding sphere about the body origin (m), for spacing drops.
  std::function<double(const ObjectInstance&)> bounding_radius;
  // Its circular edges (empty for a type without any).
  std::function<std::vector<ObjectCircle>(const ObjectInstance&)> circles;
};

const std::vector<ObjectType>& object_types();
const ObjectType* find_object_type(std::string_view name);

// Fills defaults for missing size parameters, mass, friction and colour.
ObjectInstance make_instance(const ObjectType& type, std::string name);

// Adds `objects` to `spec`: the assets of all of them, then their bodies
// under the world body. The spec must have the default class "object"
// (mjcf/scenes/defaults.xml has it). Throws std::invalid_argument for an
// unknown type.
void add_objects(mjSpec* spec, const std::vector<ObjectInstance>& objects);

}  // namespace oac::sim
