// Grasp execution end to end through the command line: outcomes from physics,
// the F/T stop and back-off, and the same numbers for any --jobs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path fresh_dir(const std::string& name) { return oac::test::fresh_dir("grasping", name); }
using oac::test::run_cli;
std::vector<json> records(const fs::path& file) { return oac::test::records(file, false); }

const fs::path kScenarios = fs::path(OACBENCH_TEST_DATA) / ".." / ".." / "scenarios";

}  // namespace

TEST(Grasping, RandomGraspsRepeatForAnyJobs) {
  const auto a = fresh_dir("jobs1"), b = fresh_dir("jobs2");
  const std::string file = (fs::path(OACBENCH_TEST_DATA) / "grasping" / "random_small.yaml").string();
  ASSERT_EQ(run_cli({"run", file, "--out", a.string(), "--jobs", "1"}), 0);
  ASSERT_EQ(run_cli({"run", file, "--out", b.string(), "--jobs", "2"}), 0);
  const auto ra = records(a / "trials.jsonl"), rb = records(b / "trials.jsonl");
  ASSERT_EQ(ra.size(), 2u);
  EXPECT_EQ(ra, rb);
  for (const auto& r : ra) {
    EXPECT_EQ(r["status"], "ok");
    EXPECT_EQ(r["metrics"]["attempts"].get<double>(), 3.0);
    // Every attempt has an outcome word and the Table 7.1 counts add up.
    for (const auto& att : r["details"]["attempts"]) {
      const std::string o = att["outcome"];
      EXPECT_TRUE(o == "success" || o == "unsuccessful" || o == "unstable" || o == "collision") << o;
    }
    double processed = 0, sorted = 0;
    for (const auto& c : r["details"]["cycles"]) {
      processed += c["processed"].get<double>();
      sorted += c["accepted"].get<double>() + c["unreachable"].get<double>() + c["in_collision"].get<double>() +
                c["no_path"].get<double>();
    }
    EXPECT_EQ(processed, sorted);
  }
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(Grasping, BoxGraspSucceedsWithoutFiringTheDetector) {
  const auto dir = fresh_dir("box");
  ASSERT_EQ(run_cli({"run", (kScenarios / "scripted_grasp" / "box_top_grasp.yaml").string(), "--out", dir.string(),
                     "--trials", "1"}),
            0);
  const auto r = records(dir / "trials.jsonl").at(0);
  const auto& att = r["details"]["attempt"];
  EXPECT_EQ(att["outcome"], "success");
  EXPECT_EQ(att["early_failure"], "none");
  // The fingers hold the 50 mm box at home.
  EXPECT_NEAR(att["finger_home_m"].get<double>(), 0.050, 0.003);
  // The arm's own acceleration peaks stay below L_force and L_torque (thesis Fig. 6.3).
  EXPECT_LT(att["detector_max_force_n"].get<double>(), 15.0);
  EXPECT_LT(att["detector_max_torque_nm"].get<double>(), 0.5);
  EXPECT_EQ(r["metrics"]["object_lifted_truth"].get<double>(), 1.0);
  fs::remove_all(dir);
}

TEST(Grasping, TooLowGraspIsStoppedByTheFtSensorAndBacksOff) {
  const auto dir = fresh_dir("low");
  ASSERT_EQ(run_cli({"run", (kScenarios / "scripted_grasp" / "box_grasp_3cm_too_low.yaml").string(), "--out",
                     dir.string(), "--trials", "1"}),
            0);
  const auto r = records(dir / "trials.jsonl").at(0);
  const auto& att = r["details"]["attempt"];
  EXPECT_EQ(att["outcome"], "collision");
  EXPECT_EQ(att["early_failure"], "R_fe");
  EXPECT_GT(att["detector_max_force_n"].get<double>(), 15.0);
  // Back at home (TCP 0.56 m above the floor), fingers still open.
  EXPECT_GT(r["metrics"]["final_tcp_height_m"].get<double>(), 0.5);
  EXPECT_NEAR(att["finger_home_m"].get<double>(), 0.068, 0.002);
  // It stopped before the sensor's overload limits (thesis Table 6.1).
  for (const auto& e : r["events"]) EXPECT_NE(e["type"], "ft_overload");
  fs::remove_all(dir);
}

TEST(Grasping, HeavyBlockIsNeverASuccess) {
  const auto dir = fresh_dir("heavy");
  ASSERT_EQ(run_cli({"run", (kScenarios / "scripted_grasp" / "heavy_block.yaml").string(), "--out", dir.string(),
                     "--trials", "2"}),
            0);
  for (const auto& r : records(dir / "trials.jsonl")) {
    const std::string o = r["details"]["attempt"]["outcome"];
    EXPECT_TRUE(o == "unstable" || o == "unsuccessful") << o;
  }
  fs::remove_all(dir);
}

namespace {

json only_attempt(const fs::path& scenario, const std::string& dir_name, const std::string& robot = "") {
  const auto dir = fresh_dir(dir_name);
  fs::path file = scenario;
  if (!robot.empty()) {  // the same scenario on another robot bundle, without its expectations
    std::ifstream in(scenario);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = text.find("robot: rx60_pg70_tactile");
    EXPECT_NE(at, std::string::npos);
    text.replace(at, std::string("robot: rx60_pg70_tactile").size(), "robot: " + robot);
    text = text.substr(0, text.find("\nexpect:") + 1);
    file = dir.parent_path() / (dir_name + ".yaml");
    std::ofstream(file) << text;
  }
  EXPECT_EQ(run_cli({"run", file.string(), "--out", dir.string(), "--trials", "1"}), 0);
  const auto r = records(dir / "trials.jsonl").at(0);
  fs::remove_all(dir);
  return r;
}

}  // namespace

// [A] §5: the EGA4-type grasp fails when, positioned and opened, its fingers'
// side tactile sensors feel nothing (R_fc).
TEST(Grasping, OpeningInsideAMugTouchesTheSideArrays) {
  const auto r = only_attempt(kScenarios / "scripted_grasp" / "opening_inside_mug_tactile.yaml", "rfc_mug");
  const auto& att = r["details"]["attempt"];
  EXPECT_EQ(att["side_contact"], true);
  EXPECT_GT(att["side_force_n"].get<double>(), 1.0);
  EXPECT_EQ(att["early_failure"], "none");
  EXPECT_EQ(att["outcome"], "success");
  // Held against the inner wall: neither closed nor fully open.
  EXPECT_GT(att["finger_after_grasp_m"].get<double>(), 0.005);
  EXPECT_LT(att["finger_after_grasp_m"].get<double>(), 0.060);
}

TEST(Grasping, OpeningInFreeAirIsTheSideContactFailure) {
  const auto r = only_attempt(kScenarios / "scripted_grasp" / "opening_in_air_tactile.yaml", "rfc_air");
  const auto& att = r["details"]["attempt"];
  EXPECT_EQ(att["side_contact"], false);
  EXPECT_EQ(att["side_force_n"].get<double>(), 0.0);
  EXPECT_EQ(att["early_failure"], "R_fc");
  EXPECT_EQ(att["outcome"], "unsuccessful");
  EXPECT_EQ(r["metrics"]["early_failure_R_fc"].get<double>(), 1.0);
}

TEST(Grasping, WithoutSideArraysOnlyTheFingerDistanceTells) {
  // The plain fingers cannot measure R_fc: the same free-air opening is R_fh,
  // and inside the mug the record claims no side contact either way.
  const auto air = only_attempt(kScenarios / "scripted_grasp" / "opening_in_air_tactile.yaml", "rfc_air_plain", "rx60_pg70");
  EXPECT_FALSE(air["details"]["attempt"].contains("side_contact"));
  EXPECT_EQ(air["details"]["attempt"]["early_failure"], "R_fh");
  const auto mug = only_attempt(kScenarios / "scripted_grasp" / "opening_inside_mug_tactile.yaml", "rfc_mug_plain", "rx60_pg70");
  EXPECT_FALSE(mug["details"]["attempt"].contains("side_contact"));
  EXPECT_EQ(mug["details"]["attempt"]["early_failure"], "none");
}

// [B] §3.2 leaves the brim grasp's depth h to the scene: on the closed can the
// inner finger meets the lid 4 mm under the rim, long before h = 2 cm. With the
// approach stopped at the first touch the grasp holds; at the fixed depth it
// is the F/T collision stop.
TEST(Grasping, BrimGraspOnAClosedCanStopsAtTheLidAndHolds) {
  const auto touch = only_attempt(kScenarios / "scripted_grasp" / "closed_can_brim_touch.yaml", "can_touch");
  const auto& att = touch["details"]["attempt"];
  EXPECT_EQ(att["outcome"], "success");
  EXPECT_EQ(att["stopped_at_touch"], true);
  // Stopped 16 mm short of h (the lid's 4 mm, give or take the backoff and the
  // foam), below the detector's limits.
  EXPECT_NEAR(att["touch_short_of_grasp_m"].get<double>(), 0.016 + 0.0015, 0.003);
  EXPECT_LT(att["detector_max_force_n"].get<double>(), 15.0);
  EXPECT_EQ(touch["metrics"]["object_lifted_truth"].get<double>(), 1.0);

  const auto fixed = only_attempt(kScenarios / "scripted_grasp" / "closed_can_brim_fixed.yaml", "can_fixed");
  EXPECT_EQ(fixed["details"]["attempt"]["outcome"], "collision");
  EXPECT_EQ(fixed["details"]["attempt"]["collision_phase"], "tool_line");
  EXPECT_FALSE(fixed["details"]["attempt"].contains("stopped_at_touch"));
}
