// The tactile experiments of [D] end to end through the CLI, on small
// variants of the shipped scenarios: each asserts the property the paper
// measured, which a wrong sensor model or a wrong procedure would break.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "cli_run.hpp"
#include "core/paths.hpp"
#include "experiments/tactile_rig.hpp"
#include "harness/typed_params.hpp"

namespace oac {
namespace {

std::filesystem::path shipped(const std::string& name) {
  return std::filesystem::path(OACBENCH_TEST_DATA).parent_path().parent_path() / "scenarios" / "tactile" / name;
}

// A copy of a shipped scenario with extra params (appended to its params block).
std::filesystem::path variant(const std::filesystem::path& dir, const std::string& name, const std::string& params) {
  std::ifstream in(shipped(name));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Drop the shipped expectations and quick blocks: the test asserts its own.
  for (const std::string key : {"\nexpect:", "\nquick_params:"}) {
    const auto at = text.find(key);
    if (at == std::string::npos) continue;
    auto end = text.find("\n", at + 1);
    while (end != std::string::npos && end + 1 < text.size() && text[end + 1] == ' ') end = text.find("\n", end + 1);
    text.erase(at, end == std::string::npos ? std::string::npos : end - at);
  }
  if (text.find("\nparams:\n") != std::string::npos)
    text.replace(text.find("\nparams:\n"), 9, "\nparams:\n" + params);
  else
    text += "\nparams:\n" + params;
  std::filesystem::create_directories(dir);
  const auto file = dir / name;
  std::ofstream(file) << text;
  return file;
}

nlohmann::json only_trial(const std::filesystem::path& out) {
  const auto r = test::records(out / "trials.jsonl", true);
  EXPECT_EQ(r.size(), 1u);
  return r.empty() ? nlohmann::json{} : r[0];
}

TEST(TactileExperiments, CalibrationFindsTheBreakForceAndALineThatBendsAbove4N) {
  const auto dir = test::fresh_dir("tactile", "calibration");
  ASSERT_EQ(test::run_cli({"run", variant(dir, "calibration.yaml", "  max_force_n: 6.0\n").string(), "--out",
                           (dir / "out").string(), "--trials", "1"}), 0);
  const auto t = only_trial(dir / "out");
  ASSERT_EQ(t["status"], "ok");
  const auto& m = t["metrics"];
  EXPECT_NEAR(m["break_force_n"].get<double>(), 0.2, 0.05);
  EXPECT_NEAR(m["line_zero_force_n"].get<double>(), 0.2, 0.05);
  EXPECT_LT(m["residual"].get<double>(), 3.0);          // µS: noise and ADC, nothing systematic
  EXPECT_LT(m["bend_at_max_force"].get<double>(), 0.97);  // above 4 N it falls under the line
  EXPECT_NEAR(m["w_slope_ratio"].get<double>(), 1.0, 0.1);
}

// [D] §II footnote: a tangential component on the tip makes W "grow clearly
// faster" than the other three, "through a torque applied to the sensing
// area". The press runs 5.7 degrees off the plate's normal; the push is real
// (MuJoCo's friction on the stuck tip, held by noslip), and the imbalance
// comes only from its moment.
TEST(TactileExperiments, CalibrationPressedObliquelySteepensTheWLineThroughTheTipsTorque) {
  auto run = [](const std::string& name, const std::string& params) {
    const auto dir = test::fresh_dir("tactile", name);
    EXPECT_EQ(test::run_cli({"run", variant(dir, "calibration.yaml", params).string(), "--out", (dir / "out").string(),
                             "--trials", "1"}), 0);
    return only_trial(dir / "out");
  };
  const std::string oblique = "  tip_drag_mm_s: 0.002\n  noslip_iterations: 20\n";
  const auto straight = run("cal_straight", "  tip_drag_mm_s: 0.0\n  noslip_iterations: 20\n")["metrics"];
  const auto dragged = run("cal_dragged", oblique);
  const auto no_moment = run("cal_no_moment", oblique + "  moment_coupling: 0.0\n")["metrics"];
  const auto creeping_trial = run("cal_creeping", "  tip_drag_mm_s: 0.002\n");
  const auto& creeping = creeping_trial["metrics"];
  const auto& m = dragged["metrics"];
  // The perpendicular press: no push, W and E alike, W's line like the others.
  EXPECT_LT(std::abs(straight["tangential_ratio"].get<double>()), 0.01);
  EXPECT_LT(std::abs(straight["we_imbalance"].get<double>()), 0.03);
  EXPECT_NEAR(straight["w_slope_ratio"].get<double>(), 1.0, 0.05);
  // Pressed obliquely toward E: the plate pushes the tip toward W in
  // proportion to the press, W reads more than E, and W's line is steeper.
  EXPECT_GT(m["tangential_ratio"].get<double>(), 0.1);
  EXPECT_GT(m["we_imbalance"].get<double>(), 0.05);
  EXPECT_GT(m["w_slope_ratio"].get<double>(), 1.15);
  // The push toward W at the first sample of at least `force` newtons.
  auto push_at = [](const nlohmann::json& trial, double force) {
    const auto& fig3 = trial["details"]["fig3"];
    for (std::size_t i = 0; i < fig3["force_n"].size(); ++i)
      if (fig3["force_n"][i].get<double>() >= force) return fig3["tangential_w_n"][i].get<double>();
    ADD_FAILURE() << "the press never reached " << force << " N";
    return 0.0;
  };
  // Twice the press, (nearly) twice the push.
  EXPECT_GT(push_at(dragged, 4.0), 1.8 * push_at(dragged, 2.0));
  // The same push with a tip that passes no moment: W like the others.
  EXPECT_NEAR(no_moment["tangential_ratio"].get<double>(), m["tangential_ratio"].get<double>(), 0.02);
  EXPECT_LT(std::abs(no_moment["we_imbalance"].get<double>()), 0.03);
  EXPECT_NEAR(no_moment["w_slope_ratio"].get<double>(), 1.0, 0.05);
  // Without noslip the stuck tip creeps: the push is small and set by the
  // sideways speed, not by the press, and W's line hardly steepens.
  EXPECT_LT(creeping["tangential_ratio"].get<double>(), 0.5 * m["tangential_ratio"].get<double>());
  EXPECT_LT(push_at(creeping_trial, 4.0), 1.2 * push_at(creeping_trial, 2.0));
  EXPECT_LT(creeping["w_slope_ratio"].get<double>(), 1.05);
}

TEST(TactileExperiments, SurfaceNormalsFollowTiltAndRollAndTurnAmbiguousNear04Rad) {
  const auto dir = test::fresh_dir("tactile", "normals");
  ASSERT_EQ(test::run_cli({"run", variant(dir, "surface_normals.yaml", "  repeats: 2\n").string(), "--out",
                           (dir / "out").string(), "--trials", "1"}), 0);
  const auto t = only_trial(dir / "out");
  const auto& m = t["metrics"];
  EXPECT_GE(m["tilt_unambiguous_rad"].get<double>(), 0.29);
  EXPECT_LE(m["tilt_unambiguous_rad"].get<double>(), 0.50);
  EXPECT_LT(m["tilt_error_deg"].get<double>(), 3.0);
  const auto& fig5 = t["details"]["fig5"];
  ASSERT_EQ(fig5.size(), 4u);
  // Roll 0 tilts toward N: P_1 rises with the tilt up to 3 pi/32, P_2 stays near 0.
  const auto& north = fig5[0];
  for (int a = 0; a < 3; ++a) EXPECT_LT(north["p1_mean"][a].get<double>(), north["p1_mean"][a + 1].get<double>());
  EXPECT_LT(std::abs(north["p2_mean"][3].get<double>()), 0.1);
  // Roll pi/2 tilts toward W: P_2 rises instead.
  const auto& west = fig5[3];
  EXPECT_GT(west["p2_mean"][3].get<double>(), 0.5);
  EXPECT_LT(std::abs(west["p1_mean"][3].get<double>()), 0.1);
}

TEST(TactileExperiments, WeightShowsInSMinusNAfterTheLift) {
  const auto dir = test::fresh_dir("tactile", "weight");
  ASSERT_EQ(test::run_cli({"run", variant(dir, "weight.yaml", "  fill_steps: 3\n  repeats_full: 0\n").string(), "--out",
                           (dir / "out").string(), "--trials", "1"}), 0);
  const auto t = only_trial(dir / "out");
  EXPECT_EQ(t["metrics"]["dropped"].get<double>(), 0.0);
  const auto& fig9 = t["details"]["fig9"];
  ASSERT_EQ(fig9.size(), 4u);
  // Heavier cups pull the tips down harder: d = s - n grows with the weight.
  EXPECT_LT(fig9[0]["d_n"].get<double>(), fig9[3]["d_n"].get<double>());
  EXPECT_GT(t["metrics"]["slope"].get<double>(), 0.03);
  // The sensed hold agrees with the truth where nothing slips.
  for (const auto& lift : fig9) EXPECT_EQ(lift["held"], lift["lifted_truth"]) << lift.dump();
  EXPECT_EQ(t["metrics"]["held_misread"].get<double>(), 0.0);
  EXPECT_EQ(t["details"]["observation"]["cup_location"], "oracle");
}

// [D]'s "specified location" as the scenario gives it, read once: the record
// says so, and the cup (which creeps a little as it is put back) is still
// grasped and weighed.
TEST(TactileExperiments, WeightAtTheScenariosLocationOfTheCup) {
  const auto dir = test::fresh_dir("tactile", "weight_scene");
  ASSERT_EQ(test::run_cli({"run", variant(dir, "weight.yaml", "  fill_steps: 3\n  repeats_full: 0\n  cup_location: scene\n").string(),
                           "--out", (dir / "out").string(), "--trials", "1"}), 0);
  const auto t = only_trial(dir / "out");
  EXPECT_EQ(t["details"]["observation"]["cup_location"], "scene");
  EXPECT_EQ(t["metrics"]["dropped"].get<double>(), 0.0);
  EXPECT_GT(t["metrics"]["slope"].get<double>(), 0.03);
}

// Whether a lift held the cup is the robot's reading (finger distance, both
// inner arrays in contact), never the cup's true height. Under [D]'s own
// 0.5 N the heavier cups slip down between the fingers and stay there: the
// fingers still read a cup, so the robot counts the lift as held, while the
// truth (scoring only) says the cup did not rise.
TEST(TactileExperiments, WeightReadsTheHoldFromTheFingersNotFromTheTruth) {
  const auto dir = test::fresh_dir("tactile", "weight_weak");
  const auto file = variant(dir, "weight.yaml", "  fill_steps: 6\n  repeats_full: 3\n");
  std::string text = read_text_file(file);
  const std::string grip = "  grip_force_n: 10.0\n";
  ASSERT_NE(text.find(grip), std::string::npos);
  text.replace(text.find(grip), grip.size(), "  grip_force_n: 0.5\n");
  std::ofstream(file) << text;
  ASSERT_EQ(test::run_cli({"run", file.string(), "--out", (dir / "out").string(), "--trials", "1"}), 0);
  const auto t = only_trial(dir / "out");
  int sensed_not_held = 0, slipped_but_read_held = 0, misread = 0;
  auto count = [&](const nlohmann::json& lift) {
    sensed_not_held += !lift["held"].get<bool>();
    slipped_but_read_held += lift["held"].get<bool>() && !lift["lifted_truth"].get<bool>();
    misread += lift["held"] != lift["lifted_truth"];
  };
  for (const auto& lift : t["details"]["fig9"]) count(lift);
  for (const auto& lift : t["details"]["repeats_held"]) count(lift);
  EXPECT_GT(t["metrics"]["not_lifted_truth"].get<double>(), 0.0) << "the weak grip let nothing slip";
  EXPECT_GT(slipped_but_read_held, 0) << "a slipped cup was read as dropped: the decision saw the truth";
  EXPECT_EQ(t["metrics"]["dropped"].get<double>(), sensed_not_held);
  EXPECT_EQ(t["metrics"]["held_misread"].get<double>(), misread);
}

TEST(TactileExperiments, ElasticCupIsStifferAtTheBottom) {
  const auto dir = test::fresh_dir("tactile", "elasticity");
  ASSERT_EQ(test::run_cli({"run", variant(dir, "elasticity.yaml", "  heights: 2\n  repeats_top: 2\n  repeats_bottom: 2\n").string(),
                           "--out", (dir / "out").string(), "--trials", "1"}), 0);
  const auto t = only_trial(dir / "out");
  const auto& m = t["metrics"];
  EXPECT_EQ(m["missed"].get<double>(), 0.0);
  // Fewer millimetres to 5 N at the bottom than at the top (Fig. 11).
  EXPECT_LT(m["distance_bottom_mm"].get<double>() * 1.3, m["distance_top_mm"].get<double>());
  EXPECT_LT(m["hooke_residual_fraction"].get<double>(), 0.15);
  EXPECT_EQ(t["details"]["observation"]["grip_force"], "arrays");
}

// The contact forces of the simulation end the close only in the mode named
// oracle, and the record says so.
TEST(TactileExperiments, ElasticityReadsTheContactForcesOnlyAsOracle) {
  const auto dir = test::fresh_dir("tactile", "elasticity_oracle");
  ASSERT_EQ(test::run_cli({"run", variant(dir, "elasticity.yaml",
                                          "  heights: 2\n  repeats_top: 1\n  repeats_bottom: 1\n  grip_force: oracle\n").string(),
                           "--out", (dir / "out").string(), "--trials", "1"}), 0);
  const auto t = only_trial(dir / "out");
  EXPECT_EQ(t["details"]["observation"]["grip_force"], "oracle");
  EXPECT_EQ(t["metrics"]["missed"].get<double>(), 0.0);
  const auto old_key = dir / "old_key.yaml";
  std::ofstream(old_key) << read_text_file(variant(dir, "elasticity.yaml", "  grip_force_from_contacts: 1\n"));
  EXPECT_EQ(test::run_cli({"validate", old_key.string()}), 2);
}

TEST(TactileExperiments, ProbeExperimentsRefuseTheArmRobot) {
  const auto dir = test::fresh_dir("tactile", "robot");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bad.yaml") << "experiment: surface_normals\nrobot: rx60_pg70\ntrials: 1\n";
  EXPECT_EQ(test::run_cli({"validate", (dir / "bad.yaml").string()}), 2);
}

// Every MicroNav parameter a scenario names reaches its own member of the
// sensor model, the tip's spread converted from mm to the model's m, and the
// members no scenario names keep the model's values.
TEST(TactileExperiments, MicronavParametersReachTheirOwnModelMembers) {
  harness::Params given = harness::params_of(experiments::MicronavParamGroup{});
  given.values["break_force_n"] = 0.31;
  given.values["knee_force_n"] = 1.7;
  given.values["part_tolerance"] = 0.11;
  given.values["quadrant_mismatch"] = 0.07;
  given.values["noise_us"] = 3.5;
  given.values["adc_bits"] = 12.0;
  given.values["spread_mm"] = 4.0;
  given.values["moment_coupling"] = 0.6;
  const tactile::MicronavParams model = harness::read_params<experiments::MicronavParamGroup>(given).model();
  EXPECT_EQ(model.break_force, 0.31);
  EXPECT_EQ(model.knee_force, 1.7);
  EXPECT_EQ(model.part_tolerance, 0.11);
  EXPECT_EQ(model.quadrant_mismatch, 0.07);
  EXPECT_EQ(model.noise_std, 3.5);
  EXPECT_EQ(model.adc_bits, 12);
  EXPECT_EQ(model.spread, 4.0 / 1000.0);
  EXPECT_EQ(model.moment_coupling, 0.6);
  const tactile::MicronavParams library;
  EXPECT_EQ(model.gain, library.gain);
  EXPECT_EQ(model.adc_full_scale, library.adc_full_scale);
  EXPECT_EQ(model.half_width, library.half_width);
  EXPECT_DOUBLE_EQ(experiments::MicronavParamGroup{}.model().spread, library.spread);
}

}  // namespace
}  // namespace oac
