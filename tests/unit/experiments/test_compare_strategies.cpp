// The strategies compare pits against each other start from the same scenes:
// the variant of a scenario for each strategy, and the settled object poses
// of every strategy for one trial index.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "skills/grasp_exploration.hpp"
#include "experiments/experiments.hpp"
#include "skills/session.hpp"
#include "harness/experiment.hpp"
#include "harness/run_workcell.hpp"
#include "harness/trial_worker.hpp"
#include "results/compare.hpp"
#include "robot/rx60.hpp"

namespace {
const std::string kScenarios = std::string(OACBENCH_SOURCE_DIR) + "/scenarios/";
}

TEST(Compare, DropsParametersTheStrategyDoesNotDeclare) {
  const auto& registry = oac::experiments::builtin_registry();
  const auto s = oac::harness::load_scenario(kScenarios + "random_grasp/complex_scene_1.yaml");
  std::vector<std::string> dropped;
  const auto v = oac::results::strategy_variant(s, *registry.find("grasp_reflex"), dropped);
  EXPECT_EQ(v.experiment, "grasp_reflex");
  EXPECT_EQ(dropped, std::vector<std::string>{"batch_size"});  // a quick_param of random_grasp
  EXPECT_TRUE(v.expect.empty());
  EXPECT_EQ(v.params.count("attempts"), 1u);
  EXPECT_NO_THROW(oac::harness::validate_against(v, *registry.find("grasp_reflex")));
}

// The claim compare rests on: for one trial index every strategy starts its
// grasping from the same settled scene. The model is built from the same
// scene with the run seed's "model" stream (no grasping experiment changes the
// workcell), the layout is drawn from Rng(trial seed, "layout"), and the
// settling runs before any strategy-specific draw.
TEST(Compare, EveryStrategySettlesTheSameObjectPoses) {
  const auto& registry = oac::experiments::builtin_registry();
  for (const char* file : {"settle/foam_10_random.yaml", "random_grasp/complex_scene_2.yaml"}) {
    const auto scene = oac::harness::load_scenario(kScenarios + file);
    std::vector<std::vector<double>> poses_by_trial;
    for (int index = 0; index < 2; ++index) {
      std::vector<double> first;
      for (const auto& strategy : oac::results::known_strategies()) {
        const oac::harness::Experiment& e = *registry.find(strategy.experiment);
        std::vector<std::string> dropped;
        const auto v = oac::results::strategy_variant(scene, e, dropped);
        const auto params = oac::harness::validate_against(v, e);
        const auto wc = oac::harness::run_workcell(v, e, params, v.seed);
        oac::harness::TrialWorker worker(v, params, wc, v.seed);
        oac::harness::TrialContext& ctx = worker.begin_trial(index);
        oac::skills::RobotSession robot(ctx.stepper, oac::robot::kHome);
        oac::skills::settle_scene(ctx, robot);
        std::vector<double> poses;
        for (int body : wc.object_body) {
          poses.insert(poses.end(), ctx.data->xpos + 3 * body, ctx.data->xpos + 3 * body + 3);
          poses.insert(poses.end(), ctx.data->xquat + 4 * body, ctx.data->xquat + 4 * body + 4);
        }
        ASSERT_FALSE(poses.empty());
        if (first.empty()) {
          first = poses;
        } else {
          EXPECT_EQ(poses, first) << file << " trial " << index << ": " << strategy.name << " settles differently";
        }
      }
      poses_by_trial.push_back(first);
    }
    // With a randomiser the trial index matters (else the check above would be vacuous).
    if (std::string(file).rfind("settle/", 0) == 0) {
      EXPECT_NE(poses_by_trial[0], poses_by_trial[1]);
    }
  }
}
