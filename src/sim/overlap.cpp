#include "sim/overlap.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include "sim/model_builder.hpp"
#include "sim/world.hpp"

namespace oac::sim {

ModelPtr object_overlap_model(const std::vector<ObjectInstance>& objects) {
  SpecPtr spec = new_spec("object_overlap");
  spec->compiler.degree = 0;
  spec->compiler.autolimits = 1;
  // Room for every contact of deeply interpenetrating walls (box pairs give
  // up to 8 each); no constraints are formed here.
  spec->nconmax = 10000;
  // Only the "object" class's drawing group: the class of
  // mjcf/scenes/defaults.xml sets contact parameters besides, and collision
  // (contype, conaffinity, margin 0) is MuJoCo's default, so a contact is
  // reported only where two geoms interpenetrate.
  mjsDefault* object_class = mjs_addDefault(spec.get(), "object", mjs_getSpecDefault(spec.get()));
  if (!object_class) throw ModelError("MuJoCo could not add the default class 'object'");
  object_class->geom->group = 2;
  std::vector<ObjectInstance> free = objects;
  // Geoms of two bodies welded to the world are never tested against each
  // other, so a fixed object is made free here: only its pose matters.
  for (ObjectInstance& inst : free) inst.fixed = false;
  add_objects(spec.get(), free);
  return compile_spec(spec.get(), "the objects' overlap model");
}

std::vector<ObjectOverlap> overlapping_objects(const std::vector<ObjectInstance>& objects, double tolerance) {
  if (objects.size() < 2) return {};
  const ModelPtr model = object_overlap_model(objects);
  const mjModel* m = model.get();
  DataPtr d = make_data(m);
  mj_kinematics(m, d.get());
  mj_collision(m, d.get());

  // Each object is one tree under the world (the elastic cup's wall pieces
  // or shell vertices are bodies of their own under its base): its root body names it.
  std::map<int, std::size_t> object_of_root;
  for (std::size_t i = 0; i < objects.size(); ++i)
    object_of_root[require_id(m, mjOBJ_BODY, "obj_" + objects[i].name)] = i;

  std::map<std::pair<std::size_t, std::size_t>, double> deepest;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    const int root1 = m->body_rootid[contact_body(m, con, 0)];
    const int root2 = m->body_rootid[contact_body(m, con, 1)];
    const std::size_t a = object_of_root.at(root1), b = object_of_root.at(root2);
    if (a == b || -con.dist <= tolerance) continue;
    double& depth = deepest[{std::min(a, b), std::max(a, b)}];
    depth = std::max(depth, -con.dist);
  }
  std::vector<ObjectOverlap> out;
  for (const auto& [pair, depth] : deepest) out.push_back({pair.first, pair.second, depth});
  return out;
}

}  // namespace oac::sim
