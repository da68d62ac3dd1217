// The runner's contracts, on a fake experiment instead of a real one: the
// same trials for any --jobs, --resume, --shard, the summary's statistics and
// expectations, a sim_error or error trial that does not stop the run, and a
// logic_error that does (TrialBug). The fake experiment drops one box for a
// few steps and reports numbers known in advance, so nothing a real
// experiment does (its physics, its parameters) can make these pass or fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "core/paths.hpp"
#include "harness/experiment.hpp"
#include "harness/runner.hpp"
#include "harness/scenario.hpp"
#include "harness/trial_record.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace oac::harness;

namespace {

const fs::path kFakeScenario = fs::path(OACBENCH_TEST_DATA) / "harness" / "fake_drop.yaml";
constexpr int kStepsPerTrial = 20;

// Which trials misbehave, and how; every other trial ends ok.
struct Faults {
  std::set<int> diverging;          // a NaN velocity: MuJoCo's bad-qvel warning, a sim_error trial
  std::set<int> runtime_failures;   // std::runtime_error: an error trial
  std::set<int> bugs;               // std::logic_error: the run stops (TrialBug)
};

// The fake experiment "fake_drop": steps the scene kStepsPerTrial times and
// reports its trial index, a draw of the trial's engine (so trials differ by
// seed) and the steps it took. `started` counts the trials that began.
Experiment fake_drop(Faults faults = {}, std::atomic<int>* started = nullptr) {
  Experiment e;
  e.name = "fake_drop";
  e.description = "the harness tests' fake experiment: one box dropped for a few steps";
  e.robots = {"cartesian_pg70"};
  e.metrics = {{"trial_index", "", "the trial's index"},
               {"draw", "", "a uniform draw of the trial's engine"},
               {"steps", "", "physics steps taken"}};
  e.run_trial = [faults, started](TrialContext& ctx) {
    if (started) ++*started;
    if (faults.bugs.count(ctx.index)) throw std::invalid_argument("parameter 'mass_kgg' is not declared by the experiment");
    if (faults.runtime_failures.count(ctx.index)) throw std::runtime_error("the fake sensor did not answer");
    mj_forward(ctx.model(), ctx.data);
    if (faults.diverging.count(ctx.index)) ctx.data->qvel[ctx.workcell.object_dof.front()] = std::nan("");
    ctx.step(kStepsPerTrial);
    TrialResult r;
    r.metrics["trial_index"] = ctx.index;
    r.metrics["draw"] = ctx.rng.uniform();
    r.metrics["steps"] = kStepsPerTrial;
    r.sim_time = ctx.data->time;
    return r;
  };
  return e;
}

// The fake scenario, found through a registry that holds only fake_drop (as
// the CLI finds a real one in builtin_registry()), with its parameters.
struct FakeRun {
  Scenario scenario;
  Experiment experiment;
  Params params;
};
FakeRun fake_run(Faults faults = {}, std::atomic<int>* started = nullptr) {
  Registry registry;
  registry.add(fake_drop(std::move(faults), started));
  FakeRun run{load_scenario(kFakeScenario), {}, {}};
  check_experiment_known(run.scenario, registry);
  run.experiment = *registry.find(run.scenario.experiment);
  run.params = validate_against(run.scenario, run.experiment);
  return run;
}

RunOptions options(const std::string& name, int jobs = 1) {
  RunOptions o;
  o.out = oac::test::fresh_dir("runner", name);
  o.jobs = jobs;
  o.progress = false;
  return o;
}

RunOutcome run(const FakeRun& r, const RunOptions& o) { return run_scenario(r.scenario, r.experiment, r.params, o); }

// trials.jsonl without the wall time, one record per line.
std::vector<json> records(const fs::path& dir) { return oac::test::records(dir / "trials.jsonl", false); }

}  // namespace

TEST(Runner, FakeExperimentIsFoundInItsRegistryAndUnknownNamesAreBadInput) {
  Registry registry;
  registry.add(fake_drop());
  Scenario s = load_scenario(kFakeScenario);
  EXPECT_NO_THROW(check_experiment_known(s, registry));
  s.experiment = "fake_dorp";
  EXPECT_THROW(check_experiment_known(s, registry), InputError);
}

