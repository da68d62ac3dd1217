// The parametric object set: every type, with default and non-default sizes,
// compiles in MuJoCo, has exactly the instance's mass, stays inside its
// bounding sphere, rests upright on the floor, and keeps the thesis's
// properties that experiments rely on (open brims, a block too heavy to lift).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <memory>
#include <set>
#include <string>

#include "core/paths.hpp"
#include "object_golden.hpp"
#include "sim/model_builder.hpp"
#include "sim/objects.hpp"

namespace {

using oac::sim::find_object_type;
using oac::sim::make_instance;
using oac::sim::ObjectInstance;
using oac::sim::object_types;
using oac::sim::ObjectType;
using oac::sim::ModelPtr;
using oac::sim::SpecPtr;

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// The scene's default classes (and, with `assets`, its materials), for the
// objects' class "object" and the fingers' class "pg70_finger".
SpecPtr scene_start(bool assets) {
  return oac::sim::parse_mjcf_file(oac::mjcf_dir() / (assets ? "scenes/workcell.xml" : "scenes/classes.xml"));
}

void add_floor(mjSpec* spec) {
  mjsGeom* floor = mjs_addGeom(mjs_findBody(spec, "world"), nullptr);
  oac::sim::set_name(floor->element, "floor");
  floor->type = mjGEOM_PLANE;
  oac::sim::set3(floor->size, {2, 2, 0.1});
  floor->condim = 3;
  oac::sim::set3(floor->friction, {1.0, 0.005, 0.0001});
}

// One object on a foam-like floor plane at z = 0.
ModelPtr floor_scene(const ObjectInstance& inst) {
  SpecPtr spec = scene_start(false);
  oac::sim::set_string(spec->modelname, "object_test");
  spec->option.timestep = 0.001;
  spec->njmax = 1000;
  spec->nconmax = 250;
  add_floor(spec.get());
  oac::sim::add_objects(spec.get(), {inst});
  return oac::sim::compile_spec(spec.get(), "object " + inst.name);
}

// The objects alone, compiled and saved as MJCF: the text says what the
// model holds, element by element, and is the same for the same model.
std::string saved_objects(const ObjectInstance& inst) {
  SpecPtr spec = scene_start(false);
  oac::sim::add_objects(spec.get(), {inst});
  oac::sim::compile_spec(spec.get(), "object " + inst.name);
  return oac::sim::spec_xml(spec.get());
}

// Size variants: the defaults, every parameter at its minimum, at its maximum,
// and at the middle of its range.
std::vector<std::pair<std::string, ObjectInstance>> variants(const ObjectType& type) {
  std::vector<std::pair<std::string, ObjectInstance>> out;
  ObjectInstance def = make_instance(type, type.name);
  out.emplace_back("default", def);
  ObjectInstance lo = def, hi = def, mid = def;
  for (const auto& p : type.params) {
    lo.size[p.name] = p.min_value;
    hi.size[p.name] = p.max_value;
    mid.size[p.name] = (p.min_value + p.max_value) / 2;
  }
  out.emplace_back("min", lo);
  out.emplace_back("max", hi);
  out.emplace_back("mid", mid);
  return out;
}

int object_body(const mjModel* m, const ObjectInstance& inst) {
  return mj_name2id(m, mjOBJ_BODY, ("obj_" + inst.name).c_str());
}

TEST(Objects, RegistryCoversTheThesisObjects) {
  const auto& types = object_types();
  ASSERT_GE(types.size(), 14u);
  std::set<std::string> names;
  for (const auto& t : types) {
    SCOPED_TRACE(t.name);
    EXPECT_TRUE(names.insert(t.name).second) << "duplicate type name";
    EXPECT_TRUE(std::all_of(t.name.begin(), t.name.end(),
                            [](char c) { return std::islower(static_cast<unsigned char>(c)) || c == '_'; }));
    EXPECT_FALSE(t.source.empty());
    EXPECT_FALSE(t.description.empty());
    EXPECT_GT(t.default_mass, 0);
    EXPECT_GT(t.default_friction, 0);
    EXPECT_FALSE(t.params.empty());
    for (const auto& p : t.params) {
      EXPECT_LE(p.min_value, p.default_value) << p.name;
      EXPECT_LE(p.default_value, p.max_value) << p.name;
      EXPECT_GT(p.min_value, 0) << p.name;
      EXPECT_FALSE(p.doc.empty()) << p.name;
    }
    EXPECT_TRUE(t.add_body);
    EXPECT_TRUE(t.add_assets);
    EXPECT_TRUE(t.bounding_radius);
  }
  // Each of the fourteen objects of thesis Fig. 7.1 is modelled by exactly one type.
  for (int k = 1; k <= 14; ++k) {
    const std::string tag = "object " + std::to_string(k) + " ";
    const auto n = std::count_if(types.begin(), types.end(),
                                 [&](const ObjectType& t) { return t.source.find(tag) != std::string::npos; });
    EXPECT_EQ(n, 1) << tag;
  }
  for (const char* required : {"mug", "cup", "plate", "bowl", "glass", "knife", "spoon", "box", "bottle", "can",
                               "heavy_block", "thin_plate"})
    EXPECT_NE(find_object_type(required), nullptr) << required;
}

TEST(Objects, FindAndMakeInstance) {
  EXPECT_EQ(find_object_type("no_such_object"), nullptr);
  EXPECT_EQ(find_object_type(""), nullptr);
  for (const auto& t : object_types()) {
    SCOPED_TRACE(t.name);
    const ObjectType* found = find_object_type(t.name);
    ASSERT_NE(found, nullptr);
    EXPECT_EQ(found->name, t.name);
    const ObjectInstance inst = make_instance(t, "thing");
    EXPECT_EQ(inst.name, "thing");
    EXPECT_EQ(inst.type, t.name);
    EXPECT_EQ(inst.size.size(), t.params.size());
    for (const auto& p : t.params) {
      ASSERT_TRUE(inst.size.count(p.name)) << p.name;
      EXPECT_EQ(inst.size.at(p.name), p.default_value) << p.name;
    }
    EXPECT_EQ(inst.mass, t.default_mass);
    EXPECT_EQ(inst.friction, t.default_friction);
    EXPECT_EQ(inst.rgba, t.default_rgba);
  }
}

TEST(Objects, OutputIsDeterministicAndDistinct) {
  std::set<std::string> bodies;
  for (const auto& t : object_types()) {
    SCOPED_TRACE(t.name);
    ObjectInstance inst = make_instance(t, "same");
    const std::string text = saved_objects(inst);
    EXPECT_EQ(text, saved_objects(inst));
    EXPECT_EQ(text, saved_objects(make_instance(t, "same")));
    EXPECT_TRUE(bodies.insert(text).second) << "two types give the same body";
    const ModelPtr m = floor_scene(inst);
    const int b = mj_name2id(m.get(), mjOBJ_BODY, "obj_same");
    ASSERT_GE(b, 0);
    const int joint = mj_name2id(m.get(), mjOBJ_JOINT, "obj_same_joint");
    ASSERT_GE(joint, 0);
    EXPECT_EQ(m->jnt_type[joint], mjJNT_FREE);
    EXPECT_EQ(m->jnt_bodyid[joint], b);
    // Collision geometry is MuJoCo primitives only; a mesh is a drawn-only
    // ring, and the body weighs what the instance does without it.
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_type[g] != mjGEOM_MESH) continue;
      EXPECT_EQ(m->geom_contype[g], 0) << mj_id2name(m.get(), mjOBJ_GEOM, g);
      EXPECT_EQ(m->geom_conaffinity[g], 0) << mj_id2name(m.get(), mjOBJ_GEOM, g);
    }
    EXPECT_NEAR(m->body_subtreemass[b], inst.mass, 1e-9);
    // A changed size changes the model.
    ObjectInstance bigger = inst;
    const auto& p = t.params.front();
    bigger.size[p.name] = p.max_value;
    if (p.max_value != p.default_value) {
      EXPECT_NE(saved_objects(bigger), text);
    }
    // Fixed objects have no joint.
    inst.fixed = true;
    const ModelPtr fixed = floor_scene(inst);
    EXPECT_EQ(mj_name2id(fixed.get(), mjOBJ_JOINT, "obj_same_joint"), -1);
    EXPECT_EQ(fixed->body_jntnum[mj_name2id(fixed.get(), mjOBJ_BODY, "obj_same")], 0);
  }
}

