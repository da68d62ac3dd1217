// The strategies compare pits against each other start from the same scenes:
// the variant of a scenario for each strategy (experiment `grasp` with that
// strategy, the file's parameters sorted between the two), the strategies
// file's blocks, and the settled object poses of every strategy for one
// trial index.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "experiments/experiments.hpp"
#include "harness/experiment.hpp"
#include "harness/run_workcell.hpp"
#include "harness/trial_worker.hpp"
#include "results/compare.hpp"
#include "robot/rx60.hpp"
#include "skills/grasp_exploration.hpp"
#include "skills/session.hpp"
#include "strategies/registry.hpp"

namespace fs = std::filesystem;

namespace {
const std::string kScenarios = std::string(OACBENCH_SOURCE_DIR) + "/scenarios/";

const oac::harness::Experiment& grasp() { return *oac::experiments::builtin_registry().find("grasp"); }

oac::harness::StrategySpec named(const std::string& name) {
  oac::harness::StrategySpec spec;
  spec.name = name;
  return spec;
}

const std::vector<oac::harness::ParamDecl>& declared_by(const std::string& strategy) {
  return oac::strategies::builtin_strategies().find(strategy)->params;
}

// The variant of `s` under `spec`, with no problems expected.
oac::results::StrategyVariant variant(const oac::harness::Scenario& s, const oac::harness::StrategySpec& spec) {
  std::vector<oac::harness::InputError> errors;
  auto v = oac::results::strategy_variant(s, grasp(), spec, declared_by(spec.name), errors);
  EXPECT_TRUE(errors.empty()) << (errors.empty() ? "" : errors[0].what());
  return v;
}

bool has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "oac_test_compare_strategies";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}
}  // namespace

// random_grasp's file under the reflex: `attempts` is grasp's and stays; the
// quick batch_size is no reflex parameter and is dropped; expectations go.
TEST(Compare, DropsParametersNeitherGraspNorTheStrategyDeclares) {
  const auto s = oac::harness::load_scenario(kScenarios + "random_grasp/complex_scene_1.yaml");
  const auto v = variant(s, named("reflex"));
  EXPECT_EQ(v.scenario.experiment, "grasp");
  ASSERT_TRUE(v.scenario.strategy.has_value());
  EXPECT_EQ(v.scenario.strategy->name, "reflex");
  EXPECT_EQ(v.dropped, std::vector<std::string>{"batch_size"});  // a quick_param of random_grasp
  EXPECT_TRUE(v.scenario.expect.empty());
  EXPECT_FALSE(v.scenario.quick_expect.has_value());
  EXPECT_EQ(v.scenario.params.count("attempts"), 1u);
  EXPECT_EQ(v.scenario.seed, s.seed);
  EXPECT_EQ(v.scenario.trials, s.trials);
  EXPECT_NO_THROW(oac::harness::validate_against(v.scenario, grasp()));
}

