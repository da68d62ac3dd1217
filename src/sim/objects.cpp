// The parametric object set. Every type is a list of MuJoCo primitive geoms
// ("parts") computed from the instance's sizes; the body in a model spec and
// the bounding radius are both derived from that one list, so they cannot
// disagree.
//
// This file is the registry: it binds each type's builder
// (object_builders.cpp) to its body in a spec (objects_spec.cpp) and bounding
// radius (objects_geometry.cpp) behind ObjectType's function objects.
// objects_parts.hpp says how the files divide the set.
#include "sim/objects.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/model_flex_cup.hpp"
#include "sim/objects_parts.hpp"

namespace oac::sim {
namespace {

using namespace object_parts;

// The elastic cup's shell from the instance's sizes (wall_model 2).
FlexCupWall flex_cup_wall(const ObjectInstance& inst, const Sizes& s) {
  FlexCupWall w;
  w.radius_top = s("radius");
  w.radius_bottom = s("base_radius");
  w.height = s("height");
  w.rings = static_cast<int>(std::lround(s("rings")));
  w.segments = static_cast<int>(std::lround(s("segments")));
  w.young = s("shell_young");
  w.poisson = s("shell_poisson");
  w.thickness = s("shell_thickness");
  w.density = s("shell_density");
  w.friction = inst.friction;
  for (int k = 0; k < 4; ++k) w.rgba[k] = static_cast<float>(inst.rgba[k]);
  return w;
}

const std::vector<TypeSpec>& registry() {
  static const std::vector<TypeSpec> specs = [] {
    std::vector<TypeSpec> s = type_specs();
    // The function objects look their builder up by index in the finished
    // vector, so they stay valid whatever the vector does while it is built.
    for (size_t i = 0; i < s.size(); ++i) {
      s[i].type.add_body = [i](mjSpec* model, mjsBody* parent, const ObjectInstance& inst) {
        const TypeSpec& spec = registry()[i];
        if (spec.type.name == "elastic_cup" && Sizes(spec.type, inst)("wall_model") >= 1.5) {
          // The flex shell (model_flex_cup.hpp), with the integrator it needs.
          // The instance's mass is the whole cup's: the shell weighs what its
          // material does, up to 90 % of it, and the base the rest.
          FlexCupWall wall = flex_cup_wall(inst, Sizes(spec.type, inst));
          wall.mass = std::min(flex_cup_wall_mass(wall), 0.9 * inst.mass);
          ObjectInstance base = inst;
          base.mass = inst.mass - flex_cup_wall_mass(wall);
          mjsBody* body = object_parts::add_body(model, parent, base, spec.build(Sizes(spec.type, inst)));
          add_flex_cup_wall(model, body, "obj_" + inst.name, wall);
          set_flex_cup_options(model->option);
          return body;
        }
        if (spec.type.name == "elastic_cup") {
          // The base takes 40 % of the mass, the wall pieces the rest.
          ObjectInstance base = inst;
          base.mass = 0.4 * inst.mass;
          mjsBody* body = object_parts::add_body(model, parent, base, spec.build(Sizes(spec.type, inst)));
          add_elastic_cup_wall(model, body, inst, Sizes(spec.type, inst), 0.6 * inst.mass);
          return body;
        }
        return object_parts::add_body(model, parent, inst, spec.build(Sizes(spec.type, inst)));
      };
      s[i].type.add_assets = [i](mjSpec* model, const ObjectInstance& inst) {
        const TypeSpec& spec = registry()[i];
        object_parts::add_assets(model, inst, spec.build(Sizes(spec.type, inst)));
      };
      s[i].type.circles = [i](const ObjectInstance& inst) {
        const TypeSpec& spec = registry()[i];
        return circles_of(spec.type.name, Sizes(spec.type, inst));
      };
      s[i].type.bounding_radius = [i](const ObjectInstance& inst) {
        const TypeSpec& spec = registry()[i];
        if (spec.type.name == "elastic_cup") {
          const Sizes sz(spec.type, inst);
          return std::hypot(std::max(sz("radius"), sz("base_radius")), sz("height"));
        }
        return parts_bounding_radius(spec.build(Sizes(spec.type, inst)));
      };
    }
    return s;
  }();
  return specs;
}

}  // namespace

const std::vector<ObjectType>& object_types() {
  static const std::vector<ObjectType> types = [] {
    std::vector<ObjectType> t;
    for (const auto& spec : registry()) t.push_back(spec.type);
    return t;
  }();
  return types;
}

const ObjectType* find_object_type(std::string_view name) {
  for (const auto& t : object_types())
    if (t.name == name) return &t;
  return nullptr;
}

ObjectInstance make_instance(const ObjectType& type, std::string name) {
  ObjectInstance inst;
  inst.name = std::move(name);
  inst.type = type.name;
  for (const auto& p : type.params) inst.size[p.name] = p.default_value;
  inst.mass = type.default_mass;
  inst.friction = type.default_friction;
  inst.rgba = type.default_rgba;
  return inst;
}

void add_objects(mjSpec* spec, const std::vector<ObjectInstance>& objects) {
  std::vector<const ObjectType*> types;
  for (const auto& inst : objects) {
    const ObjectType* type = find_object_type(inst.type);
    if (!type) throw std::invalid_argument("unknown object type '" + inst.type + "'");
    types.push_back(type);
  }
  for (std::size_t i = 0; i < objects.size(); ++i) types[i]->add_assets(spec, objects[i]);
  mjsBody* world = mjs_findBody(spec, "world");
  for (std::size_t i = 0; i < objects.size(); ++i) types[i]->add_body(spec, world, objects[i]);
}

}  // namespace oac::sim
