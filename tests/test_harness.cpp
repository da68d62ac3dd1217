// The harness contracts: determinism across --jobs, kill + --resume, sim_error
// trials that do not stop the run, exit codes, and no output for bad input.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <vector>

#include "app/commands.hpp"
#include "cli_run.hpp"
#include "core/paths.hpp"
#include "core/rng.hpp"
#include "harness/runner.hpp"
#include "harness/scenario.hpp"
#include "harness/trial_record.hpp"
#include "harness/trial_worker.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

extern char** environ;

namespace {

const fs::path kData = fs::path(OACBENCH_TEST_DATA) / "harness";

fs::path fresh_dir(const std::string& name) { return oac::test::fresh_dir("harness", name); }

using oac::test::run_cli;

// trials.jsonl with the wall-clock fields removed, one record per line.
std::vector<json> records_without_wall_time(const fs::path& file) {
  std::vector<json> out;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    json j = json::parse(line);
    for (auto it = j.begin(); it != j.end();)
      it = it.key().rfind("wall_", 0) == 0 ? j.erase(it) : std::next(it);
    out.push_back(j);
  }
  return out;
}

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

TEST(Harness, DifferentSeedGivesDifferentTrials) {
  const auto a = fresh_dir("seed1"), b = fresh_dir("seed2");
  ASSERT_EQ(run_cli({"run", (kData / "settle_small.yaml").string(), "--out", a.string(), "--trials", "1", "--seed", "1"}), 0);
  ASSERT_EQ(run_cli({"run", (kData / "settle_small.yaml").string(), "--out", b.string(), "--trials", "1", "--seed", "2"}), 0);
  EXPECT_NE(records_without_wall_time(a / "trials.jsonl"), records_without_wall_time(b / "trials.jsonl"));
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

TEST(Harness, ResumeTruncatesAHalfWrittenLine) {
  const auto full = fresh_dir("half_full"), cut = fresh_dir("half_cut");
  const std::string scenario = (kData / "settle_small.yaml").string();
  ASSERT_EQ(run_cli({"run", scenario, "--out", full.string(), "--trials", "3"}), 0);
  fs::create_directories(cut);
  // Two whole lines and half of the third, as a crash in the middle of a write would leave.
  std::ifstream in(full / "trials.jsonl");
  std::string l1, l2, l3;
  std::getline(in, l1);
  std::getline(in, l2);
  std::getline(in, l3);
  std::ofstream(cut / "trials.jsonl") << l1 << "\n" << l2 << "\n" << l3.substr(0, l3.size() / 2);
  ASSERT_EQ(run_cli({"run", scenario, "--out", cut.string(), "--trials", "3", "--resume"}), 0);
  EXPECT_EQ(records_without_wall_time(full / "trials.jsonl"), records_without_wall_time(cut / "trials.jsonl"));
  fs::remove_all(full);
  fs::remove_all(cut);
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

// A trial whose state blows up is recorded as sim_error and the others still run.
TEST(Harness, DivergingTrialIsSimErrorAndTheRunGoesOn) {
  oac::harness::Scenario s = oac::harness::load_scenario(kData / "settle_small.yaml");
  s.trials = 4;
  s.expect.clear();
  oac::harness::Experiment e;
  e.name = "diverge_on_odd_trials";
  e.metrics = {"steps"};
  e.run_trial = [](oac::harness::TrialContext& ctx) {
    mj_forward(ctx.model(), ctx.data);
    if (ctx.index % 2 == 1) {
      const int dof = ctx.workcell.object_dof.front();
      ctx.data->qvel[dof] = std::nan("");  // MuJoCo flags a bad qvel and resets
    }
    ctx.step(20);
    oac::harness::TrialResult r;
    r.metrics["steps"] = 20;
    return r;
  };
  oac::harness::Params params;
  oac::harness::RunOptions o;
  o.out = fresh_dir("diverge");
  o.jobs = 2;
  o.progress = false;
  const auto outcome = oac::harness::run_scenario(s, e, params, o);
  EXPECT_EQ(outcome.exit_code, 0);
  const auto records = records_without_wall_time(o.out / "trials.jsonl");
  ASSERT_EQ(records.size(), 4u);
  for (const auto& r : records) {
    if (r["trial"].get<int>() % 2 == 1) {
      EXPECT_EQ(r["status"], "sim_error");
      EXPECT_FALSE(r["message"].get<std::string>().empty());
    } else {
      EXPECT_EQ(r["status"], "ok");
    }
  }
  EXPECT_EQ(outcome.summary["trials_sim_error"].get<int>(), 2);
  EXPECT_EQ(outcome.summary["metrics"]["steps"]["n"].get<int>(), 2);
  fs::remove_all(o.out);
}

// A logic_error is a bug, not a trial outcome: the run stops with exit code
// 3 and a message naming the scenario and trial; the trials that finished
// before it stay in trials.jsonl.
TEST(Harness, LogicErrorInATrialStopsTheRunAsABug) {
  oac::harness::Scenario s = oac::harness::load_scenario(kData / "settle_small.yaml");
  s.trials = 3;
  s.expect.clear();
  oac::harness::Experiment e;
  e.name = "bug_in_trial_1";
  e.metrics = {"steps"};
  std::atomic<int> trials_started{0};
  e.run_trial = [&trials_started](oac::harness::TrialContext& ctx) {
    ++trials_started;
    if (ctx.index == 1) throw std::invalid_argument("parameter 'mass_kgg' is not declared by the experiment");
    ctx.step(5);
    oac::harness::TrialResult r;
    r.metrics["steps"] = 5;
    return r;
  };
  oac::harness::Params params;
  oac::harness::RunOptions o;
  o.out = fresh_dir("bug");
  o.jobs = 1;  // trial order is fixed, so trial 2 must never start
  o.progress = false;

  testing::internal::CaptureStderr();
  const int exit_code = oac::app::exit_code_of([&] { return oac::harness::run_scenario(s, e, params, o).exit_code; });
  const std::string message = testing::internal::GetCapturedStderr();

  EXPECT_EQ(exit_code, oac::harness::kBugExitCode);
  EXPECT_EQ(exit_code, 3);
  EXPECT_NE(message.find("bug"), std::string::npos) << message;
  EXPECT_NE(message.find(s.name), std::string::npos) << message;
  EXPECT_NE(message.find("trial 1"), std::string::npos) << message;
  EXPECT_NE(message.find("mass_kgg"), std::string::npos) << message;
  EXPECT_EQ(trials_started.load(), 2) << "the run went on after the bug";
  const auto records = records_without_wall_time(o.out / "trials.jsonl");
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0]["trial"], 0);
  EXPECT_EQ(records[0]["status"], "ok");
  EXPECT_FALSE(fs::exists(o.out / "summary.json"));
  fs::remove_all(o.out);
}

