#pragma once
// The strategies by name: one table of the built-in ones (reflex, random,
// circle_brim, box_faces, oracle) and the two that bring grasps from outside
// the tree (external, grasps_file). The grasping experiment and `compare`
// find a strategy here, its parameters are declared here (typed, as an
// experiment's: harness/typed_params.hpp), and `oacbench list` prints them.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "harness/experiment.hpp"
#include "harness/typed_params.hpp"
#include "strategies/strategy.hpp"

namespace oac::strategies {

// What a strategy is made from for one worker of a run.
struct StrategySetup {
  harness::Params params;                 // the strategy's parameters, validated against its entry
  std::vector<std::string> command;       // external: the program and its arguments
  std::string scenario_name;              // the scenario's name (a grasp file's entries name their scene)
  std::filesystem::path scenario_dir;     // relative paths of the scenario file are relative to this
  std::filesystem::path run_dir;          // the run's folder (the external strategy's stderr goes here)
  int worker = 0;                         // the worker's index, for file names
};

struct StrategyEntry {
  std::string name;
  std::string description;
  std::string source;                     // where in the seed it comes from ("ours" for the tools)
  std::vector<harness::ParamDecl> params;
  std::function<std::vector<harness::ParamProblem>(const harness::Params&)> check_params;
  std::vector<harness::MetricDecl> metrics;  // the strategy's own metrics (StrategyReport::metrics)
  std::function<std::unique_ptr<Strategy>(const StrategySetup&)> make;
  // The effective parameters, read into the params struct and written back
  // (what the record and summary.json keep).
  std::function<harness::Params(const harness::Params&)> typed_params;
  // Optional: checks what the setup names outside the scenario file (a grasp
  // file's lines, an external program), before any trial runs; each problem
  // an InputError (at the file's own line, or at `strategy_line` of
  // `scenario_file`).
  std::function<void(const StrategySetup& setup, const std::string& scenario_file, int strategy_line,
                     std::vector<harness::InputError>& errors)>
      check_setup;
  // One object for all the trials of a worker (a process started once,
  // docs/strategies.md); otherwise a fresh one per trial, so that nothing of
  // one trial reaches the next.
  bool keep_across_trials = false;
};

// An entry whose parameters are the params struct P (with its visit and,
// optionally, check), made by `make(const P&, const StrategySetup&)`.
template <class P, class F>
StrategyEntry entry_with_params(std::string name, std::string description, std::string source, F make) {
  StrategyEntry e;
  e.name = std::move(name);
  e.description = std::move(description);
  e.source = std::move(source);
  e.params = harness::declare_params<P>();
  if constexpr (harness::ChecksItsValues<P>)
    e.check_params = [](const harness::Params& values) {
      std::vector<harness::ParamProblem> problems;
      harness::read_params<P>(values).check(problems);
      return problems;
    };
  e.typed_params = [](const harness::Params& values) { return harness::params_of(harness::read_params<P>(values)); };
  e.make = [make](const StrategySetup& setup) -> std::unique_ptr<Strategy> {
    return make(harness::read_params<P>(setup.params), setup);
  };
  return e;
}

class StrategyRegistry {
 public:
  void add(StrategyEntry e);
  const StrategyEntry* find(const std::string& name) const;
  const std::vector<StrategyEntry>& all() const { return entries_; }
  std::vector<std::string> names() const;

 private:
  std::vector<StrategyEntry> entries_;
};

// Every strategy of the tree, in one table (registry.cpp).
const StrategyRegistry& builtin_strategies();

}  // namespace oac::strategies
