// An external strategy through a scenario (experiment: grasp): a process that
// misbehaves in trial 1 of 3 costs that trial alone (status strategy_error,
// its message in the record), trials 0 and 2 are the same with any --jobs,
// and the run ends with exit 1 (an errored trial counts, issue 26). A command that cannot work is bad input: exit 2
// before any trial, naming the file, the line and the field.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "core/paths.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path kData = fs::path(OACBENCH_TEST_DATA) / "strategies";
const std::string kScenario = (kData / "misbehaves_in_trial_1.yaml").string();

// trials.jsonl without wall times, in trial order (workers finish in any order).
std::vector<json> trials_of(const fs::path& run) {
  auto out = oac::test::records(run / "trials.jsonl", true);
  std::sort(out.begin(), out.end(), [](const json& a, const json& b) { return a["trial"] < b["trial"]; });
  return out;
}

}  // namespace

TEST(ExternalStrategyCli, MisbehaviourInTrialOneCostsThatTrialAlone) {
  const fs::path one = oac::test::fresh_dir("external", "jobs1");
  const auto r = oac::test::run_cli_captured({"run", kScenario, "--out", one.string(), "-j", "1"});
  ASSERT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("ERRORED 1 of 3 trials"), std::string::npos) << r.output;
  const auto trials = trials_of(one);
  ASSERT_EQ(trials.size(), 3u);
  EXPECT_EQ(trials[0]["status"], "ok");
  EXPECT_EQ(trials[1]["status"], "strategy_error");
  EXPECT_EQ(trials[2]["status"], "ok");
  EXPECT_NE(trials[1]["message"].get<std::string>().find(
                "external strategy 'misbehaves_in_trial_1' answered observe (trial 1, cycle 0, batch 0) with a line "
                "that is not JSON: this is not JSON"),
            std::string::npos)
      << trials[1]["message"];
  for (int t : {0, 2}) {
    const json& details = trials[t]["details"];
    // The record names the strategy by its hello, with its version.
    EXPECT_EQ(details["strategy"]["name"], "external:misbehaves_in_trial_1") << "trial " << t;
    EXPECT_EQ(details["strategy"]["version"], "0.3");
    EXPECT_EQ(details["strategy_details"]["hello"]["name"], "misbehaves_in_trial_1");
    ASSERT_EQ(details["attempts"].size(), 1u) << "trial " << t;
    EXPECT_EQ(details["attempts"][0]["strategy"], "external:misbehaves_in_trial_1");
    EXPECT_EQ(trials[t]["metrics"]["attempts"], 1.0);
  }
  // One process for trials 0 and 1, a fresh one after the error that served
  // trial 2 to its end; the first was told trial 0's outcome.
  const std::string log = oac::read_text_file(one / "strategy_stderr" / "worker0.log");
  std::size_t starts = 0;
  for (std::size_t at = log.find("started\n"); at != std::string::npos; at = log.find("started\n", at + 1)) ++starts;
  EXPECT_EQ(starts, 2u) << log;
  EXPECT_LT(log.find("trial 1: observe"), log.rfind("started"));
  EXPECT_LT(log.rfind("started"), log.find("trial 2: begin_trial"));
  EXPECT_NE(log.find("trial 0: outcome "), std::string::npos) << log;
  EXPECT_NE(log.find("trial 2: end_trial"), std::string::npos) << log;
  EXPECT_EQ(log.find("trial 1: end_trial"), std::string::npos) << log;

  // With two workers the processes see other trials, and the records are the
  // same: this strategy's answers depend on the trial alone.
  const fs::path two = oac::test::fresh_dir("external", "jobs2");
  const auto r2 = oac::test::run_cli_captured({"run", kScenario, "--out", two.string(), "-j", "2"});
  ASSERT_EQ(r2.exit_code, 1) << r2.output;
  const auto trials2 = trials_of(two);
  ASSERT_EQ(trials2.size(), 3u);
  for (int t = 0; t < 3; ++t) EXPECT_EQ(trials2[t], trials[t]) << "trial " << t;
}

TEST(ExternalStrategyCli, ACommandThatCannotWorkIsBadInputBeforeAnyTrial) {
  const fs::path dir = oac::test::fresh_dir("external", "bad_command");
  fs::create_directories(dir);
  std::string text = oac::read_text_file(kScenario);
  const std::string from = "misbehaves_in_trial_1.py";
  text.replace(text.find(from), from.size(), "misbehaves_in_trail_1.py");
  const fs::path scenario = dir / "typo.yaml";
  std::ofstream(scenario) << text;
  const auto r = oac::test::run_cli_stderr({"run", scenario.string(), "--out", (dir / "run").string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(scenario.string() + ":6"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("strategy.external"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no script 'misbehaves_in_trail_1.py'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "run" / "trials.jsonl"));
}
