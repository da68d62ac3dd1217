#pragma once
// What several subcommands share: loading a checked scenario, the shipped
// scenarios and their suite names, the results-database recorder of a command,
// the one-line summary of a run, and the call of tools/report.py.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "harness/experiment.hpp"
#include "harness/runner.hpp"
#include "harness/scenario.hpp"
#include "results/database.hpp"

namespace oac::app {

// A scenario with its experiment and its validated parameters, ready to run.
struct Loaded {
  harness::Scenario scenario;
  const harness::Experiment* experiment;
  harness::Params params;
};

// Warnings about a file (objects overlapping at their start poses): the run goes on.
void print_input_warnings(const harness::Scenario& s);

// Loads and checks a scenario; `quick` gives the variant `suite --quick` runs.
// Both variants are always checked, so a bad quick_params fails validation too.
// Every problem of the file, the schema's and the experiment's, comes in one
// InputErrors.
Loaded load_checked(const std::filesystem::path& file, bool quick = false);

// FILE:LINE: field: reason, one line per problem (all of a file's, for InputErrors).
void print_input_error(const harness::InputError& err);

// Every .yaml under scenarios/, sorted.
std::vector<std::filesystem::path> shipped_scenarios();

// The folder name of a shipped scenario in a suite: its path under scenarios/.
std::string suite_name(const std::filesystem::path& file);

// `s` in single quotes for the shell, its own single quotes escaped.
std::string shell_quote(const std::string& s);

// Runs tools/report.py on `dir` with `options` (passed on as they are); its
// exit code, after a message when it failed.
int run_report(const std::filesystem::path& dir, const std::string& options = "");

// One line per run, then its failed expectations (with their cause, when a
// warning explains them) and the warnings no failure quoted.
void print_summary_line(const nlohmann::json& summary);

// The results database of a command (docs/results-db.md): --db PATH, else
// results.sqlite in the command's output folder.
struct Recorder {
  std::unique_ptr<results::ResultsDb> db;
  // One connection, and a transaction per call: scenarios run at once take turns.
  std::unique_ptr<std::mutex> db_mutex = std::make_unique<std::mutex>();
  results::Provenance provenance;
  std::string command, command_line;
};

Recorder open_recorder(const std::string& db_flag, const std::filesystem::path& out_dir, const std::string& command,
                       const std::string& command_line);

// Runs a scenario and appends the run and each trial, as it finishes, to the database.
harness::RunOutcome run_recorded(Recorder& rec, const Loaded& l, harness::RunOptions o, const std::string& scenario_key,
                                 const std::string& strategy = "");

}  // namespace oac::app
