// The elastic cup's flex shell (model_flex_cup.hpp) is elastic and stiffer
// near its base, as [D] §III-D found its plastic cup ("more rigid close to the
// cup bottom"): a pinch by two opposite forces moves the wall, the wall comes
// back when they let go, and the same pinch moves a low ring less than the
// rim. The stiffness comes from the shell's material and its fixed lowest
// ring, not from a stiffness given per height.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <string>

#include "core/paths.hpp"
#include "sim/model_builder.hpp"
#include "sim/model_flex_cup.hpp"
#include "sim/objects.hpp"
#include "sim/world.hpp"

namespace {

using namespace oac::sim;

struct Shell {
  ModelPtr model;
  FlexCupWall wall;
};

Shell fixed_cup(const FlexCupWall& wall) {
  SpecPtr spec = new_spec("flex_cup_test");
  spec->option.timestep = 0.001;
  set_flex_cup_options(spec->option);
  spec->option.gravity[2] = 0;  // the pinch alone
  mjsBody* cup = mjs_addBody(mjs_findBody(spec.get(), "world"), nullptr);
  set_name(cup->element, "cup");
  add_flex_cup_wall(spec.get(), cup, "cup", wall);
  return {compile_spec(spec.get(), "flex cup"), wall};
}

FlexCupWall coarse_wall() {
  FlexCupWall w;
  w.rings = 8;
  w.segments = 12;
  return w;
}

// The radial inward displacement (m) of the two opposite vertices of `ring`
// after `seconds` of a pinch of `force` N on each, then after as long again
// without it.
struct Pinch {
  double loaded = 0, released = 0;
};

Pinch pinch(const Shell& shell, int ring, double force, double seconds = 0.6) {
  const mjModel* m = shell.model.get();
  DataPtr d = make_data(m);
  const int a = require_id(m, mjOBJ_BODY, "cup_wall_v" + std::to_string(ring) + "_0");
  const int b = require_id(m, mjOBJ_BODY, "cup_wall_v" + std::to_string(ring) + "_" +
                                              std::to_string(shell.wall.segments / 2));
  mj_forward(m, d.get());
  const double gap0 = d->xpos[3 * a] - d->xpos[3 * b];
  const int steps = static_cast<int>(std::lround(seconds / m->opt.timestep));
  for (int i = 0; i < steps; ++i) {
    d->xfrc_applied[6 * a] = -force;
    d->xfrc_applied[6 * b] = force;
    mj_step(m, d.get());
  }
  Pinch p;
  p.loaded = (gap0 - (d->xpos[3 * a] - d->xpos[3 * b])) / 2;
  d->xfrc_applied[6 * a] = d->xfrc_applied[6 * b] = 0;
  for (int i = 0; i < steps; ++i) mj_step(m, d.get());
  p.released = (gap0 - (d->xpos[3 * a] - d->xpos[3 * b])) / 2;
  return p;
}

TEST(FlexCup, ShellGivesUnderAPinchAndComesBack) {
  const Shell shell = fixed_cup(coarse_wall());
  const Pinch rim = pinch(shell, shell.wall.rings, 0.5);
  EXPECT_TRUE(std::isfinite(rim.loaded));
  EXPECT_GT(rim.loaded, 0.05e-3);  // it gives (0.2 mm at the default wall)
  EXPECT_LT(rim.loaded, 20e-3);    // but holds
  EXPECT_LT(std::abs(rim.released), 0.1 * rim.loaded);  // elastic: back when let go
}

TEST(FlexCup, ShellIsStifferNearTheBase) {
  const Shell shell = fixed_cup(coarse_wall());
  const Pinch low = pinch(shell, 2, 0.5), rim = pinch(shell, shell.wall.rings, 0.5);
  ASSERT_GT(low.loaded, 0);
  EXPECT_GT(rim.loaded, 2 * low.loaded);
}

TEST(FlexCup, StifferMaterialGivesLess) {
  FlexCupWall soft = coarse_wall(), hard = coarse_wall();
  hard.young = 4 * soft.young;
  const Pinch s = pinch(fixed_cup(soft), soft.rings, 0.5), h = pinch(fixed_cup(hard), hard.rings, 0.5);
  EXPECT_LT(h.loaded, 0.5 * s.loaded);
}

// The elastic cup's wall_model 2 builds the shell into the object: it
// compiles, with the flex, its vertex bodies, the discrete integrator and
// the whole cup's mass; wall_model 1 has the sprung pieces instead.
ModelPtr elastic_cup(double wall_model, ObjectInstance* out = nullptr) {
  const ObjectType* type = find_object_type("elastic_cup");
  EXPECT_NE(type, nullptr);
  ObjectInstance inst = make_instance(*type, "cup");
  inst.fixed = true;
  inst.size["wall_model"] = wall_model;
  SpecPtr spec = parse_mjcf_file(oac::mjcf_dir() / "scenes/classes.xml");
  add_objects(spec.get(), {inst});
  if (out) *out = inst;
  return compile_spec(spec.get(), "elastic cup");
}

TEST(FlexCup, ElasticCupTypeBuildsTheShellOnRequest) {
  ObjectInstance inst;
  const ModelPtr m = elastic_cup(2, &inst);
  EXPECT_EQ(m->nflex, 1);
  EXPECT_EQ(m->opt.integrator, mjINT_DISCRETE);
  EXPECT_EQ(m->opt.solver, mjSOL_NEWTON);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "obj_cup_wall_v1_0"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_FLEX, "obj_cup_wall"), 0);
  const int cup = mj_name2id(m.get(), mjOBJ_BODY, "obj_cup");
  ASSERT_GE(cup, 0);
  EXPECT_NEAR(m->body_subtreemass[cup], inst.mass, 1e-12);
  // Every free vertex (the rings above the base) slides on three joints.
  const int rings = static_cast<int>(inst.size.at("rings")), segments = static_cast<int>(inst.size.at("segments"));
  EXPECT_EQ(m->flex_vertnum[0], (rings + 1) * segments);
  EXPECT_EQ(m->njnt, 3 * rings * segments);
  const ModelPtr pieces = elastic_cup(1);
  EXPECT_EQ(pieces->nflex, 0);
  EXPECT_NE(pieces->opt.integrator, mjINT_DISCRETE);
}

}  // namespace
