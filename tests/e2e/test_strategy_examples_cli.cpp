// The strategies that bring grasps from outside the tree, end to end through
// the command line: a grasp file replayed and scored in physics, its bad
// lines refused before any trial, and the Python examples of
// examples/strategies/ run as external strategies through the harness.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_run.hpp"
#include "core/paths.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path kSource = fs::path(OACBENCH_SOURCE_DIR);
const fs::path kGraspScenarios = kSource / "scenarios" / "grasp";

fs::path fresh_dir(const std::string& name) { return oac::test::fresh_dir("strategy_examples", name); }
std::vector<json> records(const fs::path& dir) { return oac::test::records(dir / "trials.jsonl", true); }

std::vector<std::string> labels_and_outcomes(const json& record) {
  std::vector<std::string> out;
  for (const auto& a : record["details"]["attempts"])
    out.push_back(a["label"].get<std::string>() + ":" + a["outcome"].get<std::string>());
  return out;
}

// The grasp-file scenario and its file copied to `dir`, the file's lines
// changed by `edit`.
fs::path copy_grasp_file_scenario(const fs::path& dir, const std::function<void(std::string&)>& edit) {
  fs::create_directories(dir);
  fs::copy_file(kGraspScenarios / "grasps_file_tea_box.yaml", dir / "grasps_file_tea_box.yaml");
  std::string text = oac::read_text_file(kGraspScenarios / "tea_box_grasps.jsonl");
  edit(text);
  std::ofstream(dir / "tea_box_grasps.jsonl") << text;
  return dir / "grasps_file_tea_box.yaml";
}

}  // namespace

TEST(GraspsFile, SavedGraspsAreExecutedAndScoredTrialByTrial) {
  const auto dir = fresh_dir("replay");
  ASSERT_EQ(oac::test::run_cli({"run", (kGraspScenarios / "grasps_file_tea_box.yaml").string(), "--out", dir.string(),
                                "--jobs", "2"}),
            0);
  const auto r = records(dir);
  ASSERT_EQ(r.size(), 3u);
  for (const auto& record : r) {
    EXPECT_EQ(record["status"], "ok");
    EXPECT_EQ(record["details"]["strategy"]["name"], "grasps_file");
    EXPECT_EQ(record["details"]["strategy"]["version"], "1");
    EXPECT_EQ(record["details"]["strategy_details"]["grasps_file"], "tea_box_grasps.jsonl");
  }
  // Trial 0: the vertical grasp lifts the box; the next cycle has no entry.
  EXPECT_EQ(labels_and_outcomes(r[0]), (std::vector<std::string>{"top:success"}));
  EXPECT_EQ(r[0]["details"]["attempts"][0]["rank"], 0);
  EXPECT_EQ(r[0]["details"]["attempts"][0]["strategy"], "grasps_file");
  // Trial 1: the skewed rotation is counted invalid, the low grasp is stopped
  // by the F/T detector, the good one lifts the box: ranks as in the file.
  EXPECT_EQ(r[1]["metrics"]["invalid_grasps"], 1.0);
  EXPECT_EQ(labels_and_outcomes(r[1]), (std::vector<std::string>{"too_low:collision", "top:success"}));
  EXPECT_EQ(r[1]["details"]["attempts"][0]["rank"], 1);
  EXPECT_EQ(r[1]["details"]["attempts"][1]["rank"], 2);
  EXPECT_EQ(r[1]["details"]["attempts"][1]["score"], 0.4);
  // Trial 2: no entry, nothing proposed, nothing tried.
  EXPECT_EQ(r[2]["metrics"]["attempts"], 0.0);
  EXPECT_EQ(r[2]["metrics"]["hypotheses_generated"], 0.0);
  fs::remove_all(dir);
}

TEST(GraspsFile, ABadLineIsBadInputNamingItsLineAndFieldBeforeAnyTrial) {
  const auto dir = fresh_dir("bad_line");
  // Trial 1's entry (line 6) loses a rotation row of its third grasp.
  const fs::path scenario = copy_grasp_file_scenario(dir / "in", [](std::string& text) {
    const std::string good_last = R"("rotation": [[0, 1, 0], [1, 0, 0], [0, 0, -1]], "grasp_type": "closing", "opening": 0.068, "score": 0.4)";
    const auto at = text.find(good_last);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, good_last.size(), R"("rotation": [[0, 1, 0], [1, 0, 0]], "grasp_type": "closing", "opening": 0.068, "score": 0.4)");
  });
  const auto result = oac::test::run_cli_stderr({"run", scenario.string(), "--out", (dir / "out").string()});
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("tea_box_grasps.jsonl:6: grasps[2].rotation: is not three rows of three numbers"),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "trials.jsonl"));  // no trial ran
  // `validate` says the same.
  EXPECT_EQ(oac::test::run_cli({"validate", scenario.string()}), 2);
  fs::remove_all(dir);
}

