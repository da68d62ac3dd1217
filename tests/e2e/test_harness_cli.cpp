// The harness contracts through the CLI on a real experiment (settle):
// determinism across --jobs, SIGKILL, SIGINT and SIGTERM then --resume, the
// exit codes, and no output for bad input. The runner's own contracts, on a
// fake experiment, are in tests/unit/harness/test_runner.cpp.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "cli_run.hpp"
#include "core/paths.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

extern char** environ;

namespace {

const fs::path kData = fs::path(OACBENCH_TEST_DATA) / "harness";

fs::path fresh_dir(const std::string& name) { return oac::test::fresh_dir("harness", name); }

using oac::test::run_cli;

// trials.jsonl with the wall-clock fields removed, one record per line.
std::vector<json> records_without_wall_time(const fs::path& file) { return oac::test::records(file, false); }

// Starts a command in the background with its output discarded; returns its pid (-1 on failure).
pid_t spawn_quietly(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

int count_lines(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) ++n;
  return n;
}

}  // namespace

TEST(Harness, SameSeedSameTrialsForAnyJobs) {
  const auto a = fresh_dir("jobs1"), b = fresh_dir("jobs2");
  ASSERT_EQ(run_cli({"run", (kData / "settle_small.yaml").string(), "--out", a.string(), "--jobs", "1", "--trials", "4"}), 0);
  ASSERT_EQ(run_cli({"run", (kData / "settle_small.yaml").string(), "--out", b.string(), "--jobs", "2", "--trials", "4"}), 0);
  const auto ra = records_without_wall_time(a / "trials.jsonl");
  const auto rb = records_without_wall_time(b / "trials.jsonl");
  ASSERT_EQ(ra.size(), 4u);
  EXPECT_EQ(ra, rb);
  // Byte-identical once the wall_* fields are gone, with trials in order.
  for (std::size_t i = 0; i < ra.size(); ++i) {
    EXPECT_EQ(ra[i]["trial"].get<int>(), static_cast<int>(i));
    EXPECT_EQ(ra[i].dump(), rb[i].dump());
  }
  // Different trials really are different scenes.
  EXPECT_NE(ra[0]["metrics"].dump(), ra[1]["metrics"].dump());
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(Harness, SigkillThenResumeEqualsUninterruptedRun) {
  const auto full = fresh_dir("full"), killed = fresh_dir("killed");
  const std::string scenario = (kData / "settle_small.yaml").string();
  ASSERT_EQ(run_cli({"run", scenario, "--out", full.string(), "--jobs", "2"}), 0);

  // Start the same run, SIGKILL it once some (not all) trials are on disk.
  std::vector<std::string> args = {OACBENCH_BINARY, "run", scenario, "--out", killed.string(), "--jobs", "2"};
  const pid_t pid = spawn_quietly(args);
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (count_lines(killed / "trials.jsonl") < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
  const int kept = count_lines(killed / "trials.jsonl");
  ASSERT_GE(kept, 2);
  ASSERT_LT(kept, 6);
  EXPECT_FALSE(fs::exists(killed / "summary.json"));
  // Every kept line is a whole record.
  for (const auto& r : records_without_wall_time(killed / "trials.jsonl")) EXPECT_EQ(r["status"], "ok");

  ASSERT_EQ(run_cli({"run", scenario, "--out", killed.string(), "--jobs", "2", "--resume"}), 0);
  EXPECT_EQ(records_without_wall_time(full / "trials.jsonl"), records_without_wall_time(killed / "trials.jsonl"));
  EXPECT_TRUE(fs::exists(killed / "summary.json"));
  fs::remove_all(full);
  fs::remove_all(killed);
}

// SIGINT and SIGTERM stop the run after the trials in progress: exit 130, only
// whole lines, no summary; --resume then completes it.
class HarnessSignal : public ::testing::TestWithParam<int> {};

TEST_P(HarnessSignal, InterruptKeepsFinishedTrialsAndResumes) {
  const int sig = GetParam();
  const auto full = fresh_dir("sig_full_" + std::to_string(sig)), cut = fresh_dir("sig_cut_" + std::to_string(sig));
  const std::string scenario = (kData / "settle_small.yaml").string();
  ASSERT_EQ(run_cli({"run", scenario, "--out", full.string(), "--jobs", "1"}), 0);
  std::vector<std::string> args = {OACBENCH_BINARY, "run", scenario, "--out", cut.string(), "--jobs", "1"};
  const pid_t pid = spawn_quietly(args);
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (count_lines(cut / "trials.jsonl") < 1 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ::kill(pid, sig);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const int kept = count_lines(cut / "trials.jsonl");
  EXPECT_GE(kept, 1);
  EXPECT_LT(kept, 6);
  EXPECT_FALSE(fs::exists(cut / "summary.json"));
  for (const auto& r : records_without_wall_time(cut / "trials.jsonl")) EXPECT_EQ(r["status"], "ok");
  ASSERT_EQ(run_cli({"run", scenario, "--out", cut.string(), "--jobs", "1", "--resume"}), 0);
  EXPECT_EQ(records_without_wall_time(full / "trials.jsonl"), records_without_wall_time(cut / "trials.jsonl"));
  fs::remove_all(full);
  fs::remove_all(cut);
}

INSTANTIATE_TEST_SUITE_P(Signals, HarnessSignal, ::testing::Values(SIGINT, SIGTERM));

TEST(Harness, RenderWritesAStereoSequenceWithItsCalibration) {
  const auto dir = fresh_dir("render");
  ASSERT_EQ(run_cli({"render", (kData / "settle_small.yaml").string(), "--out", dir.string(), "--frames", "3",
                     "--every", "0.05"}),
            0);
  const fs::path frames = dir / "trial0000";
  for (int k = 0; k < 3; ++k)
    for (const char* side : {"left", "right"}) {
      char name[64];
      std::snprintf(name, sizeof name, "frame%05d_%s.png", k, side);
      EXPECT_TRUE(fs::exists(frames / name)) << name;
    }
  EXPECT_FALSE(fs::exists(frames / "frame00003_left.png"));  // --frames is a budget
  const std::string calib = oac::read_text_file(frames / "calibration.yaml");
  EXPECT_NE(calib.find("K1"), std::string::npos);
  EXPECT_NE(calib.find("baseline"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Harness, ResumeOfAnotherRunIsRefused) {
  const auto dir = fresh_dir("other");
  const std::string scenario = (kData / "settle_small.yaml").string();
  ASSERT_EQ(run_cli({"run", scenario, "--out", dir.string(), "--trials", "1", "--seed", "5"}), 0);
  EXPECT_EQ(run_cli({"run", scenario, "--out", dir.string(), "--trials", "2", "--seed", "6", "--resume"}), 2);
  fs::remove_all(dir);
}

TEST(Harness, BadInputExitsTwoAndWritesNothing) {
  const auto dir = fresh_dir("bad");
  const auto run = oac::test::run_cli_stderr({"run", (kData / "bad_mass.yaml").string(), "--out", dir.string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir));
  const std::string& message = run.output;
  EXPECT_NE(message.find("bad_mass.yaml:5:"), std::string::npos) << message;
  EXPECT_NE(message.find("mass"), std::string::npos) << message;
  EXPECT_EQ(run_cli({"validate", (kData / "bad_mass.yaml").string()}), 2);
}

TEST(Harness, FailedExpectationExitsOne) {
  const auto dir = fresh_dir("impossible");
  EXPECT_EQ(run_cli({"run", (kData / "settle_impossible.yaml").string(), "--out", dir.string()}), 1);
  const json summary = json::parse(oac::read_text_file(dir / "summary.json"));
  EXPECT_FALSE(summary["all_expectations_pass"].get<bool>());
  ASSERT_EQ(summary["expect"].size(), 1u);
  EXPECT_FALSE(summary["expect"][0]["pass"].get<bool>());
  EXPECT_TRUE(summary["expect"][0]["value"].is_number());
  fs::remove_all(dir);
}

TEST(Harness, SummaryHasTheContractFields) {
  const auto dir = fresh_dir("summary");
  ASSERT_EQ(run_cli({"run", (kData / "settle_small.yaml").string(), "--out", dir.string(), "--trials", "2"}), 0);
  const json s = json::parse(oac::read_text_file(dir / "summary.json"));
  for (const char* key : {"scenario", "experiment", "seed", "trials", "params", "metrics", "expect", "timing", "versions"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s["trials"].get<int>(), 2);
  EXPECT_EQ(s["seed"].get<int>(), 11);
  // Every effective parameter, defaults included.
  EXPECT_EQ(s["params"]["max_settle_s"].get<double>(), 2.0);
  EXPECT_EQ(s["params"]["rest_linear_speed"].get<double>(), 0.005);
  for (const char* stat : {"mean", "std", "min", "max", "n"}) EXPECT_TRUE(s["metrics"]["at_rest_fraction"].contains(stat));
  EXPECT_GT(s["timing"]["sim_seconds"].get<double>(), 0.0);
  EXPECT_EQ(s["versions"]["mujoco"], OACBENCH_MUJOCO_VERSION);  // the pinned wheel (tools/requirements.txt)
  fs::remove_all(dir);
}

// Through the command line: every malformed file exits 2 with FILE:LINE: and
// writes no output folder (the sanitizer build runs this too).
TEST(Harness, EveryMalformedFileExitsTwoThroughTheCli) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(OACBENCH_TEST_DATA) / "scenarios")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("valid_full", 0) == 0 || name.rfind("minimal", 0) == 0 || name == "validate_params.yaml") continue;
    files.push_back(entry.path());
  }
  files.push_back(kData / "unknown_experiment.yaml");
  files.push_back(kData / "bad_mass.yaml");
  ASSERT_GT(files.size(), 30u);
  for (const auto& file : files) {
    const auto out = fresh_dir("malformed_out");
    const auto run = oac::test::run_cli_stderr({"run", file.string(), "--out", out.string()});
    EXPECT_EQ(run.exit_code, 2) << file;
    EXPECT_FALSE(fs::exists(out)) << file;
    const std::string& message = run.output;
    EXPECT_EQ(message.rfind(file.string() + ":", 0), 0u) << file << ": " << message;
    EXPECT_EQ(run_cli({"validate", file.string()}), 2) << file;
  }
  const std::string unknown =
      oac::test::run_cli_stderr({"validate", (kData / "unknown_experiment.yaml").string()}).output;
  EXPECT_NE(unknown.find("unknown_experiment.yaml:2: experiment:"), std::string::npos) << unknown;
}