TEST(Objects, MissingSizesFallBackToDefaults) {
  for (const auto& t : object_types()) {
    ObjectInstance inst = make_instance(t, "x");
    const std::string full = saved_objects(inst);
    inst.size.clear();
    EXPECT_EQ(saved_objects(inst), full) << t.name;
  }
}

// Every type's model, alone, is the one its MJCF text compiled to before the
// objects became specs, to the bit (tests/data/objects/README.md): one
// object of each type and eight randomised ones.
TEST(Objects, ModelsAreTheGoldenOnes) {
  const auto golden = oac::test::golden_blocks();
  const auto objects = oac::test::golden_objects();
  ASSERT_EQ(golden.size(), objects.size()) << oac::test::kObjectGoldenFile;
  SpecPtr spec = scene_start(false);
  oac::sim::add_objects(spec.get(), objects);
  const ModelPtr m = oac::sim::compile_spec(spec.get(), "the golden objects");
  for (const auto& inst : objects) {
    ASSERT_TRUE(golden.count(inst.name)) << inst.name;
    EXPECT_EQ(oac::test::object_block(m.get(), inst.name), golden.at(inst.name));
  }
}

TEST(Objects, PoseFrictionAndColourReachTheGeoms) {
  const ObjectType* mug = find_object_type("mug");
  ASSERT_NE(mug, nullptr);
  ObjectInstance inst = make_instance(*mug, "m");
  inst.pose.pos = {0.4, -0.1, 0.02};
  inst.pose.quat = {0.7071067811865476, 0, 0, 0.7071067811865476};
  inst.friction = 0.37;
  inst.rgba = {0.1, 0.2, 0.3, 1};
  const ModelPtr m = floor_scene(inst);
  const int b = object_body(m.get(), inst);
  ASSERT_GE(b, 0);
  EXPECT_NEAR(m->body_pos[3 * b + 0], 0.4, 1e-9);
  EXPECT_NEAR(m->body_pos[3 * b + 1], -0.1, 1e-9);
  EXPECT_NEAR(m->body_quat[4 * b + 3], 0.7071067811865476, 1e-9);
  int geoms = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != b) continue;
    ++geoms;
    EXPECT_NEAR(m->geom_rgba[4 * g + 2], 0.3f, 1e-6);
    if (m->geom_type[g] == mjGEOM_MESH) {  // the drawn ring: no contacts
      EXPECT_EQ(m->geom_group[g], 2);
      continue;
    }
    EXPECT_NEAR(m->geom_friction[3 * g + 0], 0.37, 1e-9);
    EXPECT_NEAR(m->geom_friction[3 * g + 1], 0.01, 1e-9);
    EXPECT_NEAR(m->geom_friction[3 * g + 2], 0.0005, 1e-9);
    EXPECT_EQ(m->geom_condim[g], 4);  // from class "object"
    // Drawn (2), or a wall segment that collides but is not drawn (3).
    EXPECT_EQ(m->geom_group[g], m->geom_type[g] == mjGEOM_BOX ? 3 : 2);
    const std::string name = mj_id2name(m.get(), mjOBJ_GEOM, g);
    EXPECT_EQ(name.rfind("obj_m_", 0), 0u) << name;
  }
  EXPECT_GT(geoms, 20);  // a ring wall, not one cylinder
}

