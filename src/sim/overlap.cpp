#include "sim/overlap.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include "sim/world.hpp"

namespace oac::sim {

std::vector<ObjectOverlap> overlapping_objects(const std::vector<ObjectInstance>& objects, double tolerance) {
  if (objects.size() < 2) return {};
  std::string bodies, assets;
  for (ObjectInstance inst : objects) {
    const ObjectType* type = find_object_type(inst.type);
    if (!type) throw std::invalid_argument("unknown object type '" + inst.type + "'");
    // Geoms of two bodies welded to the world are never tested against each
    // other, so a fixed object is made free here: only its pose matters.
    inst.fixed = false;
    bodies += type->mjcf(inst);
    assets += type->assets(inst);
  }
  // The "object" class of mjcf/scenes/defaults.xml sets contact parameters
  // only; collision (contype, conaffinity, margin 0) is MuJoCo's default, so
  // a contact is reported only where two geoms interpenetrate.
  std::string xml = "<mujoco model=\"object_overlap\">\n"
                    "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
                    // Room for every contact of deeply interpenetrating walls (box
                    // pairs give up to 8 each); no constraints are formed here.
                    "  <size nconmax=\"10000\"/>\n"
                    "  <default><default class=\"object\"><geom group=\"2\"/></default></default>\n";
  if (!assets.empty()) xml += "  <asset>\n" + assets + "  </asset>\n";
  xml += "  <worldbody>\n" + bodies + "  </worldbody>\n</mujoco>\n";
  const ModelPtr model = compile_mjcf(xml);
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
