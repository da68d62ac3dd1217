#pragma once
// A scenario file (YAML): which experiment, robot, cameras and scene, the
// experiment's parameters, the trial count, the seed and the expectations.
// docs/scenarios.md documents every key. Unknown keys are errors.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "sim/workcell.hpp"

namespace oac::harness {

// Bad input: names the file, the line and the field. The CLI prints
// "FILE:LINE: field: reason" and exits 2.
struct InputError : std::runtime_error {
  InputError(std::string file, int line, std::string field, std::string reason);
  std::string file;
  int line;  // 1-based; 0 when the whole file is at fault
  std::string field;
  std::string reason;
};

// Every problem found in one file, so that one round of fixing mends them
// all. The InputError fields are the first problem's (code that catches
// InputError sees that one); what() lists them all, one a line, in file order
// (by line, whole-file problems first), the first kMaxReported of them and
// then "FILE: ... and N more errors".
struct InputErrors : InputError {
  // `problems` must not be empty; exact duplicates are dropped.
  explicit InputErrors(std::vector<InputError> problems);
  static constexpr std::size_t kMaxReported = 20;
  std::vector<InputError> problems;  // in file order, at most kMaxReported
  std::size_t total = 0;             // how many were found (>= problems.size())
  const char* what() const noexcept override { return text_.c_str(); }

 private:
  std::string text_;
};

// Something a file may say but its author probably did not mean: objects
// that overlap at their start poses. The CLI prints
// "FILE:LINE: warning: field: reason" and goes on; the exit code is unchanged.
struct InputWarning {
  std::string file;
  int line = 0;
  std::string field;
  std::string reason;
  std::string text() const;
};

// A parameter value: number, integer-valued number, bool or string. Integers are
// stored as doubles; the parameter's declaration says whether it must be whole.
using ParamValue = std::variant<double, bool, std::string>;

struct Expectation {
  std::string metric;                // a metric name of the experiment
  std::string stat = "mean";         // mean | min | max | std | n (over trials)
  std::optional<double> min;
  std::optional<double> max;
  int line = 0;
};

// The `strategy:` of a grasping scenario (docs/strategies.md): a registered
// strategy by name with its parameters, an external process, or a file of
// saved grasps. Written as
//   strategy: reflex
//   strategy: {name: reflex, ega_definition: aarno2007}
//   strategy: {external: [python3, examples/strategies/top_down.py], call_timeout_s: 20}
//   strategy: {grasps_file: grasps.jsonl}
// The strategies' registry checks the name and the parameters (validate_against,
// through Experiment::check_strategy).
struct StrategySpec {
  std::string name;                          // "external" and "grasps_file" for those two forms
  int line = 0;                              // of `strategy:`
  std::vector<std::string> command;          // external: the program and its arguments, as written
  std::map<std::string, ParamValue> params;  // every other key (grasps_file's path is its parameter `grasps_file`)
  std::map<std::string, int> param_lines;
  // The file the block was written in when not the scenario's own (a
  // strategies file of `oacbench compare`): its problems are reported there,
  // and its relative paths are relative to that file's folder.
  std::filesystem::path file;
};

struct Scenario {
  std::filesystem::path file;
  std::string name;                  // file stem unless `name:` is given
  std::string description;
  std::string experiment;
  int experiment_line = 0;           // line of `experiment:`, for the unknown-experiment error
  sim::WorkcellSpec workcell;        // robot, cameras, scene
  int robot_line = 0;                // line of `robot:`, 0 when the file leaves the default
  int cameras_line = 0;              // line of `cameras:`, 0 when the file leaves the rig to the experiment
  // The `cameras.stereo` keys the file gives; an experiment with a rig of its
  // own (Experiment::default_camera) takes the others from that rig, not from
  // the general defaults, so `lens: 43deg` alone does not move the camera.
  std::vector<std::string> camera_keys;
  std::filesystem::path scene_from;  // the scenario file the scene came from (`scene_from:`), else empty
  std::optional<StrategySpec> strategy;          // `strategy:`, for the grasping experiment
  std::map<std::string, ParamValue> params;     // as written (declared-key check by the experiment)
  std::map<std::string, int> param_lines;       // for error messages
  int trials = 1;
  std::optional<int> quick_trials;   // trials under `suite --quick` (default min(trials, 2))
  std::uint64_t seed = 1;
  std::vector<Expectation> expect;
  // Under `suite --quick`: parameters that override `params` (e.g. fewer
  // attempts) and expectations that replace `expect` when given.
  std::map<std::string, ParamValue> quick_params;
  std::map<std::string, int> quick_param_lines;
  std::optional<std::vector<Expectation>> quick_expect;
  bool is_quick_variant = false;     // made by quick_variant()
  bool save_images = false;          // save the stereo pair of each trial (first trials only, see docs)
  std::vector<InputWarning> warnings;  // found while loading (a scene_from file's too)
};

// Parses and checks a scenario file against the schema: types, ranges, finite
// numbers, known object types and robot bundles, objects inside the workspace.
// Throws InputErrors with every problem of the file (a problem that leaves the
// rest unreadable, such as a YAML syntax error, ends the reading there); warns
// (Scenario::warnings) about objects that overlap at their start poses.
// Experiment-specific checks (known experiment, declared params, known
// metrics) are done by validate_against().
Scenario load_scenario(const std::filesystem::path& file);

// As load_scenario, but the problems go to `errors` (in the order found) and
// the scenario comes back as far as it could be read, so that the
// experiment's checks can add theirs. A value with a problem keeps its
// default; `experiment` is empty when it could not be read.
Scenario read_scenario(const std::filesystem::path& file, std::vector<InputError>& errors);

// The keys a scenario file may have at its top level (docs/scenarios.md,
// "Top level", lists each).
const std::vector<std::string>& scenario_top_level_keys();

// " (did you mean 'x'?)" when a name of `known` is one or two edits from
// `given`, else "": for messages about unknown names.
std::string did_you_mean(const std::string& given, const std::vector<std::string>& known);

// The scenario as `suite --quick` runs it: quick_params merged over params,
// quick_expect (when given) instead of expect, quick_trials as the trial count.
Scenario quick_variant(const Scenario& s);

// A strategies file of `oacbench compare --strategies-file` (docs/compare.md):
//   strategies:
//     - label: reflex_aarno                      # optional, unique; default below
//       strategy: {name: reflex, ega_definition: aarno2007}
// Each `strategy:` has the syntax of a scenario's (the same reader); its
// StrategySpec::file is the strategies file. Problems, duplicate labels among
// them, are FILE:LINE: field errors.
struct LabelledStrategy {
  std::string label;  // the compare column and run folder suffix
  int line = 0;       // of the block
  StrategySpec spec;
};
std::vector<LabelledStrategy> read_strategies_file(const std::filesystem::path& file, std::vector<InputError>& errors);

// A strategy's label when none is given: its registered name; an external
// process's script (the last argument's stem); a grasp file's stem.
std::string default_strategy_label(const StrategySpec& spec);
// A label names a folder: letters, digits, '_', '-' and '.' only.
bool is_strategy_label(const std::string& label);

}  // namespace oac::harness