// The core property test: compile, mass, bounding sphere, drop and rest.
TEST(Objects, EveryTypeCompilesWeighsRightAndRestsUpright) {
  for (const auto& t : object_types()) {
    for (auto [label, inst] : variants(t)) {
      SCOPED_TRACE(t.name + " / " + label);
      inst.pose.pos = {0, 0, 0.01};  // dropped from 1 cm
      const ModelPtr m = floor_scene(inst);
      const int b = object_body(m.get(), inst);
      ASSERT_GE(b, 0);
      // The whole object (the elastic cup's wall pieces are child bodies).
      EXPECT_NEAR(m->body_subtreemass[b], inst.mass, 1e-9);

      const double radius = t.bounding_radius(inst);
      for (int g = 0; g < m->ngeom; ++g) {
        if (m->geom_bodyid[g] != b) continue;
        // The bounding radius spaces drops, so it bounds what collides; a
        // drawn-only ring lies on its wall's segments (RoundWallsAreDrawn...).
        if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;
        const mjtNum* p = m->geom_pos + 3 * g;
        const double reach = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) + m->geom_rbound[g];
        EXPECT_LE(reach, radius + 1e-9) << mj_id2name(m.get(), mjOBJ_GEOM, g);
      }

      DataPtr d(mj_makeData(m.get()));
      const int dof = m->jnt_dofadr[m->body_jntadr[b]];
      double deepest = 0;
      while (d->time < 2.0) {
        mj_step(m.get(), d.get());
        for (int c = 0; c < d->ncon; ++c) deepest = std::min(deepest, static_cast<double>(d->contact[c].dist));
      }
      const mjtNum* v = d->qvel + dof;
      const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      EXPECT_LT(speed, 1e-3) << "still moving";
      EXPECT_GT(deepest, -0.005) << "sank into the floor";
      // Upright: the body Z axis still points up (xmat's third column).
      const mjtNum* R = d->xmat + 9 * b;
      EXPECT_GT(R[8], std::cos(5 * M_PI / 180)) << "fell over";
      // The body origin is the bottom of the resting footprint.
      EXPECT_NEAR(d->xpos[3 * b + 2], 0.0, 0.002);
      EXPECT_NEAR(d->xpos[3 * b + 0], 0.0, 0.005) << "slid or rolled away";
      EXPECT_NEAR(d->xpos[3 * b + 1], 0.0, 0.005) << "slid or rolled away";
    }
  }
}

