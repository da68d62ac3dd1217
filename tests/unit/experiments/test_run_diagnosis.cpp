// A run says what it did, from its trial records: the diagnosis of grasping
// runs (trials without an attempt counted with their cause, executed plans),
// the summary's warnings, and the grasping experiments' camera rig when a
// scenario has no `cameras:` (the CLI's summary line and warnings:
// tests/e2e/test_run_diagnosis_cli.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "core/paths.hpp"
#include "experiments/experiments.hpp"
#include "experiments/grasp_params.hpp"
#include "harness/runner.hpp"
#include "harness/scenario.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string data(const std::string& dir, const std::string& name) {
  return (fs::path(OACBENCH_TEST_DATA) / dir / name).string();
}

const oac::harness::Experiment& experiment(const std::string& name) {
  const auto* e = oac::experiments::builtin_registry().find(name);
  if (!e) throw std::runtime_error("no experiment " + name);
  return *e;
}

// A trial record of an exploration run, as exploration_trial_result writes it.
json exploration_trial(int index, double attempts, double successful, const json& cycles, std::string status = "ok") {
  return json{{"trial", index}, {"status", status},
              {"metrics", {{"attempts", attempts}, {"successful", successful}}},
              {"details", {{"attempts", json::array()}, {"cycles", cycles}}}};
}

json cycle(int generated, int processed, int accepted, int unreachable, int in_collision, int no_path) {
  return json{{"generated", generated}, {"processed", processed}, {"accepted", accepted},
              {"unreachable", unreachable}, {"in_collision", in_collision}, {"no_path", no_path}};
}

}  // namespace

TEST(RunDiagnosis, GraspingExperimentsDefaultToTheGraspingRig) {
  const auto rig = oac::experiments::grasping_camera_rig();
  EXPECT_EQ(rig.lens, "43deg");
  const oac::harness::Params none;
  // No `cameras:`: every grasping experiment's rig.
  const auto bare = oac::harness::load_scenario(data("reflex", "default_rig.yaml"));
  for (const char* name : {"grasp_reflex", "random_grasp", "circle_grasp", "box_grasp", "scripted_grasp"}) {
    const auto spec = oac::harness::workcell_spec(bare, experiment(name), none);
    EXPECT_EQ(spec.camera.lens, rig.lens) << name;
    EXPECT_EQ(spec.camera.position, rig.position) << name;
    EXPECT_EQ(spec.camera.look_at, rig.look_at) << name;
  }
  // The file's `cameras:` wins.
  const auto given = oac::harness::load_scenario(data("reflex", "no_attempt_wide_rig.yaml"));
  const auto spec = oac::harness::workcell_spec(given, experiment("grasp_reflex"), none);
  EXPECT_EQ(spec.camera.lens, "65deg");
  EXPECT_EQ(spec.camera.position, (std::array<double, 3>{1.30, -0.45, 0.85}));
  // Other experiments keep the general default.
  const auto settle = oac::harness::load_scenario(data("harness", "settle_small.yaml"));
  ASSERT_EQ(settle.cameras_line, 0);
  EXPECT_EQ(oac::harness::workcell_spec(settle, experiment("settle"), none).camera.position,
            oac::sim::StereoCameraSpec{}.position);
}

// The scenario file's warnings reach summary.json (and so the report), not only the terminal.
TEST(RunDiagnosis, SummaryKeepsTheScenarioFilesWarnings) {
  const auto s = oac::harness::load_scenario(data("scenarios", "minimal_overlapping_objects.yaml"));
  ASSERT_FALSE(s.warnings.empty());
  const auto& e = experiment(s.experiment);
  const json summary = oac::harness::summarise(s, e, oac::harness::validate_against(s, e), 1, {}, 0.0);
  ASSERT_EQ(summary["input_warnings"].size(), s.warnings.size());
  EXPECT_EQ(summary["input_warnings"][0], s.warnings[0].text());
  EXPECT_NE(summary["input_warnings"][0].get<std::string>().find("overlap"), std::string::npos);
}

// A file that gives some camera keys changes only those: the rest stay the
// experiment's rig, so `lens: 43deg` alone does not move a grasping scene's
// camera to the general default's place 1.4 m away.
TEST(RunDiagnosis, CameraKeysAFileGivesReplaceOnlyThoseOfTheExperimentsRig) {
  const fs::path dir = oac::test::fresh_dir("run_diagnosis", "partial_rig");
  fs::create_directories(dir);
  oac::write_file_atomic(dir / "lens_only.yaml",
                         "experiment: grasp_reflex\n"
                         "cameras:\n  stereo: {lens: 65deg, resolution: [640, 480]}\n"
                         "scene_from: " + data("reflex", "no_attempt_wide_rig.yaml") + "\n");
  const auto s = oac::harness::load_scenario(dir / "lens_only.yaml");
  const auto rig = oac::experiments::grasping_camera_rig();
  const auto camera = oac::harness::effective_camera(s, experiment("grasp_reflex"));
  EXPECT_EQ(camera.lens, "65deg");
  EXPECT_EQ(camera.width, 640);
  EXPECT_EQ(camera.height, 480);
  EXPECT_EQ(camera.position, rig.position);
  EXPECT_EQ(camera.look_at, rig.look_at);
  EXPECT_EQ(oac::harness::workcell_spec(s, experiment("grasp_reflex"), oac::harness::Params{}).camera.position, rig.position);
  // An experiment without a rig of its own takes the file's keys over the general defaults.
  const auto general = oac::harness::effective_camera(s, experiment("settle"));
  EXPECT_EQ(general.position, oac::sim::StereoCameraSpec{}.position);
  EXPECT_EQ(general.width, 640);
  // summary.json says which rig the run had.
  const json summary =
      oac::harness::summarise(s, experiment("grasp_reflex"), oac::harness::validate_against(s, experiment("grasp_reflex")), 1, {}, 0.0);
  EXPECT_EQ(summary["camera"]["lens"], "65deg");
  EXPECT_EQ(summary["camera"]["position_m"], json(rig.position));
  fs::remove_all(dir);
}

