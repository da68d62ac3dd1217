// A run says what it did, through the CLI: the summary line of a grasping run
// shows its attempts and successes (and its errored trials), a run whose
// trials made no attempt warns with the cause read from the trials' own cycle
// counts (summary.json "warnings"), and a failed expectation quotes that cause.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "core/paths.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string data(const std::string& dir, const std::string& name) {
  return (fs::path(OACBENCH_TEST_DATA) / dir / name).string();
}

// The cause as the trial's own records give it: its cycle counts, summed.
std::string expected_cause(const std::vector<json>& trials) {
  int generated = 0, unreachable = 0, in_collision = 0;
  for (const auto& t : trials)
    for (const auto& c : t["details"]["cycles"]) {
      generated += c["generated"].get<int>();
      unreachable += c["unreachable"].get<int>();
      in_collision += c["in_collision"].get<int>();
    }
  return "all " + std::to_string(generated) + " hypotheses rejected (" + std::to_string(unreachable) + " unreachable, " +
         std::to_string(in_collision) + " in collision)";
}

}  // namespace

// The case: a reflex run whose every hypothesis was rejected exits 0,
// but says so on its summary line and in summary.json.
TEST(RunDiagnosis, ZeroAttemptRunWarnsWithTheCauseFromItsCycleCounts) {
  const auto dir = oac::test::fresh_dir("diagnosis", "zero");
  const auto r = oac::test::run_cli_captured({"run", data("reflex", "no_attempt_wide_rig.yaml"), "--out", dir.string(), "-j", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto trials = oac::test::records(dir / "trials.jsonl", true);
  ASSERT_EQ(trials.size(), 1u);
  ASSERT_EQ(trials[0]["metrics"]["attempts"].get<double>(), 0.0) << "the scene no longer makes a zero-attempt run";
  const std::string cause = expected_cause(trials);
  EXPECT_NE(r.output.find("attempts 0, successful 0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("warning: the trial made no grasp attempt: " + cause), std::string::npos) << r.output;

  const json summary = json::parse(oac::read_text_file(dir / "summary.json"));
  ASSERT_EQ(summary["warnings"].size(), 1u) << summary["warnings"].dump();
  EXPECT_EQ(summary["warnings"][0], "the trial made no grasp attempt: " + cause);
  EXPECT_EQ(summary["totals"]["attempts"].get<double>(), 0.0);
  // The existing fields stay.
  for (const char* key : {"scenario", "experiment", "trials", "trials_ok", "metrics", "expect", "all_expectations_pass"})
    EXPECT_TRUE(summary.contains(key)) << key;
  fs::remove_all(dir);
}

TEST(RunDiagnosis, FailedAttemptsExpectationNamesTheCause) {
  const auto dir = oac::test::fresh_dir("diagnosis", "expected");
  const auto r = oac::test::run_cli_captured({"run", data("reflex", "no_attempt_expected.yaml"), "--out", dir.string(), "-j", "1"});
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const std::string cause = "the trial made no grasp attempt: " + expected_cause(oac::test::records(dir / "trials.jsonl", true));
  EXPECT_NE(r.output.find("FAILED attempts mean = 0.0 (bound 1.0..inf): " + cause), std::string::npos) << r.output;
  const json summary = json::parse(oac::read_text_file(dir / "summary.json"));
  ASSERT_EQ(summary["expect"].size(), 1u);
  EXPECT_EQ(summary["expect"][0]["cause"], cause);
  fs::remove_all(dir);
}

// Without `cameras:` the reflex gets the grasping rig, sees the same scene
// and attempts; the summary line adds up the trials' attempts and successes.
TEST(RunDiagnosis, SummaryLineShowsAttemptsAndSuccessesOfTheTrials) {
  const auto dir = oac::test::fresh_dir("diagnosis", "default_rig");
  const auto r = oac::test::run_cli_captured({"run", data("reflex", "default_rig.yaml"), "--out", dir.string(), "-j", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  double attempts = 0, successful = 0;
  const auto trials = oac::test::records(dir / "trials.jsonl", true);
  ASSERT_EQ(trials.size(), 2u);
  for (const auto& t : trials) {
    attempts += t["metrics"]["attempts"].get<double>();
    successful += t["metrics"]["successful"].get<double>();
  }
  EXPECT_GT(attempts, 0.0);
  char expected[64];
  std::snprintf(expected, sizeof expected, "attempts %g, successful %g", attempts, successful);
  EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("warning:"), std::string::npos) << r.output;
  const json summary = json::parse(oac::read_text_file(dir / "summary.json"));
  EXPECT_EQ(summary["totals"]["attempts"].get<double>(), attempts);
  EXPECT_EQ(summary["totals"]["successful"].get<double>(), successful);
  EXPECT_TRUE(summary["warnings"].empty());
  fs::remove_all(dir);
}

// A trial that ended in an error shows on the summary line, beside ok and
// sim_error, so a run that did nothing cannot look clean there.
TEST(RunDiagnosis, SummaryLineCountsErroredTrials) {
  const auto dir = oac::test::fresh_dir("diagnosis", "errored");
  const auto r = oac::test::run_cli_captured({"run", data("harness", "scripted_missing_object.yaml"), "--out", dir.string()});
  EXPECT_NE(r.output.find("ok   0 sim_error  0 error 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no object named 'cc'"), std::string::npos) << r.output;
  // A clean run keeps the line's columns: no error column.
  const auto clean = oac::test::fresh_dir("diagnosis", "clean");
  const auto c = oac::test::run_cli_captured({"run", data("harness", "settle_small.yaml"), "--out", clean.string(), "--trials", "1"});
  EXPECT_EQ(c.output.find(" error "), std::string::npos) << c.output;
  fs::remove_all(dir);
  fs::remove_all(clean);
}