// Vessels are open: a ray straight down the axis meets the bottom (or the
// recessed lid of the can), not a cover at the brim; a ray down the wall meets
// the brim at the stated height.
TEST(Objects, VesselsAreOpenWithABrimAtTheirHeight) {
  struct Vessel {
    const char* type;
    const char* floor_param;  // thickness of what the axis ray meets
  };
  for (const Vessel& v : {Vessel{"mug", "bottom"}, Vessel{"cup", "bottom"}, Vessel{"bowl", "bottom"},
                          Vessel{"large_bowl", "bottom"}, Vessel{"glass", "bottom"}, Vessel{"tin", "bottom"},
                          Vessel{"vase", "bottom"}, Vessel{"pan", "bottom"}, Vessel{"plate", "thickness"}}) {
    SCOPED_TRACE(v.type);
    const ObjectType* t = find_object_type(v.type);
    ASSERT_NE(t, nullptr);
    const ObjectInstance inst = make_instance(*t, "v");
    const ModelPtr m = floor_scene(inst);
    DataPtr d(mj_makeData(m.get()));
    mj_forward(m.get(), d.get());
    const mjtByte object_group[mjNGROUP] = {0, 0, 1, 0, 0, 0};  // class "object" is group 2
    int geom = -1;
    const mjtNum top[3] = {0, 0, 1}, down[3] = {0, 0, -1};
    const double hit = mj_ray(m.get(), d.get(), top, down, object_group, 1, -1, &geom, nullptr);
    ASSERT_GE(geom, 0);
    EXPECT_NEAR(1 - hit, inst.size.at(v.floor_param), 1e-6);

    // Down through the middle of the wall, just off a segment's centre line.
    const double wall = inst.size.count("wall") ? inst.size.at("wall") : inst.size.at("thickness");
    const double brim_r = inst.size.at("radius") - wall / 2;
    const mjtNum at_wall[3] = {brim_r, 0.001, 1};
    const double wall_hit = mj_ray(m.get(), d.get(), at_wall, down, object_group, 1, -1, &geom, nullptr);
    ASSERT_GE(geom, 0);
    EXPECT_NEAR(1 - wall_hit, inst.size.at("height"), 0.002);
  }
  // The can is closed, its lid below the rim.
  const ObjectType* can = find_object_type("can");
  const ObjectInstance inst = make_instance(*can, "c");
  const ModelPtr m = floor_scene(inst);
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const mjtByte object_group[mjNGROUP] = {0, 0, 1, 0, 0, 0};
  int geom = -1;
  const mjtNum top[3] = {0, 0, 1}, down[3] = {0, 0, -1};
  const double hit = mj_ray(m.get(), d.get(), top, down, object_group, 1, -1, &geom, nullptr);
  EXPECT_NEAR(1 - hit, inst.size.at("height") - inst.size.at("rim_depth"), 1e-6);
}