TEST(Runner, SameSeedSameTrialsForAnyJobs) {
  const FakeRun r = fake_run();
  const auto one = options("jobs1", 1), two = options("jobs2", 2);
  ASSERT_EQ(run(r, one).exit_code, 0);
  ASSERT_EQ(run(r, two).exit_code, 0);
  const auto a = records(one.out), b = records(two.out);
  ASSERT_EQ(a.size(), 6u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i]["trial"].get<int>(), static_cast<int>(i));  // in trial order, whatever finished first
    EXPECT_EQ(a[i].dump(), b[i].dump());
  }
  EXPECT_NE(a[0]["metrics"]["draw"], a[1]["metrics"]["draw"]) << "every trial has an engine of its own";
  fs::remove_all(one.out);
  fs::remove_all(two.out);
}

TEST(Runner, AnotherSeedGivesOtherTrials) {
  const FakeRun r = fake_run();
  auto first = options("seed1"), second = options("seed2");
  first.trials = second.trials = 1;
  first.seed = 1;
  second.seed = 2;
  run(r, first);
  run(r, second);
  EXPECT_NE(records(first.out).at(0)["metrics"]["draw"], records(second.out).at(0)["metrics"]["draw"]);
  fs::remove_all(first.out);
  fs::remove_all(second.out);
}

// --resume runs only the trials that are not in trials.jsonl yet (a half
// line, as a crash inside a write leaves, is not a trial) and ends as the
// uninterrupted run would.
TEST(Runner, ResumeRunsOnlyTheMissingTrialsAndEqualsTheUninterruptedRun) {
  const FakeRun whole = fake_run();
  const auto full = options("resume_full");
  ASSERT_EQ(run(whole, full).exit_code, 0);

  const auto cut = options("resume_cut");
  fs::create_directories(cut.out);
  {
    std::ifstream in(full.out / "trials.jsonl");
    std::ofstream out(cut.out / "trials.jsonl");
    std::string line;
    for (int i = 0; i < 3 && std::getline(in, line); ++i) out << line << "\n";
    std::getline(in, line);
    out << line.substr(0, line.size() / 2);
  }
  std::atomic<int> started{0};
  const FakeRun resumed = fake_run({}, &started);
  auto resume = cut;
  resume.resume = true;
  const auto outcome = run(resumed, resume);
  EXPECT_EQ(outcome.exit_code, 0);
  EXPECT_EQ(outcome.trials_run, 3);
  EXPECT_EQ(started.load(), 3) << "trials already on disk ran again";
  EXPECT_EQ(records(full.out), records(cut.out));
  EXPECT_TRUE(fs::exists(cut.out / "summary.json"));
  fs::remove_all(full.out);
  fs::remove_all(cut.out);
}

TEST(Runner, ResumeOfARunWithAnotherSeedIsBadInput) {
  const FakeRun r = fake_run();
  auto first = options("resume_other");
  first.trials = 1;
  first.seed = 5;
  ASSERT_EQ(run(r, first).exit_code, 0);
  auto other = first;
  other.trials = 2;
  other.seed = 6;
  other.resume = true;
  EXPECT_THROW(run(r, other), InputError);
  fs::remove_all(first.out);
}

// Shard K/N runs the trials i with i % N == K, each with the seed it has in
// the whole run, so the shards together hold exactly the run's trials.
TEST(Runner, ShardsTogetherAreTheWholeRun) {
  const FakeRun r = fake_run();
  const auto full = options("shard_full");
  ASSERT_EQ(run(r, full).exit_code, 0);
  std::vector<json> joined;
  std::vector<fs::path> dirs;
  for (int k = 0; k < 2; ++k) {
    auto shard = options("shard" + std::to_string(k));
    shard.shard_index = k;
    shard.shard_count = 2;
    ASSERT_EQ(run(r, shard).trials_run, 3);
    for (const auto& record : records(shard.out)) {
      EXPECT_EQ(record["trial"].get<int>() % 2, k);
      joined.push_back(record);
    }
    dirs.push_back(shard.out);
  }
  std::sort(joined.begin(), joined.end(), [](const json& a, const json& b) { return a["trial"] < b["trial"]; });
  EXPECT_EQ(joined, records(full.out));
  auto bad = options("shard_bad");
  bad.shard_index = 2;
  bad.shard_count = 2;
  EXPECT_THROW(run(r, bad), InputError);
  for (const auto& dir : dirs) fs::remove_all(dir);
  fs::remove_all(full.out);
}

