#include "sim/workcell.hpp"
#include "sim/model_hand.hpp"
#include "sim/model_tactile.hpp"
#include "sim/world.hpp"  // ModelError, require_id

#include <cmath>
#include <map>
#include <stdexcept>

#include "core/paths.hpp"
#include "core/rng.hpp"

namespace oac::sim {

namespace {

std::array<double, 3> normalized(std::array<double, 3> v) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (n < 1e-12) throw std::invalid_argument("zero-length direction");
  return {v[0] / n, v[1] / n, v[2] / n};
}

std::array<double, 3> cross(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// A geom of the spec's main default class.
mjsGeom* add_geom(mjSpec* spec, mjsBody* body, const std::string& name, mjtGeom type) {
  mjsGeom* geom = mjs_addGeom(body, mjs_getSpecDefault(spec));
  set_name(geom->element, name);
  geom->type = type;
  return geom;
}

mjsBody* add_body(mjsBody* parent, const std::string& name) {
  mjsBody* body = mjs_addBody(parent, nullptr);
  set_name(body->element, name);
  return body;
}

void set_rgba(float target[4], const std::array<float, 4>& rgba) {
  for (int i = 0; i < 4; ++i) target[i] = rgba[i];
}

void add_camera_rig(mjSpec* spec, mjsBody* world, const StereoCameraSpec& cam) {
  const auto& p = cam.position;
  const auto f = normalized({cam.look_at[0] - p[0], cam.look_at[1] - p[1], cam.look_at[2] - p[2]});
  // MuJoCo cameras look along -Z with Y up; keep the image X axis horizontal.
  const auto x = normalized(cross(f, {0, 0, 1}));
  const auto y = cross(x, f);  // image up = (-forward) x right
  const double fovy = as_written(fovy_deg(bumblebee2_hfov_deg(cam.lens), cam.width, cam.height), 10);
  mjsBody* rig = add_body(world, cam.name);
  set3(rig->pos, as_written(p, 10));
  rig->alt.type = mjORIENTATION_XYAXES;
  const auto xw = as_written(x, 10), yw = as_written(y, 10);
  for (int i = 0; i < 3; ++i) rig->alt.xyaxes[i] = xw[i], rig->alt.xyaxes[3 + i] = yw[i];
  mjsGeom* housing = add_geom(spec, rig, cam.name + "_housing", mjGEOM_BOX);
  set3(housing->size, {0.079, 0.024, 0.020});
  set3(housing->pos, {0, 0, 0.03});
  set_rgba(housing->rgba, {0.15f, 0.15f, 0.15f, 1});
  housing->contype = 0;
  housing->conaffinity = 0;
  housing->group = 3;
  for (const auto& [side, sign] : {std::pair<const char*, double>{"_left", -1}, {"_right", 1}}) {
    mjsCamera* camera = mjs_addCamera(rig, mjs_getSpecDefault(spec));
    set_name(camera->element, cam.name + side);
    set3(camera->pos, {as_written(sign * cam.baseline / 2, 10), 0, 0});
    camera->fovy = fovy;
  }
}

void add_lights(mjSpec* spec, mjsBody* world) {
  mjsLight* ceiling = mjs_addLight(world, mjs_getSpecDefault(spec));
  set_name(ceiling->element, "ceiling");
  set3(ceiling->pos, {0.5, 0.2, 2.2});
  set3(ceiling->dir, {-0.1, -0.05, -1});
  ceiling->type = mjLIGHT_SPOT;
  ceiling->castshadow = 1;
  ceiling->diffuse[0] = 0.65f, ceiling->diffuse[1] = 0.65f, ceiling->diffuse[2] = 0.62f;
  ceiling->specular[0] = ceiling->specular[1] = ceiling->specular[2] = 0.2f;
  ceiling->attenuation[0] = 1, ceiling->attenuation[1] = 0, ceiling->attenuation[2] = 0;
  ceiling->cutoff = 70;
  ceiling->exponent = 2;
  mjsLight* fill = mjs_addLight(world, mjs_getSpecDefault(spec));
  set_name(fill->element, "fill");
  set3(fill->pos, {1.6, -0.8, 1.2});
  set3(fill->dir, {-0.6, 0.4, -0.6});
  fill->type = mjLIGHT_DIRECTIONAL;
  fill->castshadow = 0;
  fill->diffuse[0] = fill->diffuse[1] = fill->diffuse[2] = 0.25f;
  fill->specular[0] = fill->specular[1] = fill->specular[2] = 0;
}

void add_floor_and_cell(mjSpec* spec, mjsBody* world, const SceneSpec& scene) {
  const double z = CellLayout::floor_z;
  // The foam layer is soft: a slow, compliant contact that lets objects sink a
  // few millimetres and pushes them back (thesis 7.1). The hard floor is stiff.
  const bool foam = scene.floor == "foam";
  mjsGeom* floor = add_geom(spec, world, "floor", mjGEOM_PLANE);
  set3(floor->pos, {0, 0, z});
  set3(floor->size, {6, 6, 0.1});
  set_string(floor->material, foam ? "foam" : "hard_floor");
  floor->condim = 3;
  set3(floor->friction, {foam ? 1.0 : 0.6, 0.005, 0.0001});
  floor->solref[0] = foam ? 0.02 : 0.003;
  floor->solref[1] = foam ? 0.9 : 1;
  set3(floor->solimp, foam ? std::array<double, 3>{0.7, 0.95, 0.01} : std::array<double, 3>{0.95, 0.99, 0.001});
  floor->group = 0;
  // The robot stands on a pedestal: its base frame is 0.25 m above the floor
  // (an estimate that maps the thesis's robot-frame boxes onto the floor).
  // A body of its own, fixed like the world: MuJoCo 2.2.2 paired the world
  // body with every body and then tested each of their geom pairs, so a
  // pedestal geom in the world body would be tested against every object
  // part in every step; in a body it goes through the sweep-and-prune broad
  // phase with the rest and meets only what comes near it.
  mjsBody* pedestal = add_body(world, "pedestal");
  mjsGeom* column = add_geom(spec, pedestal, "pedestal", mjGEOM_CYLINDER);
  column->size[0] = 0.12;
  column->size[1] = -z / 2;
  set3(column->pos, {0, 0, z / 2});
  set_string(column->material, "pedestal");
  column->group = 1;
  if (scene.storage_box) {
    const double cx = CellLayout::storage_box_center[0], cy = CellLayout::storage_box_center[1];
    const double hx = 0.16, hy = 0.12, hz = 0.06, t = 0.006;
    mjsBody* box = add_body(world, "storage_box");
    set3(box->pos, {cx, cy, z});
    struct Slab {
      const char* name;
      std::array<double, 3> size, pos;
    };
    const Slab slabs[] = {{"storage_box_bottom", {hx, hy, t / 2}, {0, 0, t / 2}},
                          {"storage_box_wall_xp", {t / 2, hy, hz}, {hx, 0, hz}},
                          {"storage_box_wall_xn", {t / 2, hy, hz}, {-hx, 0, hz}},
                          {"storage_box_wall_yp", {hx, t / 2, hz}, {0, hy, hz}},
                          {"storage_box_wall_yn", {hx, t / 2, hz}, {0, -hy, hz}}};
    for (const Slab& slab : slabs) {
      mjsGeom* geom = add_geom(spec, box, slab.name, mjGEOM_BOX);
      set3(geom->size, as_written(slab.size, 10));
      set3(geom->pos, as_written(slab.pos, 10));
      set_string(geom->material, "storage_box");
    }
  }
}

// A rigid payload at the TCP for tracking tests; it does not collide.
void add_tool_payload(mjSpec* spec, mjsBody* gripper, double kg) {
  mjsBody* payload = add_body(gripper, "tool_payload");
  set3(payload->pos, {0, 0, 0.135});
  mjsGeom* geom = add_geom(spec, payload, "tool_payload", mjGEOM_BOX);
  set3(geom->size, {0.02, 0.02, 0.02});
  geom->mass = as_written(kg, 10);
  geom->contype = 0;
  geom->conaffinity = 0;
  set_rgba(geom->rgba, {0.9f, 0.6f, 0.1f, 1});
  geom->group = 2;
}

// The PG70 of mjcf/grippers/pg70.xml with the five-sided tactile fingers
// (model_tactile.hpp) in place of its plain ones: the housing, the TCP, the
// drive, the coupling and the contact exclusions stay the file's, and the
// fingers' bodies and joints come back under the names those refer to.
mjsBody* add_pg70_with_tactile_fingers(mjSpec* spec, mjsBody* mount) {
  mjsBody* tool = mjcf_part("grippers/pg70")(spec, mount);
  mjsBody* pg70 = mjs_findBody(spec, "pg70");
  if (!pg70) throw ModelError("grippers/pg70_tactile: mjcf/grippers/pg70.xml has no body 'pg70'");
  // MuJoCo deletes with a body whatever refers to it or to its joints (the
  // drive, the coupling, the jaw sensors, the exclusions): the plain fingers
  // and their joints are renamed first, so that those keep the names the
  // tactile fingers take.
  for (const char* name : {"pg70_finger_pos", "pg70_finger_neg"}) {
    mjsBody* finger = mjs_findBody(spec, name);
    if (!finger) throw ModelError(std::string("grippers/pg70_tactile: the PG70 has no finger '") + name + "'");
    const std::string gone = std::string(name) + "_plain";
    mjs_setName(finger->element, gone.c_str());
    for (mjsElement* j = mjs_firstChild(finger, mjOBJ_JOINT, 0); j; j = mjs_nextChild(finger, j, 0))
      mjs_setName(j, (gone + "_joint").c_str());
    for (mjsElement* g = mjs_firstChild(finger, mjOBJ_GEOM, 0); g; g = mjs_nextChild(finger, g, 0))
      mjs_setName(g, (gone + "_geom").c_str());
    if (mjs_delete(spec, finger->element) != 0)
      throw ModelError(std::string("grippers/pg70_tactile: cannot take the plain finger '") + name + "' off the PG70");
  }
  add_pg70_tactile_fingers(spec, pg70);
  return tool;
}

// The chain parts built in C++ (model_tactile.hpp, model_hand.hpp) instead of
// MJCF files; every other part is its file pair under mjcf/.
const std::map<std::string, ChainPartBuilder>& cpp_parts() {
  static const std::map<std::string, ChainPartBuilder> parts = {
      {"grippers/pg70_tactile", add_pg70_with_tactile_fingers},
      {"robots/cartesian_mount", [](mjSpec* spec, mjsBody* mount) { return add_cartesian_mount(spec, mount); }},
      {"grippers/tactile_probe", [](mjSpec* spec, mjsBody* mount) { return add_tactile_probe(spec, mount); }},
      {"hands/karlsruhe_hand", [](mjSpec* spec, mjsBody* mount) { return add_karlsruhe_hand(spec, mount); }},
  };
  return parts;
}

}  // namespace

double bumblebee2_hfov_deg(const std::string& lens) {
  if (lens == "65deg") return 65.0;
  if (lens == "43deg") return 43.0;
  throw std::invalid_argument("unknown Bumblebee2 lens '" + lens + "' (65deg or 43deg)");
}

double fovy_deg(double hfov_deg, int width, int height) {
  const double half = hfov_deg * M_PI / 360.0;
  return 2.0 * std::atan(std::tan(half) * height / width) * 180.0 / M_PI;
}

const std::vector<RobotBundle>& robot_bundles() {
  static const std::vector<RobotBundle> bundles = {
      {"rx60_pg70", "Staubli RX60 + Schunk FTACL 50-80 F/T sensor + PowerCube PG70 parallel gripper (the SDU cell)",
       {"robots/rx60", "sensors/ftacl50-80", "grippers/pg70"}},
      {"rx60_pg70_tactile", "the SDU cell with the five-sided tactile fingers on the PG70 (deliverable Fig. 1(a))",
       {"robots/rx60", "sensors/ftacl50-80", "grippers/pg70_tactile"}},
      {"tactile_probe", "one MicroNav element on a rod, carried by an ideal Cartesian mount without the arm ([D] §II, §III-A/B)",
       {"robots/cartesian_mount", "grippers/tactile_probe"}},
      {"rx60_poking_finger", "Staubli RX60 + FTACL 50-80 + a 20 mm cylindrical poking finger ([E], docs/poking.md)",
       {"robots/rx60", "sensors/ftacl50-80", "grippers/poking_finger"}},
      {"cartesian_pg70", "the plain PG70 on an ideal Cartesian mount without the arm (the tactile fingers' baseline)",
       {"robots/cartesian_mount", "grippers/pg70"}},
      {"cartesian_pg70_tactile", "the PG70 with the five-sided tactile fingers on an ideal Cartesian mount without the arm ([D] §III-C/D)",
       {"robots/cartesian_mount", "grippers/pg70_tactile"}},
      {"rx60_karlsruhe_hand", "the RX60 and F/T sensor with the Karlsruhe (ARMAR-III) five-finger hand on the flange ([C] §IV-B, docs/boxes.md)",
       {"robots/rx60", "sensors/ftacl50-80", "hands/karlsruhe_hand"}},
      {"cartesian_karlsruhe_hand", "the Karlsruhe five-finger hand on an ideal Cartesian mount: the free-floating wrist of GraspIt's evaluation ([C] §IV-B)",
       {"robots/cartesian_mount", "hands/karlsruhe_hand"}},
  };
  return bundles;
}

const RobotBundle* find_robot_bundle(const std::string& name) {
  for (const auto& b : robot_bundles())
    if (b.name == name) return &b;
  return nullptr;
}

std::vector<ObjectInstance> randomiser_objects(const RandomiserSpec& r, std::uint64_t model_seed) {
  Rng rng(model_seed, "randomiser_objects");
  std::vector<ObjectInstance> out;
  for (int i = 0; i < r.count; ++i) {
    const std::string& type_name = r.pool[rng.below(r.pool.size())];
    const ObjectType* type = find_object_type(type_name);
    if (!type) throw std::invalid_argument("unknown object type '" + type_name + "' in randomiser pool");
    out.push_back(make_instance(*type, "rand" + std::to_string(i) + "_" + type_name));
  }
  return out;
}

ChainPartBuilder chain_part(const std::string& name) {
  if (const auto it = cpp_parts().find(name); it != cpp_parts().end()) return it->second;
  return mjcf_part(name);
}

mjsBody* add_robot_chain(mjSpec* spec, mjsBody* mount, const RobotBundle& bundle) {
  for (std::size_t i = 0; i < bundle.chain.size(); ++i) {
    if (!mount) throw ModelError("robot bundle '" + bundle.name + "': " + bundle.chain[i - 1] + " has no tool mount for " +
                                 bundle.chain[i]);
    mount = chain_part(bundle.chain[i])(spec, mount);
  }
  return mount;
}

SpecPtr build_spec(const WorkcellSpec& spec) {
  const RobotBundle* bundle = find_robot_bundle(spec.robot);
  if (!bundle) throw std::invalid_argument("unknown robot bundle '" + spec.robot + "'");
  for (const auto& obj : spec.scene.objects)
    if (!find_object_type(obj.type)) throw std::invalid_argument("unknown object type '" + obj.type + "'");
  // The compiler settings, default classes and shared assets.
  SpecPtr model = parse_mjcf_file(mjcf_dir() / "scenes/workcell.xml");
  mjSpec* s = model.get();
  set_string(s->modelname, "oacbench_" + spec.robot);
  set_string(s->comment, " The oacbench workcell of robot bundle " + spec.robot +
                             " as compiled (src/sim/workcell.cpp, docs/models.md). ");
  s->option.timestep = as_written(spec.timestep, 10);
  s->option.cone = mjCONE_ELLIPTIC;
  s->option.impratio = 2;
  // Sparse constraint Jacobians: "auto" picks dense below 60 dofs, and the
  // cell with 6-10 objects has 50-70; a contact touches at most two bodies'
  // dofs, and sparse halves the solver's time here (docs/performance.md).
  s->option.jacobian = mjJAC_SPARSE;
  if (spec.noslip_iterations > 0) s->option.noslip_iterations = spec.noslip_iterations;
  s->option.enableflags |= mjENBL_ENERGY;
  s->nconmax = 300;
  s->njmax = 1200;
  // A fixed extent keeps the depth buffer's near/far planes independent of the scene content.
  s->stat.extent = 2;
  set3(s->stat.center, {0.4, 0, 0});
  s->visual.global.offwidth = spec.camera.width;
  s->visual.global.offheight = spec.camera.height;
  s->visual.map.znear = static_cast<float>(as_written(spec.camera.znear / 2, 10));
  s->visual.map.zfar = static_cast<float>(as_written(spec.camera.zfar / 2, 10));
  s->visual.quality.shadowsize = 2048;
  s->visual.quality.offsamples = 0;
  auto& head = s->visual.headlight;
  for (int i = 0; i < 3; ++i) head.ambient[i] = 0.25f, head.diffuse[i] = 0.35f, head.specular[i] = 0.1f;

  mjsBody* world = mjs_findBody(s, "world");
  add_lights(s, world);
  add_floor_and_cell(s, world, spec.scene);
  // The objects' meshes come before the chain's assets, as they always have
  // (the order of a model's meshes is the order they were added).
  for (const auto& obj : spec.scene.objects) find_object_type(obj.type)->add_assets(s, obj);
  add_robot_chain(s, world, *bundle);
  if (mjsBody* gripper = body_at_frame(s, kPayloadFrame, true); gripper && spec.tool_payload_kg > 0)
    add_tool_payload(s, gripper, spec.tool_payload_kg);
  add_camera_rig(s, world, spec.camera);
  for (const auto& obj : spec.scene.objects) find_object_type(obj.type)->add_body(s, world, obj);
  return model;
}

std::string build_mjcf(const WorkcellSpec& spec) {
  const SpecPtr model = build_spec(spec);
  compile_spec(model.get(), "workcell " + spec.robot);
  relocate_asset_files(model.get(), "");
  return spec_xml(model.get());
}

Workcell make_workcell(const WorkcellSpec& spec, std::uint64_t model_seed) {
  Workcell wc;
  wc.spec = spec;
  wc.objects = spec.scene.objects;
  if (spec.scene.randomiser) {
    auto extra = randomiser_objects(*spec.scene.randomiser, model_seed);
    wc.n_random_objects = static_cast<int>(extra.size());
    // Parked in a row high above the cell until place_random_objects drops them.
    for (std::size_t i = 0; i < extra.size(); ++i)
      extra[i].pose.pos = {0.2 + 0.25 * static_cast<double>(i % 6), -0.6 + 0.25 * static_cast<double>(i / 6), 1.5};
    wc.objects.insert(wc.objects.end(), extra.begin(), extra.end());
  }
  WorkcellSpec full = spec;
  full.scene.objects = wc.objects;
  full.scene.randomiser.reset();
  const SpecPtr model = build_spec(full);
  wc.model = compile_spec(model.get(), "workcell " + spec.robot);
  wc.asset_files = relocate_asset_files(model.get(), kAssetFolder);
  wc.xml = spec_xml(model.get());
  const mjModel* m = wc.model.get();
  for (const auto& obj : wc.objects) {
    const int body = require_id(m, mjOBJ_BODY, "obj_" + obj.name);
    wc.object_body.push_back(body);
    const int jnt = obj.fixed ? -1 : m->body_jntadr[body];
    wc.object_qpos.push_back(jnt >= 0 ? m->jnt_qposadr[jnt] : -1);
    wc.object_dof.push_back(jnt >= 0 ? m->jnt_dofadr[jnt] : -1);
  }
  return wc;
}

}  // namespace oac::sim