// A PG70-like pinch: two fingers of class pg70_finger (friction 1.0), each
// pressed with 200 N, then lifted 5 cm. Returns how far the object rose.
// Under these options the Coulomb limit is reproduced: 38 kg is lifted, 45 kg
// is not (2 x 1.0 x 200 N = 400 N = 40.8 kg).
double pinch_and_lift(const ObjectInstance& inst) {
  using oac::sim::set3;
  using oac::sim::set_name;
  using oac::sim::set_string;
  const double half_width = inst.size.at("width") / 2;
  const double finger_z = 0.032;  // finger centre: 2 mm clear of the floor
  SpecPtr spec = scene_start(true);
  // Elliptic cones with impratio 10 make friction nearly Coulomb (MuJoCo's
  // default soft friction lets even 20 kg creep out of this grip), so this is
  // the grip-friendliest setting the workcell could use.
  spec->option.timestep = 0.001;
  spec->option.cone = mjCONE_ELLIPTIC;
  spec->option.impratio = 10;
  spec->njmax = 1000;
  spec->nconmax = 250;
  add_floor(spec.get());
  oac::sim::add_objects(spec.get(), {inst});
  mjsBody* lifter = mjs_addBody(mjs_findBody(spec.get(), "world"), nullptr);
  set_name(lifter->element, "lifter");
  auto slide = [](mjsBody* body, const std::string& name, const std::array<double, 3>& axis, double damping) {
    mjsJoint* joint = mjs_addJoint(body, nullptr);
    set_name(joint->element, name);
    joint->type = mjJNT_SLIDE;
    set3(joint->axis, axis);
    joint->damping[0] = damping;
  };
  slide(lifter, "lift", {0, 0, 1}, 700);
  mjsGeom* frame = mjs_addGeom(lifter, nullptr);
  frame->type = mjGEOM_BOX;
  set3(frame->size, {0.02, 0.05, 0.01});
  set3(frame->pos, {0, 0, 0.2});
  frame->mass = 1;
  frame->contype = frame->conaffinity = 0;
  const mjsDefault* finger_class = oac::sim::require_default(spec.get(), "pg70_finger");
  const double gap = 0.003;
  auto finger = [&](const std::string& name, double y, double axis) {
    mjsBody* body = mjs_addBody(lifter, nullptr);
    set_name(body->element, name);
    set3(body->pos, {0, y, finger_z});
    slide(body, name, {0, axis, 0}, 20);
    mjsGeom* pad = mjs_addGeom(body, finger_class);
    set3(pad->size, {0.015, 0.010, 0.030});
    pad->mass = 0.05;
  };
  finger("finger_neg", -(half_width + 0.010 + gap), 1);
  finger("finger_pos", half_width + 0.010 + gap, -1);
  auto actuator = [&](const std::string& name, const std::string& joint) {
    mjsActuator* a = mjs_addActuator(spec.get(), nullptr);
    set_name(a->element, name);
    a->trntype = mjTRN_JOINT;
    set_string(a->target, joint);
    return a;
  };
  mjs_setToPosition(actuator("lift", "lift"), 100000, nullptr, nullptr, nullptr, 0);
  mjs_setToMotor(actuator("grip_neg", "finger_neg"));
  mjs_setToMotor(actuator("grip_pos", "finger_pos"));
  const ModelPtr m = oac::sim::compile_spec(spec.get(), "pinch");
  DataPtr d(mj_makeData(m.get()));
  const int b = object_body(m.get(), inst);
  mj_forward(m.get(), d.get());
  const double z0 = d->xpos[3 * b + 2];
  d->ctrl[1] = d->ctrl[2] = 200;  // the PG70's grip force, per jaw
  while (d->time < 2.0) {
    d->ctrl[0] = 0.05 * std::clamp((d->time - 0.5) / 1.0, 0.0, 1.0);
    mj_step(m.get(), d.get());
  }
  return d->xpos[3 * b + 2] - z0;
}

