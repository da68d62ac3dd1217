// How the harness makes and watches a trial, on experiments made for the test
// (no robot, no rendering): harness::TrialWorker makes every trial's context
// as a run defines it, step observers added through RunOptions::prepare_trial
// see each of a trial's steps, and the worker cache keeps what the layers
// above need once per worker.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "core/rng.hpp"
#include "harness/run_workcell.hpp"
#include "harness/runner.hpp"
#include "harness/scenario.hpp"
#include "harness/trial_worker.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(OACBENCH_TEST_DATA) / "harness";

fs::path fresh_dir(const std::string& name) { return oac::test::fresh_dir("trial_worker", name); }

}  // namespace

// The contexts the runner runs are made by harness::TrialWorker, which tests
// and benchmarks use too: trial i's engine is Rng(trial_seed(run seed, i)),
// its data starts from the model's initial state (reset even when the worker
// stepped an earlier trial), and its images go to RUN_DIR/images only for the
// first trials of a scenario that saves images.
TEST(TrialWorker, TrialWorkerMakesEachTrialAsTheRunDefinesIt) {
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
  const auto records = oac::test::records(o.out / "trials.jsonl", true);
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
TEST(TrialWorker, StepObserversAddedBeforeATrialSeeEachOfItsSteps) {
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
TEST(TrialWorker, WorkerCacheMakesItsObjectOncePerWorker) {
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
  const auto records = oac::test::records(o.out / "trials.jsonl", true);
  ASSERT_EQ(records.size(), 4u);
  for (const auto& r : records) EXPECT_EQ(r["metrics"]["served"].get<int>(), r["trial"].get<int>() + 1);
  fs::remove_all(o.out);
}