TEST(GraspsFile, AMissingFileIsTheScenariosErrorAtItsStrategyLine) {
  const auto dir = fresh_dir("missing");
  const fs::path scenario = copy_grasp_file_scenario(dir, [](std::string&) {});
  fs::remove(dir / "tea_box_grasps.jsonl");
  const auto result = oac::test::run_cli_stderr({"validate", scenario.string()});
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("grasps_file_tea_box.yaml:8: strategy.grasps_file: no grasp file"), std::string::npos)
      << result.output;
  fs::remove_all(dir);
}

TEST(ExampleStrategies, TopDownStereoGraspsTheTeaBoxFromThePairAlone) {
  const auto dir = fresh_dir("top_down");
  ASSERT_EQ(oac::test::run_cli({"run", (kGraspScenarios / "external_top_down.yaml").string(), "--out", dir.string(),
                                "--trials", "1"}),
            0);
  const auto r = records(dir);
  ASSERT_EQ(r.size(), 1u);
  const json& record = r[0];
  EXPECT_EQ(record["status"], "ok") << record.dump();
  // The record names the strategy (as its hello names itself) and its version,
  // and says it saw what the robot senses, nothing more.
  EXPECT_EQ(record["details"]["strategy"]["name"], "external:top_down_stereo");
  EXPECT_EQ(record["details"]["strategy"]["version"], "1");
  EXPECT_EQ(record["details"]["strategy"]["observation"], "sensors");
  ASSERT_GE(record["metrics"]["attempts"].get<double>(), 1.0);
  EXPECT_EQ(record["metrics"]["successful"], 1.0);
  const json& first = record["details"]["attempts"][0];
  EXPECT_EQ(first["strategy"], "external:top_down_stereo");
  EXPECT_EQ(first["strategy_version"], "1");
  EXPECT_EQ(first["label"], "top");
  // Its stderr is kept in the run folder.
  bool logged = false;
  for (const auto& e : fs::directory_iterator(dir / "strategy_stderr"))
    logged = logged || oac::read_text_file(e.path()).find("trial 0 cycle 0:") != std::string::npos;
  EXPECT_TRUE(logged);
  fs::remove_all(dir);
}

TEST(ExampleStrategies, RandomGraspsGiveTheSameTrialsWithAnyJobsAndShards) {
  const auto dir = fresh_dir("random_jobs");
  const std::string file = (fs::path(OACBENCH_TEST_DATA) / "examples" / "random_grasps_small.yaml").string();
  ASSERT_EQ(oac::test::run_cli({"run", file, "--out", (dir / "jobs1").string(), "--jobs", "1"}), 0);
  ASSERT_EQ(oac::test::run_cli({"run", file, "--out", (dir / "jobs2").string(), "--jobs", "2"}), 0);
  for (int k = 0; k < 2; ++k)
    ASSERT_EQ(oac::test::run_cli({"run", file, "--out", (dir / ("shard" + std::to_string(k))).string(), "--shard",
                                  std::to_string(k) + "/2", "--jobs", "1"}),
              0);
  ASSERT_EQ(oac::test::run_cli({"merge", (dir / "shard1").string(), (dir / "shard0").string(), "--out",
                                (dir / "merged").string()}),
            0);
  const auto one = records(dir / "jobs1"), two = records(dir / "jobs2"), merged = records(dir / "merged");
  ASSERT_EQ(one.size(), 4u);
  EXPECT_EQ(two, one);
  EXPECT_EQ(merged, one);
  for (const auto& record : one) {
    EXPECT_EQ(record["status"], "ok") << record.dump();
    EXPECT_EQ(record["details"]["strategy"]["name"], "external:random_grasps");
    EXPECT_EQ(record["metrics"]["attempts"], 2.0);
    for (const auto& a : record["details"]["attempts"]) EXPECT_EQ(a["label"], "random");
  }
  // Different trials draw different grasps (the seed is the trial's own).
  EXPECT_NE(one[0]["details"]["attempts"][0]["tcp_m"], one[1]["details"]["attempts"][0]["tcp_m"]);
  fs::remove_all(dir);
}