TEST(Objects, HeavyBlockSlipsOutOfA200NGripWhileABoxIsLifted) {
  const ObjectType* heavy = find_object_type("heavy_block");
  const ObjectType* box = find_object_type("box");
  ASSERT_NE(heavy, nullptr);
  ASSERT_NE(box, nullptr);
  // The design margin: two 200 N contacts at the fingers' friction 1.0 (MuJoCo
  // takes the larger of the two geoms' coefficients) hold 400 N.
  EXPECT_GT(heavy->default_mass * 9.81, 1.4 * 2 * 1.0 * 200);
  EXPECT_LT(pinch_and_lift(make_instance(*heavy, "heavy")), 0.01);
  EXPECT_GT(pinch_and_lift(make_instance(*box, "box")), 0.04);
}

}  // namespace

// Round walls collide as box segments but are drawn as smooth rings (a
// mesh without collisions or mass): the cameras see a round brim.
TEST(Objects, RoundWallsAreDrawnSmoothAndCollideAsBoxes) {
  for (const char* name : {"mug", "cup", "bowl", "plate", "can", "bottle"}) {
    SCOPED_TRACE(name);
    const ObjectType* t = find_object_type(name);
    const ObjectInstance inst = make_instance(*t, "v");
    const ModelPtr m = floor_scene(inst);
    int meshes = 0, drawn_boxes = 0, hidden_boxes = 0;
    double mesh_mass = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_type[g] == mjGEOM_MESH) {
        ++meshes;
        EXPECT_EQ(m->geom_contype[g], 0);
        EXPECT_EQ(m->geom_conaffinity[g], 0);
        EXPECT_EQ(m->geom_group[g], 2);
      } else if (m->geom_type[g] == mjGEOM_BOX) {
        (m->geom_group[g] == 2 ? drawn_boxes : hidden_boxes) += 1;
      }
    }
    (void)mesh_mass;
    EXPECT_GE(meshes, 1);
    EXPECT_GE(hidden_boxes, 8);  // the segments
    if (std::string(name) != "can" && std::string(name) != "bottle") {
      EXPECT_EQ(drawn_boxes, 0);
    }
  }
  // Seen from above at a segment's corner, just outside the radius: the
  // drawn ring is round (no hit), the colliding polygon's corner is there.
  const ObjectType* mug = find_object_type("mug");
  const ObjectInstance inst = make_instance(*mug, "m");
  const ModelPtr m = floor_scene(inst);
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const double r = inst.size.at("radius");
  // A corner of the 14-gon lies half a segment (pi/14) from a face centre.
  const double a = M_PI / 14, rr = r * 1.01;
  const mjtNum from[3] = {rr * std::cos(a), rr * std::sin(a), 1}, down[3] = {0, 0, -1};
  const mjtByte drawn[mjNGROUP] = {0, 0, 1, 0, 0, 0}, colliding[mjNGROUP] = {0, 0, 0, 1, 0, 0};
  int geom = -1;
  // flg_static 0: the floor is static (and mj_ray tests static geoms whatever their group).
  const double drawn_hit = mj_ray(m.get(), d.get(), from, down, drawn, 0, -1, &geom, nullptr);
  EXPECT_LT(drawn_hit, 0) << (geom >= 0 ? mj_id2name(m.get(), mjOBJ_GEOM, geom) : "");
  EXPECT_GT(mj_ray(m.get(), d.get(), from, down, colliding, 0, -1, &geom, nullptr), 0);
  EXPECT_EQ(m->geom_type[geom], mjGEOM_BOX);
}