TEST(RunDiagnosis, SomeTrialsWithoutAnAttemptAreCountedWithTheirCause) {
  const std::vector<json> trials = {
      exploration_trial(0, 2, 1, json::array({cycle(30, 8, 5, 2, 1, 0)})),
      exploration_trial(1, 0, 0, json::array({cycle(12, 12, 0, 3, 4, 5)})),
      exploration_trial(2, 0, 0, json::array({cycle(0, 0, 0, 0, 0, 0)})),
      exploration_trial(3, 0, 0, json::array(), "sim_error"),  // not ok: counted by the runner, not here
  };
  const auto d = oac::experiments::diagnose_exploration_run(trials);
  EXPECT_EQ(d.totals.at("attempts"), 2.0);
  EXPECT_EQ(d.totals.at("successful"), 1.0);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_EQ(d.warnings[0].text,
            "2 of 3 trials made no grasp attempt: all 12 hypotheses rejected (3 unreachable, 4 in collision, 5 without a "
            "collision-free path)");
  EXPECT_NE(std::find(d.warnings[0].metrics.begin(), d.warnings[0].metrics.end(), "attempts"), d.warnings[0].metrics.end());

  const auto dry = oac::experiments::diagnose_exploration_run({exploration_trial(0, 0, 0, json::array({cycle(0, 0, 0, 0, 0, 0)}))});
  ASSERT_EQ(dry.warnings.size(), 1u);
  EXPECT_EQ(dry.warnings[0].text, "the trial made no grasp attempt: the strategy generated no grasp hypothesis (1 cycle)");

  const auto fine = oac::experiments::diagnose_exploration_run({exploration_trial(0, 1, 0, json::array({cycle(5, 1, 1, 0, 0, 0)}))});
  EXPECT_TRUE(fine.warnings.empty());
}

TEST(RunDiagnosis, ScriptedGraspCountsExecutedPlans) {
  auto trial = [](int index, const char* plan_status, double successful) {
    return json{{"trial", index}, {"status", "ok"}, {"metrics", {{"successful", successful}}},
                {"details", {{"plan_status", plan_status}}}};
  };
  const auto d = oac::experiments::diagnose_scripted_run({trial(0, "ok", 1), trial(1, "in_collision", 0), trial(2, "ok", 0)});
  EXPECT_EQ(d.totals.at("attempts"), 2.0);
  EXPECT_EQ(d.totals.at("successful"), 1.0);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_EQ(d.warnings[0].text, "1 of 3 trials did not execute the scripted grasp: its plan failed (in collision in 1 trial)");
  EXPECT_TRUE(oac::experiments::diagnose_scripted_run({trial(0, "ok", 1)}).warnings.empty());
}

// Any experiment: trials that did not end ok are a warning, and when none
// did, every failed expectation names them as its cause.
TEST(RunDiagnosis, UnfinishedTrialsAreAWarningForAnyExperiment) {
  oac::harness::Scenario s = oac::harness::load_scenario(data("harness", "settle_small.yaml"));
  s.expect = {{"steps", "mean", 1.0, std::nullopt, 0}};
  oac::harness::Experiment e;
  e.name = "test_experiment";
  e.metrics = {"steps"};
  const oac::harness::Params none;
  const std::vector<json> failed = {json{{"trial", 0}, {"status", "error"}, {"message", "boom"}, {"metrics", json::object()}},
                                    json{{"trial", 1}, {"status", "sim_error"}, {"message", "bad qacc"}, {"metrics", json::object()}}};
  const json summary = oac::harness::summarise(s, e, none, 1, failed, 0.0);
  ASSERT_EQ(summary["warnings"].size(), 1u);
  const std::string text = "2 of 2 trials did not end ok (trial 0: error: boom)";
  EXPECT_EQ(summary["warnings"][0], text);
  EXPECT_EQ(summary["expect"][0]["cause"], text);
  EXPECT_TRUE(summary["totals"].empty());

  const std::vector<json> fine = {json{{"trial", 0}, {"status", "ok"}, {"metrics", {{"steps", 3.0}}}}};
  const json ok = oac::harness::summarise(s, e, none, 1, fine, 0.0);
  EXPECT_TRUE(ok["warnings"].empty());
  EXPECT_FALSE(ok["expect"][0].contains("cause"));
}
