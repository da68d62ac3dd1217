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

// The elastic cup's wall_model 2 puts the shell in the workcell's text: it
// compiles, with the flex, its vertex bodies and the discrete integrator.
TEST(FlexCup, ElasticCupTypeBuildsTheShellOnRequest) {
  const ObjectType* type = find_object_type("elastic_cup");
  ASSERT_NE(type, nullptr);
  ObjectInstance inst = make_instance(*type, "cup");
  inst.fixed = true;
  inst.size["wall_model"] = 2;
  const std::string head = "<mujoco><include file=\"" + std::string(OACBENCH_SOURCE_DIR) +
                           "/mjcf/scenes/defaults.xml\"/><worldbody>\n";
  const ModelPtr m = compile_mjcf(head + type->mjcf(inst) + "</worldbody></mujoco>\n");
  EXPECT_EQ(m->nflex, 1);
  EXPECT_EQ(m->opt.integrator, mjINT_DISCRETE);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "obj_cup_wall_v1_0"), 0);
  inst.size["wall_model"] = 1;
  const ModelPtr pieces = compile_mjcf(head + type->mjcf(inst) + "</worldbody></mujoco>\n");
  EXPECT_EQ(pieces->nflex, 0);
}

}  // namespace