// The reflex's own parameters in a grasp_reflex file go to the reflex
// strategy; under random, which does not declare them, they are dropped;
// a strategy block that sets one wins over the file.
TEST(Compare, GivesTheStrategyTheParametersItDeclares) {
  const auto s = oac::harness::load_scenario(kScenarios + "grasp_reflex/aarno/cup_gr.yaml");
  const auto reflex = variant(s, named("reflex"));
  const auto& given = reflex.scenario.strategy->params;
  ASSERT_EQ(given.count("ega_definition"), 1u);
  EXPECT_EQ(std::get<std::string>(given.at("ega_definition")), "aarno2007");
  EXPECT_EQ(std::get<std::string>(given.at("aarno_relations")), "none");
  EXPECT_TRUE(has(reflex.to_strategy, "ega_definition"));
  EXPECT_EQ(reflex.scenario.params.count("ega_definition"), 0u) << "a strategy's parameter is no longer grasp's";
  EXPECT_EQ(reflex.scenario.params.count("per_cycle"), 1u);
  EXPECT_TRUE(reflex.dropped.empty());
  const auto params = oac::harness::validate_against(reflex.scenario, grasp());
  EXPECT_EQ(std::get<double>(params.values.at("attempts")), 20.0);

  const auto random = variant(s, named("random"));
  EXPECT_TRUE(random.scenario.strategy->params.empty());
  EXPECT_TRUE(has(random.dropped, "ega_definition"));
  EXPECT_TRUE(has(random.dropped, "aarno_grouping"));
  EXPECT_NO_THROW(oac::harness::validate_against(random.scenario, grasp()));

  oac::harness::StrategySpec block = named("reflex");
  block.params["ega_definition"] = std::string("popovic2008");
  const auto blocked = variant(s, block);
  EXPECT_EQ(std::get<std::string>(blocked.scenario.strategy->params.at("ega_definition")), "popovic2008");
  EXPECT_TRUE(has(blocked.overridden, "ega_definition"));
  EXPECT_EQ(std::get<std::string>(blocked.scenario.strategy->params.at("aarno_relations")), "none");

  // Under --quick, a quick parameter the strategy declares goes to it too.
  const auto quick = oac::harness::quick_variant(oac::harness::load_scenario(kScenarios + "random_grasp/complex_scene_1.yaml"));
  const auto random_quick = variant(quick, named("random"));
  ASSERT_EQ(random_quick.scenario.strategy->params.count("batch_size"), 1u);
  EXPECT_EQ(std::get<double>(random_quick.scenario.strategy->params.at("batch_size")), 50.0);
}

// A file's value given to a strategy is checked as the strategy's, and the
// problem names the scenario's line and section.
TEST(Compare, ChecksTheFilesValuesItGivesTheStrategy) {
  const fs::path file = write_file("bad_reflex.yaml",
                                   "experiment: grasp_reflex\n"
                                   "scene_from: " + kScenarios + "random_grasp/complex_scene_1.yaml\n"
                                   "params:\n"
                                   "  attempts: 2\n"
                                   "  ega_definition: aarno2008\n");
  const auto s = oac::harness::load_scenario(file);
  std::vector<oac::harness::InputError> errors;
  const auto v = oac::results::strategy_variant(s, grasp(), named("reflex"), declared_by("reflex"), errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].file, file.string());
  EXPECT_EQ(errors[0].line, 5);
  EXPECT_EQ(errors[0].field, "params.ega_definition");
  EXPECT_NE(errors[0].reason.find("aarno2007"), std::string::npos) << errors[0].reason;
  EXPECT_EQ(v.scenario.strategy->params.count("ega_definition"), 0u) << "a value at fault is not passed on";
}

// A strategies file: labelled blocks in a scenario's `strategy:` syntax, the
// default label, and its problems at their lines.
TEST(Compare, ReadsAStrategiesFile) {
  const fs::path good = write_file("two_reflexes.yaml",
                                   "strategies:\n"
                                   "  - label: reflex_aarno\n"
                                   "    strategy: {name: reflex, ega_definition: aarno2007}\n"
                                   "  - strategy: reflex\n"
                                   "  - label: stereo\n"
                                   "    strategy: {external: [python3, ../examples/top_down.py], call_timeout_s: 20}\n");
  std::vector<oac::harness::InputError> errors;
  const auto list = oac::harness::read_strategies_file(good, errors);
  ASSERT_TRUE(errors.empty()) << errors[0].what();
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0].label, "reflex_aarno");
  EXPECT_EQ(list[0].spec.name, "reflex");
  EXPECT_EQ(list[0].spec.file, good);
  EXPECT_EQ(list[0].spec.line, 3);
  EXPECT_EQ(std::get<std::string>(list[0].spec.params.at("ega_definition")), "aarno2007");
  EXPECT_EQ(list[1].label, "reflex");
  EXPECT_EQ(list[2].spec.name, "external");
  EXPECT_EQ(list[2].spec.command, (std::vector<std::string>{"python3", "../examples/top_down.py"}));
  EXPECT_EQ(std::get<double>(list[2].spec.params.at("call_timeout_s")), 20.0);

  const fs::path bad = write_file("bad_strategies.yaml",
                                  "strategies:\n"
                                  "  - label: a\n"
                                  "    strategy: reflex\n"
                                  "  - label: a\n"
                                  "    strategy: random\n"
                                  "  - strategy: {name: reflex, external: [x]}\n"
                                  "  - label: 'no spaces'\n"
                                  "    strategy: random\n");
  errors.clear();
  oac::harness::read_strategies_file(bad, errors);
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0].line, 4);
  EXPECT_EQ(errors[0].field, "strategies[1].label");
  EXPECT_NE(errors[0].reason.find("duplicate label 'a' (first at line 2)"), std::string::npos) << errors[0].reason;
  EXPECT_EQ(errors[1].line, 6);
  EXPECT_NE(errors[1].reason.find("give one of `name`, `external` and `grasps_file`"), std::string::npos);
  EXPECT_EQ(errors[2].line, 7);
}

