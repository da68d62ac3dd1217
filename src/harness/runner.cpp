#include "harness/runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "core/paths.hpp"
#include "harness/trial_sinks.hpp"
#include "harness/trial_worker.hpp"

namespace oac::harness {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::atomic<int> g_signals{0};

void on_signal(int) {
  // A second interrupt stops at once; finished trials are already on disk.
  if (g_signals.fetch_add(1) >= 1) _exit(130);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool interrupted() { return g_signals.load() > 0; }

int effective_trials(const Scenario& s, const RunOptions& o) {
  if (o.trials) return *o.trials;
  if (o.quick) return s.quick_trials ? *s.quick_trials : std::min(s.trials, 2);
  return s.trials;
}

RunOutcome run_scenario(const Scenario& s, const Experiment& e, const Params& params, const RunOptions& o) {
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count)
    throw InputError(s.file.string(), 0, "--shard", "K/N needs 0 <= K < N");
  const auto t0 = std::chrono::steady_clock::now();
  const int n = effective_trials(s, o);
  const std::uint64_t seed = o.seed.value_or(s.seed);
  fs::create_directories(o.out);
  const fs::path trials_path = o.out / "trials.jsonl";

  std::vector<TrialRecord> finished;
  if (o.resume) {
    finished = read_finished_trials(trials_path, seed, n);
  } else {
    fs::remove(trials_path);
  }
  fs::remove(o.out / "summary.json");
  std::set<int> done;
  for (const auto& t : finished) done.insert(t.index);

  const sim::Workcell workcell = run_workcell(s, e, params, seed);
  write_file_atomic(o.out / "workcell.xml", workcell.xml);
  // The files its assets read go beside it, where it names them.
  for (const sim::AssetFile& asset : workcell.asset_files) {
    fs::create_directories((o.out / asset.saved_as).parent_path());
    fs::copy_file(asset.source, o.out / asset.saved_as, fs::copy_options::overwrite_existing);
  }

  std::vector<int> pending;
  for (int i = o.shard_index; i < n; i += o.shard_count)
    if (!done.count(i)) pending.push_back(i);

  ProgressLine progress(s.name, n, static_cast<int>(finished.size()), static_cast<int>(pending.size()),
                        o.progress && ::isatty(STDERR_FILENO));
  TrialSinks sinks(trials_path, o.on_trial, progress);
  std::atomic<std::size_t> next{0};
  const int jobs = std::max(1, std::min<int>(o.jobs > 0 ? o.jobs : static_cast<int>(std::thread::hardware_concurrency()),
                                             static_cast<int>(pending.size())));
  // The first exception that must stop the run (a bug, a failed write); the
  // other workers stop taking trials once it is set.
  std::exception_ptr fatal;
  std::atomic<bool> stopping{false};
  std::mutex fatal_mutex;

  auto worker = [&] {
    TrialWorker trials(s, params, workcell, seed, o.out);
    try {
      for (;;) {
        if (interrupted() || stopping.load()) return;
        const std::size_t k = next.fetch_add(1);
        if (k >= pending.size()) return;
        const int index = pending[k];
        const auto trial_start = std::chrono::steady_clock::now();
        TrialContext& ctx = trials.begin_trial(index);
        if (o.prepare_trial) o.prepare_trial(ctx);
        TrialResult result;
        try {
          result = e.run_trial(ctx);
        } catch (const sim::SimDivergence& err) {
          result = TrialResult{};
          result.status = TrialStatus::sim_error;
          result.message = err.what();
        } catch (const std::logic_error& err) {
          // A broken invariant (e.g. a misspelt parameter name) is a bug in
          // the code, not something this trial's scene did: stop the run.
          throw TrialBug(s.name, e.name, index, err.what(), trials_path);
        } catch (const std::exception& err) {
          // A trial that fails for another reason is recorded; the run goes on.
          result = TrialResult{};
          result.status = TrialStatus::error;
          result.message = err.what();
        }
        // Full contact or constraint buffers drop contacts silently: say so.
        for (const auto& [warning, text] : {std::pair{mjWARN_CONTACTFULL, "contact list full"},
                                            std::pair{mjWARN_CNSTRFULL, "constraint buffer full"}}) {
          if (ctx.data->warning[warning].number > 0)
            result.events.push_back({{"type", "mujoco_warning"}, {"warning", text}, {"count", ctx.data->warning[warning].number}});
        }
        TrialRecord record;
        record.index = index;
        record.seed = ctx.seed;
        record.status = result.status;
        record.message = result.message;
        record.metrics = result.metrics;
        record.details = result.details;
        record.events = std::move(result.events);
        record.images = result.images;
        record.sim_seconds = ctx.data->time;
        record.wall_seconds = seconds_since(trial_start);
        sinks.finished(record);
      }
    } catch (...) {
      std::lock_guard lock(fatal_mutex);
      if (!fatal) fatal = std::current_exception();
      stopping = true;
    }
  };

  // Mesa's llvmpipe renders on every core by default; with several workers
  // those render threads fight the other workers' physics, so each worker
  // renders on its own thread (docs/performance.md). Set before any context.
  if (jobs > 1) ::setenv("LP_NUM_THREADS", "0", 0);
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  progress.end();
  if (fatal) std::rethrow_exception(fatal);

  RunOutcome outcome;
  outcome.trials_run = sinks.finished_count();
  if (interrupted()) {
    outcome.exit_code = 130;
    return outcome;
  }
  std::vector<TrialRecord> all = read_finished_trials(trials_path, seed, n);
  std::sort(all.begin(), all.end(), [](const TrialRecord& a, const TrialRecord& b) { return a.index < b.index; });
  write_in_trial_order(trials_path, all);
  std::vector<json> lines;
  for (const auto& t : all) lines.push_back(to_json(t));

  outcome.summary = summarise(s, e, params, seed, lines, seconds_since(t0));
  if (!o.command_line.empty()) outcome.summary["command"] = o.command_line;
  if (o.shard_count > 1)
    outcome.summary["shard"] = {{"index", o.shard_index}, {"count", o.shard_count}, {"trials_total", n}};
  write_file_atomic(o.out / "summary.json", outcome.summary.dump(2) + "\n");
  outcome.exit_code = run_exit_code(outcome.summary);
  return outcome;
}

}  // namespace oac::harness
