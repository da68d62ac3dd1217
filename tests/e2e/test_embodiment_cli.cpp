// Temporary embodiment ([G] §4.1) end to end through the CLI: the body image
// learned on the rendered cell, the cup pushed, the spoon taken and let go
// (the body image on synthetic primitives: tests/unit/embodiment/).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace fs = std::filesystem;

namespace {

nlohmann::json run_short(const std::string& name, const std::vector<std::pair<std::string, std::string>>& params) {
  const fs::path dir = oac::test::fresh_dir("embodiment", name);
  fs::create_directories(dir);
  std::ifstream in(fs::path(OACBENCH_TEST_DATA) / "embodiment" / "short.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& [key, value] : params) {  // replace the key's line, or add it under params
    const std::string line = "  " + key + ": " + value + "\n";
    const auto at = text.find("  " + key + ":");
    if (at != std::string::npos) text.replace(at, text.find('\n', at) - at + 1, line);
    else text.insert(text.find("params:\n") + 8, line);
  }
  std::ofstream(dir / "s.yaml") << text;
  EXPECT_EQ(oac::test::run_cli({"run", (dir / "s.yaml").string(), "--out", (dir / "out").string()}), 0);
  const auto records = oac::test::records(dir / "out" / "trials.jsonl", true);
  fs::remove_all(dir);
  return records.empty() ? nlohmann::json() : records[0];
}

}  // namespace

// On the rendered cell: the body image from the stereo pair's primitives and
// the robot's joints; the truth (what each primitive lies on) only scores.
TEST(TemporaryEmbodiment, TheRobotLearnsItsBodyPushesTheCupTakesTheSpoonPushesWithItAndLetsItGo) {
  const auto r = run_short("full", {});
  ASSERT_EQ(r["status"], "ok");
  const auto& m = r["metrics"];
  EXPECT_GT(m["body_points_learned"].get<double>(), 5);
  EXPECT_GT(m["gripper_body_fraction"].get<double>(), 0.4);
  EXPECT_LT(m["false_body_fraction"].get<double>(), 0.02);
  // The drifting box was seen beside the gripper, and never became body.
  EXPECT_GT(m["drifting_primitives"].get<double>(), 20);
  EXPECT_LT(m["drifting_body_fraction"].get<double>(), 0.02);
  // The upside-down cup: the reflex's grasp fails (felt), so it is pushed.
  EXPECT_EQ(m["first_grasp_success"].get<double>(), 0.0);
  EXPECT_GE(r["details"]["first_newcomer"]["attempts"].size(), 1u);
  EXPECT_EQ(m["pushed_after_failed_grasp"].get<double>(), 1.0);
  // The reflex chose the spoon's grasp from its primitives ([A]'s EGAs) and
  // the fingers felt it held.
  const auto& tool = r["details"]["tool_grasp"];
  EXPECT_EQ(tool["mode"], "reflex");
  ASSERT_GE(tool["reflex"]["attempts"].size(), 1u);
  EXPECT_EQ(tool["reflex"]["attempts"].back()["outcome"], "success");
  EXPECT_EQ(tool["reflex"]["attempts"].back()["ega"].get<std::string>().rfind("EGA", 0), 0u);
  EXPECT_EQ(m["tool_held"].get<double>(), 1.0);
  EXPECT_GT(m["tool_integrated_fraction_final"].get<double>(), 0.5);
  EXPECT_GT(m["tool_integration_time_s"].get<double>(), 0.0);
  // The push with the tool's end moved the newcomer, and only the tool touched it.
  EXPECT_EQ(m["tool_push_success"].get<double>(), 1.0);
  EXPECT_EQ(r["details"]["push"]["gripper_touched"], false);
  EXPECT_GT(m["deintegration_time_s"].get<double>(), 0.0);
  // Boredom let the spoon go: not before the push, and only after
  // boredom_threshold (5) moves in a row that the body image predicted.
  EXPECT_EQ(m["tool_pushes"].get<double>(), 1.0);
  EXPECT_EQ(m["released_by_boredom"].get<double>(), 1.0);
  EXPECT_GE(m["moves_after_push_to_boredom"].get<double>(), 5.0);
  const auto& frames = r["details"]["frames"];
  const int fired = r["details"]["boredom"]["fired_at_frame"].get<int>();
  ASSERT_GE(fired, 5);
  for (int k = fired - 4; k <= fired; ++k) {
    EXPECT_EQ(frames[k]["boredom_reason"], "predicted") << k;
    EXPECT_LT(frames[k]["unpredictability"].get<double>(), 0.25) << k;
    EXPECT_EQ(frames[k]["boredom_b"].get<int>(), k - fired + 5) << k;
  }
  // While the spoon was still joining the body image, its moves surprised:
  // the first holding move predicted little.
  for (const auto& f : frames)
    if (f["phase"] == "holding") {
      EXPECT_GT(f["unpredictability"].get<double>(), 0.5);
      break;
    }
  EXPECT_EQ(frames[fired + 1]["phase"], "released");
}

TEST(TemporaryEmbodiment, AnArmThatDoesNotMoveLearnsNoBody) {
  const auto r = run_short("still", {{"learn_by_moving", "false"}, {"max_holding_moves", "0"}, {"after_frames", "0"},
                                     {"newcomer", "\"\""}, {"first_newcomer", "\"\""}});
  ASSERT_EQ(r["status"], "ok");
  EXPECT_EQ(r["metrics"]["body_points_learned"].get<double>(), 0.0);
  EXPECT_EQ(r["metrics"]["gripper_body_fraction"].get<double>(), 0.0);
}