// A block of a strategies file reports its problems in that file, and the
// grasp experiment resolves its relative paths there.
TEST(Compare, ReportsAStrategiesFilesBlockAtItsLine) {
  const fs::path file = write_file("typo.yaml",
                                   "strategies:\n"
                                   "  - label: one\n"
                                   "    strategy: {name: reflex, ega_defnition: aarno2007}\n");
  std::vector<oac::harness::InputError> errors;
  const auto list = oac::harness::read_strategies_file(file, errors);
  ASSERT_EQ(list.size(), 1u);
  const auto s = oac::harness::load_scenario(kScenarios + "random_grasp/complex_scene_1.yaml");
  const auto v = variant(s, list[0].spec);
  oac::harness::validate_against(v.scenario, grasp(), errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].file, file.string());
  EXPECT_EQ(errors[0].line, 3);
  EXPECT_NE(errors[0].reason.find("did you mean 'ega_definition'"), std::string::npos) << errors[0].reason;
}

// The claim compare rests on: for one trial index every strategy starts its
// grasping from the same settled scene. The model is built from the same
// scene with the run seed's "model" stream (the grasping experiment does not
// change the workcell for a strategy), the layout is drawn from Rng(trial
// seed, "layout"), and the settling runs before any strategy-specific draw.
TEST(Compare, EveryStrategySettlesTheSameObjectPoses) {
  for (const char* file : {"settle/foam_10_random.yaml", "random_grasp/complex_scene_2.yaml"}) {
    const auto scene = oac::harness::load_scenario(kScenarios + file);
    std::vector<std::vector<double>> poses_by_trial;
    for (int index = 0; index < 2; ++index) {
      std::vector<double> first;
      int compared = 0;
      for (const auto& entry : oac::strategies::builtin_strategies().all()) {
        std::vector<oac::harness::InputError> errors;
        const auto v = oac::results::strategy_variant(scene, grasp(), named(entry.name), entry.params, errors);
        const auto params = oac::harness::validate_against(v.scenario, grasp(), errors);
        // A strategy that needs something of its own (a program, a grasp file) has none here.
        if (!errors.empty()) continue;
        ++compared;
        const auto wc = oac::harness::run_workcell(v.scenario, grasp(), params, v.scenario.seed);
        oac::harness::TrialWorker worker(v.scenario, params, wc, v.scenario.seed);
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
          EXPECT_EQ(poses, first) << file << " trial " << index << ": " << entry.name << " settles differently";
        }
      }
      // reflex, random, circle_brim, box_faces and oracle at least.
      EXPECT_GE(compared, 5) << file;
      poses_by_trial.push_back(first);
    }
    // With a randomiser the trial index matters (else the check above would be vacuous).
    if (std::string(file).rfind("settle/", 0) == 0) {
      EXPECT_NE(poses_by_trial[0], poses_by_trial[1]);
    }
  }
}