// The one writer and reader of a trials.jsonl line give back what they were
// given, with the JSON text of today's lines (NaN as null, message only when set).
TEST(Harness, TrialRecordRoundTripsItsLine) {
  oac::harness::TrialRecord r;
  r.index = 2;
  r.seed = 18446744073709551615ULL;
  r.status = oac::harness::TrialStatus::sim_error;
  r.message = "bad qacc";
  r.metrics = {{"a", 1.5}, {"undefined", std::nan("")}};
  r.details = {{"outcomes", {"collision"}}};
  r.events = {json{{"type", "ft_collision"}, {"t", 3.25}}};
  r.images = {"images/left.png"};
  r.sim_seconds = 1.25;
  r.wall_seconds = 0.5;
  const std::string line = oac::harness::to_json(r).dump();
  EXPECT_EQ(line,
            R"({"details":{"outcomes":["collision"]},"events":[{"t":3.25,"type":"ft_collision"}],"images":["images/left.png"],)"
            R"("message":"bad qacc","metrics":{"a":1.5,"undefined":null},"seed":18446744073709551615,"sim_seconds":1.25,)"
            R"("status":"sim_error","trial":2,"wall_seconds":0.5})");
  const auto back = oac::harness::trial_record_from_json(json::parse(line));
  EXPECT_EQ(oac::harness::to_json(back).dump(), line);
  EXPECT_TRUE(std::isnan(back.metrics.at("undefined")));
  r.message.clear();
  EXPECT_FALSE(oac::harness::to_json(r).contains("message"));
  for (const char* status : {"ok", "sim_error", "failed", "skipped", "error"})
    EXPECT_EQ(oac::harness::to_string(oac::harness::trial_status_from_string(status).value()), status);
  EXPECT_THROW(oac::harness::trial_record_from_json(json::parse(R"({"trial":0,"seed":1,"status":"fine"})")), std::runtime_error);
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
  EXPECT_EQ(s["versions"]["mujoco"], "2.2.2");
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

// The contexts the runner runs are made by harness::TrialWorker, which tests
// and benchmarks use too: trial i's engine is Rng(trial_seed(run seed, i)),
// its data starts from the model's initial state (reset even when the worker
// stepped an earlier trial), and its images go to RUN_DIR/images only for the
// first trials of a scenario that saves images.
TEST(Harness, TrialWorkerMakesEachTrialAsTheRunDefinesIt) {
  oac::harness::Scenario s = oac::harness::load_scenario(kData / "settle_small.yaml");
  s.trials = 5;
  s.save_images = true;
  s.expect.clear();
  oac::harness::Experiment e;
  e.name = "first_draw";
  e.metrics = {"steps"};
  e.run_trial = [](oac::harness::TrialContext& ctx) {
    oac::harness::TrialResult r;
    r.details["first_draw"] = std::to_string(ctx.rng.next_u64());
    r.details["time_at_start"] = ctx.data->time;
    r.details["image_dir"] = ctx.image_dir.empty() ? "" : fs::relative(ctx.image_dir, ctx.run_dir).string();
    ctx.step(10);  // so that the worker's next trial must be reset
    r.metrics["steps"] = 10;
    return r;
  };
  const oac::harness::Params params;
  oac::harness::RunOptions o;
  o.out = fresh_dir("trial_worker");
  o.jobs = 2;
  o.progress = false;
  ASSERT_EQ(oac::harness::run_scenario(s, e, params, o).exit_code, 0);
  const auto records = records_without_wall_time(o.out / "trials.jsonl");
  ASSERT_EQ(records.size(), 5u);
  for (const auto& r : records) {
    const int i = r["trial"].get<int>();
    const std::uint64_t seed = oac::trial_seed(s.seed, static_cast<std::uint64_t>(i));
    EXPECT_EQ(r["seed"].get<std::uint64_t>(), seed);
    EXPECT_EQ(r["details"]["first_draw"], std::to_string(oac::Rng(seed).next_u64())) << "trial " << i;
    EXPECT_EQ(r["details"]["time_at_start"].get<double>(), 0.0) << "trial " << i;
    EXPECT_EQ(r["details"]["image_dir"], i < oac::harness::TrialWorker::kTrialsWithImages ? "images" : "") << "trial " << i;
  }

  // The same worker outside a run, as a test or a benchmark drives a trial.
  const oac::sim::Workcell workcell = oac::harness::run_workcell(s, e, params, s.seed);
  oac::harness::TrialWorker worker(s, params, workcell, s.seed);
  const std::vector<double> qpos0(workcell.model->qpos0, workcell.model->qpos0 + workcell.model->nq);
  for (int round = 0; round < 2; ++round) {
    oac::harness::TrialContext& ctx = worker.begin_trial(3);
    EXPECT_EQ(ctx.index, 3);
    EXPECT_EQ(ctx.seed, oac::trial_seed(s.seed, 3));
    EXPECT_EQ(ctx.rng.next_u64(), oac::Rng(ctx.seed).next_u64());
    EXPECT_EQ(ctx.data->time, 0.0);
    EXPECT_EQ(std::vector<double>(ctx.data->qpos, ctx.data->qpos + workcell.model->nq), qpos0);
    EXPECT_TRUE(ctx.image_dir.empty()) << "no run folder, no images";
    ctx.step(10);
  }
  fs::remove_all(o.out);
}

// RunOptions::prepare_trial is how the layers above watch a trial (the frame
// recorder of --frames): an observer it adds to the trial's stepper sees every
// physics step of that trial, through step() and advance() alike, and only
// that trial's.
TEST(Harness, StepObserversAddedBeforeATrialSeeEachOfItsSteps) {
  oac::harness::Scenario s = oac::harness::load_scenario(kData / "settle_small.yaml");
  s.trials = 3;
  s.expect.clear();
  oac::harness::Experiment e;
  e.name = "steps_then_advance";
  e.metrics = {"steps"};
  e.run_trial = [](oac::harness::TrialContext& ctx) {
    ctx.step(20);
    ctx.advance(0.005);  // 5 steps of 1 ms
    oac::harness::TrialResult r;
    r.metrics["steps"] = 25;
    return r;
  };
  std::mutex seen_mutex;
  std::map<int, std::vector<double>> seen;  // trial -> the simulated time after each observed step
  oac::harness::RunOptions o;
  o.out = fresh_dir("observers");
  o.jobs = 2;
  o.progress = false;
  o.prepare_trial = [&](oac::harness::TrialContext& ctx) {
    const int index = ctx.index;
    ctx.stepper.add_observer([&seen, &seen_mutex, index](const mjModel*, mjData* d) {
      const std::lock_guard lock(seen_mutex);
      seen[index].push_back(d->time);
    });
  };
  ASSERT_EQ(oac::harness::run_scenario(s, e, oac::harness::Params{}, o).exit_code, 0);
  ASSERT_EQ(seen.size(), 3u);
  for (const auto& [index, times] : seen) {
    ASSERT_EQ(times.size(), 25u) << "trial " << index;
    for (std::size_t k = 0; k < times.size(); ++k) EXPECT_NEAR(times[k], 0.001 * static_cast<double>(k + 1), 1e-12);
  }
  fs::remove_all(o.out);
}

// What a worker keeps for the layers above (the experiments' renderer) is made
// once per worker and handed to each of its later trials.
TEST(Harness, WorkerCacheMakesItsObjectOncePerWorker) {
  oac::harness::Scenario s = oac::harness::load_scenario(kData / "settle_small.yaml");
  s.trials = 4;
  s.expect.clear();
  struct Costly {
    int trials_served = 0;
  };
  std::atomic<int> made{0};
  oac::harness::Experiment e;
  e.name = "uses_the_cache";
  e.metrics = {"served"};
  e.run_trial = [&made](oac::harness::TrialContext& ctx) {
    Costly& costly = ctx.worker.get<Costly>([&made] {
      ++made;
      return std::make_unique<Costly>();
    });
    oac::harness::TrialResult r;
    r.metrics["served"] = ++costly.trials_served;
    return r;
  };
  oac::harness::RunOptions o;
  o.out = fresh_dir("worker_cache");
  o.jobs = 1;
  o.progress = false;
  ASSERT_EQ(oac::harness::run_scenario(s, e, oac::harness::Params{}, o).exit_code, 0);
  EXPECT_EQ(made.load(), 1);
  const auto records = records_without_wall_time(o.out / "trials.jsonl");
  ASSERT_EQ(records.size(), 4u);
  for (const auto& r : records) EXPECT_EQ(r["metrics"]["served"].get<int>(), r["trial"].get<int>() + 1);
  fs::remove_all(o.out);
}
