#pragma once
// Runs the trials of one scenario on worker threads and writes the results:
// DIR/trials.jsonl (one line per finished trial, flushed as it finishes;
// trial_sinks.hpp) and DIR/summary.json (summary.hpp). The same scenario and seed give the same trials.jsonl for
// any number of jobs (apart from the wall_* fields).
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "harness/experiment.hpp"
#include "harness/run_workcell.hpp"
#include "harness/scenario.hpp"
#include "harness/summary.hpp"

namespace oac::harness {

struct RunOptions {
  std::filesystem::path out;
  std::optional<int> trials;                // overrides the scenario's
  std::optional<std::uint64_t> seed;        // overrides the scenario's
  int jobs = 0;                             // 0: one per core
  bool resume = false;
  bool quick = false;                       // suite --quick: the scenario's quick trial count
  bool progress = true;                     // a progress line when stderr is a terminal
  std::string command_line;
  // --shard K/N: only the trials whose index i has i % N == K (each keeps its
  // own seed trial_seed(seed, i)), so N shards together are one run.
  int shard_index = 0;
  int shard_count = 1;
  // Called once per trial finished in this invocation, with its trials.jsonl
  // record, after the line is written (the results database hooks in here).
  // Called from worker threads, one call at a time.
  std::function<void(const TrialRecord& record)> on_trial;
  // Called on the worker thread before each trial runs, with its fresh
  // context: how the layers above the harness watch a trial, e.g. by adding
  // a step observer to ctx.stepper (the frame recorder of --frames and
  // `render`, skills/trial_rendering.hpp).
  std::function<void(TrialContext& ctx)> prepare_trial;
};

struct RunOutcome {
  int exit_code = 0;                        // 0 all expectations hold, 1 one failed, 130 interrupted
                                            // (a bug is thrown as TrialBug: kBugExitCode)
  int trials_run = 0;                       // in this invocation
  nlohmann::json summary;
};

// The exit code of a run stopped by a bug (TrialBug): neither a failed
// expectation (1) nor bad input (2).
inline constexpr int kBugExitCode = 3;

// A trial threw std::logic_error (or a subclass): a broken invariant, i.e. a
// bug in the code, not an outcome of the trial. run_scenario stops taking
// trials and throws this once the trials in progress have finished; those
// finished stay in trials.jsonl, and no summary.json is written.
struct TrialBug : std::logic_error {
  TrialBug(const std::string& scenario_name, const std::string& experiment_name, int trial_index, const std::string& what,
           const std::filesystem::path& trials_file)
      : std::logic_error("bug: scenario " + scenario_name + " (experiment " + experiment_name + "), trial " +
                         std::to_string(trial_index) + ": " + what +
                         " (a logic_error is a bug in the code, not a trial outcome; the run stopped, finished trials are in " +
                         trials_file.string() + ")"),
        scenario(scenario_name),
        trial(trial_index) {}
  std::string scenario;
  int trial;
};

// The trial count a run uses.
int effective_trials(const Scenario& s, const RunOptions& o);

// Runs a validated scenario. Throws InputError for problems found before
// anything is written (e.g. --resume of a different run).
RunOutcome run_scenario(const Scenario& s, const Experiment& e, const Params& params, const RunOptions& o);

// Asks running scenarios to stop after the trials in progress (SIGINT/SIGTERM).
void install_interrupt_handlers();
bool interrupted();

}  // namespace oac::harness