// The statistics are over the trials that ended ok: trial_index is 0..5, of
// which the sim_error trial 3 is left out.
TEST(Runner, SummaryStatisticsAreOverTheOkTrials) {
  Faults faults;
  faults.diverging = {3};
  const FakeRun r = fake_run(faults);
  const auto o = options("summary");
  const auto outcome = run(r, o);
  const json& stats = outcome.summary["metrics"]["trial_index"];
  EXPECT_EQ(stats["n"].get<int>(), 5);
  const std::vector<double> ok_indices = {0, 1, 2, 4, 5};
  const double mean = 12.0 / 5;
  double squares = 0;
  for (const double i : ok_indices) squares += (i - mean) * (i - mean);
  EXPECT_DOUBLE_EQ(stats["mean"].get<double>(), mean);
  EXPECT_DOUBLE_EQ(stats["std"].get<double>(), std::sqrt(squares / 4));  // the sample deviation, N - 1
  EXPECT_EQ(stats["min"].get<double>(), 0.0);
  EXPECT_EQ(stats["max"].get<double>(), 5.0);
  EXPECT_EQ(outcome.summary["trials_sim_error"].get<int>(), 1);
  const json on_disk = json::parse(oac::read_text_file(o.out / "summary.json"));
  EXPECT_EQ(on_disk["metrics"], outcome.summary["metrics"]);
  for (const char* key : {"scenario", "experiment", "seed", "trials", "params", "metrics", "expect", "timing", "versions"})
    EXPECT_TRUE(on_disk.contains(key)) << key;
  EXPECT_EQ(on_disk["experiment"], "fake_drop");
  EXPECT_EQ(on_disk["seed"].get<int>(), 7);
  // Simulated time of every trial, the diverged one's up to its divergence.
  EXPECT_GE(on_disk["timing"]["sim_seconds"].get<double>(), 5 * kStepsPerTrial * 0.001);
  fs::remove_all(o.out);
}

// An expectation holds or not on its statistic; one that fails makes the
// exit code 1, and the summary says which with its value.
TEST(Runner, AFailedExpectationExitsOneAndSaysWhichWithItsValue) {
  FakeRun r = fake_run();
  const auto holds = options("expect_holds");
  EXPECT_EQ(run(r, holds).exit_code, 0);  // the file's max(trial_index) <= 5

  Expectation mean_at_least_3;
  mean_at_least_3.metric = "trial_index";
  mean_at_least_3.stat = "mean";
  mean_at_least_3.min = 3.0;
  r.scenario.expect = {mean_at_least_3};
  const auto fails = options("expect_fails");
  const auto outcome = run(r, fails);
  EXPECT_EQ(outcome.exit_code, 1);
  EXPECT_FALSE(outcome.summary["all_expectations_pass"].get<bool>());
  ASSERT_EQ(outcome.summary["expect"].size(), 1u);
  EXPECT_FALSE(outcome.summary["expect"][0]["pass"].get<bool>());
  EXPECT_DOUBLE_EQ(outcome.summary["expect"][0]["value"].get<double>(), 2.5);
  fs::remove_all(holds.out);
  fs::remove_all(fails.out);
}

