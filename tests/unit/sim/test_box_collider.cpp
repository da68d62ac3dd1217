// Box against box through MuJoCo's general convex collider
// (sim::use_convex_collider_for_boxes, docs/engine.md): a knife lying across
// a thin plate comes to rest.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "sim/model_builder.hpp"
#include "sim/world.hpp"

namespace oac::sim {
namespace {

const std::filesystem::path kScene = std::filesystem::path(OACBENCH_TEST_DATA) / "sim" / "knife_across_plate.xml";

// The knife's largest angular speed (rad/s) from 2 s to 6 s after the drop.
double knife_jitter() {
  SpecPtr spec = parse_mjcf_file(kScene);
  const ModelPtr model = compile_spec(spec.get(), "knife across plate");
  DataPtr data = make_data(model.get());
  const int dof = model->jnt_dofadr[model->body_jntadr[mj_name2id(model.get(), mjOBJ_BODY, "knife")]];
  double worst = 0;
  while (data->time < 6.0) {
    mj_step(model.get(), data.get());
    if (data->time < 2.0) continue;
    const mjtNum* w = data->qvel + dof + 3;
    worst = std::max(worst, std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
  }
  return worst;
}

TEST(BoxCollider, BoxPairsGoThroughTheGeneralConvexCollider) {
  install_mujoco_handlers();
  EXPECT_EQ(mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_BOX], mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_MESH]);
}

TEST(BoxCollider, AKnifeAcrossAThinPlateComesToRest) {
  install_mujoco_handlers();
  // Measured on 4.2.0: 0 with the convex collider; with the box-box
  // primitive 0.005-0.035 rad/s, as long as it runs.
  EXPECT_LT(knife_jitter(), 1e-3);
}

}  // namespace
}  // namespace oac::sim