// The true circles (scoring only) lie on the geometry: the brim's outer edge
// where a ray down the outer face meets the top of the wall.
TEST(Objects, BrimCirclesLieOnTheWallsTop) {
  for (const char* name : {"mug", "cup", "bowl", "large_bowl", "glass", "tin", "vase", "pan", "can", "plate"}) {
    SCOPED_TRACE(name);
    const ObjectType* t = find_object_type(name);
    const ObjectInstance inst = make_instance(*t, "v");
    const auto circles = t->circles(inst);
    const auto brim = std::find_if(circles.begin(), circles.end(), [](const oac::sim::ObjectCircle& c) { return c.brim; });
    ASSERT_NE(brim, circles.end());
    EXPECT_DOUBLE_EQ(brim->outer_radius, inst.size.at("radius"));
    EXPECT_GT(brim->inner_radius, 0.5 * brim->outer_radius);
    EXPECT_LT(brim->inner_radius, brim->outer_radius);
    const ModelPtr m = floor_scene(inst);
    DataPtr d(mj_makeData(m.get()));
    mj_forward(m.get(), d.get());
    const mjtByte drawn[mjNGROUP] = {0, 0, 1, 0, 0, 0};
    const double mid = (brim->outer_radius + brim->inner_radius) / 2;
    const mjtNum from[3] = {mid, 0, 1}, down[3] = {0, 0, -1};
    int geom = -1;
    const double hit = mj_ray(m.get(), d.get(), from, down, drawn, 1, -1, &geom, nullptr);
    ASSERT_GE(hit, 0);
    EXPECT_NEAR(1 - hit, brim->centre[2], 0.002);
  }
  EXPECT_TRUE(find_object_type("box")->circles(make_instance(*find_object_type("box"), "b")).empty());
}

// The open laptop: the lid leans back by its opening about the base's back
// edge, so its top edge stands depth x sin(angle) above the hinge and lies
// depth x cos(angle) behind the base (for angles over 90 deg); the base is
// the footprint. A lid turned the wrong way, or about the wrong axis, moves
// both numbers by centimetres.
TEST(Objects, LaptopLidStandsOpenAtItsAngleBehindTheBase) {
  const ObjectType* type = find_object_type("laptop");
  ASSERT_NE(type, nullptr);
  for (const double angle_deg : {90.0, 105.0, 130.0}) {
    SCOPED_TRACE(angle_deg);
    ObjectInstance inst = make_instance(*type, "laptop");
    inst.size["lid_angle_deg"] = angle_deg;
    inst.fixed = true;
    const ModelPtr m = floor_scene(inst);
    DataPtr d(mj_makeData(m.get()));
    mj_forward(m.get(), d.get());
    const auto geom_extent = [&](const std::string& name, int axis, double sign) {
      const int g = mj_name2id(m.get(), mjOBJ_GEOM, name.c_str());
      EXPECT_GE(g, 0) << name;
      if (g < 0) return 0.0;
      double reach = 0;
      for (int j = 0; j < 3; ++j) reach += std::abs(d->geom_xmat[9 * g + 3 * axis + j]) * m->geom_size[3 * g + j];
      return d->geom_xpos[3 * g + axis] + sign * reach;
    };
    const double depth = inst.size["depth"], base_t = inst.size["base_thickness"], lid_t = inst.size["lid_thickness"];
    const double a = angle_deg * M_PI / 180;
    const double hinge_z = std::max(base_t - lid_t / 2, base_t / 2 - std::cos(a) * lid_t);
    EXPECT_NEAR(geom_extent("obj_laptop_lid", 2, +1), hinge_z + depth * std::sin(a) + std::max(0.0, std::cos(a)) * lid_t, 1e-6);
    EXPECT_NEAR(geom_extent("obj_laptop_lid", 1, -1), -depth / 2 + std::min(0.0, depth * std::cos(a)), 1e-6);
    EXPECT_GE(geom_extent("obj_laptop_lid", 2, -1), base_t / 2 - 1e-9);  // the lid's foot stays above the floor
    EXPECT_NEAR(geom_extent("obj_laptop_base", 2, +1), base_t, 1e-9);
    EXPECT_NEAR(geom_extent("obj_laptop_base", 1, +1), depth / 2, 1e-9);
  }
}