// A trial whose state blows up is recorded as sim_error and the others still
// run; so is a runtime_error, as an error trial. Either makes the run exit 1
// with no expectation failing: its results are not whole.
TEST(Runner, DivergingOrFailingTrialsAreRecordedAndTheRunGoesOnAndExitsOne) {
  Faults faults;
  faults.diverging = {1, 3};
  faults.runtime_failures = {4};
  const FakeRun r = fake_run(faults);
  const auto o = options("diverge", 2);
  const auto outcome = run(r, o);
  EXPECT_EQ(outcome.exit_code, 1);
  EXPECT_TRUE(outcome.summary["all_expectations_pass"].get<bool>());
  EXPECT_EQ(outcome.summary["trials_errored"].get<int>(), 3);
  const auto lines = records(o.out);
  ASSERT_EQ(lines.size(), 6u);
  for (const auto& line : lines) {
    const int i = line["trial"].get<int>();
    const std::string expected = i == 1 || i == 3 ? "sim_error" : i == 4 ? "error" : "ok";
    EXPECT_EQ(line["status"], expected) << "trial " << i;
    if (expected != "ok") {
      EXPECT_FALSE(line["message"].get<std::string>().empty()) << "trial " << i;
    }
  }
  EXPECT_NE(lines[4]["message"].get<std::string>().find("fake sensor"), std::string::npos);
  EXPECT_EQ(outcome.summary["trials_sim_error"].get<int>(), 2);
  EXPECT_EQ(outcome.summary["metrics"]["steps"]["n"].get<int>(), 3);
  fs::remove_all(o.out);
}

// A logic_error is a bug, not a trial outcome: the run stops with TrialBug
// (exit code 3 through the CLI) naming the scenario and trial; the trials
// that finished before it stay in trials.jsonl and no summary is written.
TEST(Runner, LogicErrorInATrialStopsTheRunAsABug) {
  std::atomic<int> started{0};
  Faults faults;
  faults.bugs = {1};
  const FakeRun r = fake_run(faults, &started);
  auto o = options("bug", 1);  // trial order is fixed, so trial 2 must never start
  o.trials = 3;
  try {
    run(r, o);
    ADD_FAILURE() << "the run did not stop";
  } catch (const TrialBug& bug) {
    const std::string message = bug.what();
    EXPECT_EQ(bug.trial, 1);
    EXPECT_EQ(bug.scenario, r.scenario.name);
    EXPECT_NE(message.find("bug"), std::string::npos) << message;
    EXPECT_NE(message.find(r.scenario.name), std::string::npos) << message;
    EXPECT_NE(message.find("trial 1"), std::string::npos) << message;
    EXPECT_NE(message.find("mass_kgg"), std::string::npos) << message;
  }
  EXPECT_EQ(kBugExitCode, 3);
  EXPECT_EQ(started.load(), 2) << "the run went on after the bug";
  const auto lines = records(o.out);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0]["trial"], 0);
  EXPECT_EQ(lines[0]["status"], "ok");
  EXPECT_FALSE(fs::exists(o.out / "summary.json"));
  fs::remove_all(o.out);
}

// The one writer and reader of a trials.jsonl line give back what they were
// given, with the JSON text of today's lines (NaN as null, message only when set).
TEST(Runner, TrialRecordRoundTripsItsLine) {
  TrialRecord r;
  r.index = 2;
  r.seed = 18446744073709551615ULL;
  r.status = TrialStatus::sim_error;
  r.message = "bad qacc";
  r.metrics = {{"a", 1.5}, {"undefined", std::nan("")}};
  r.details = {{"outcomes", {"collision"}}};
  r.events = {json{{"type", "ft_collision"}, {"t", 3.25}}};
  r.images = {"images/left.png"};
  r.sim_seconds = 1.25;
  r.wall_seconds = 0.5;
  const std::string line = to_json(r).dump();
  EXPECT_EQ(line,
            R"({"details":{"outcomes":["collision"]},"events":[{"t":3.25,"type":"ft_collision"}],"images":["images/left.png"],)"
            R"("message":"bad qacc","metrics":{"a":1.5,"undefined":null},"seed":18446744073709551615,"sim_seconds":1.25,)"
            R"("status":"sim_error","trial":2,"wall_seconds":0.5})");
  const auto back = trial_record_from_json(json::parse(line));
  EXPECT_EQ(to_json(back).dump(), line);
  EXPECT_TRUE(std::isnan(back.metrics.at("undefined")));
  r.message.clear();
  EXPECT_FALSE(to_json(r).contains("message"));
  for (const char* status : {"ok", "sim_error", "failed", "skipped", "error"})
    EXPECT_EQ(to_string(trial_status_from_string(status).value()), status);
  EXPECT_THROW(trial_record_from_json(json::parse(R"({"trial":0,"seed":1,"status":"fine"})")), std::runtime_error);
}
