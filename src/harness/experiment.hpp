#pragma once
// Experiments register under a name (like Google Benchmark or OMPL planners);
// the CLI, the suite runner and the tests find them in the registry.
#include <mujoco/mujoco.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/rng.hpp"
#include "harness/scenario.hpp"
#include "harness/trial_record.hpp"
#include "harness/worker_cache.hpp"
#include "sim/stepper.hpp"
#include "sim/world.hpp"

namespace oac::harness {

enum class ParamKind { Number, Integer, Bool, String };

// A parameter an experiment takes. `oacbench list EXPERIMENT` prints every
// field, and the parameter tables of docs/scenarios.md are generated from them.
struct ParamDecl {
  std::string name;
  ParamKind kind = ParamKind::Number;
  ParamValue default_value;
  std::string unit;                         // "m", "N m", "mm/s"; empty for a count, a share, a flag or a string
  std::string meaning;                      // what it sets, in a line
  // Where the default comes from: a citation of the seed ("thesis §6.3",
  // "[D] §II: 15-25 %"), "estimate" (of the real setup; the source gives no
  // value) or "ours" (a setting of this reproduction the source has no value for).
  std::string source;
  std::optional<double> min, max;           // numbers only
  std::vector<std::string> choices;         // strings only, empty: any
};

// The effective parameters of a run: every declared parameter, defaults
// overridden by the scenario file.
// Experiments read them through their params struct (read_params,
// typed_params.hpp), never by name.
class Params {
 public:
  nlohmann::json to_json() const;
  std::map<std::string, ParamValue> values;
};

// Everything a trial may touch. The model is shared and read-only; the data
// and the engine are this trial's own. Only a TrialWorker makes one
// (trial_worker.hpp), for the runner and for tests and benchmarks alike, so
// every trial context is made the way a run makes it.
struct TrialContext {
  const Scenario& scenario;
  const Params& params;
  const sim::Workcell& workcell;
  mjData* data;
  int index;                                // trial index, 0-based
  std::uint64_t seed;                       // derived from (scenario seed, index)
  Rng& rng;
  // Where to put this trial's images (empty: do not save), relative names are
  // reported in TrialResult::images relative to `run_dir`.
  std::filesystem::path image_dir;
  std::filesystem::path run_dir;
  // Steps `data`. A trial's physics goes through it, so that divergence is
  // caught and its observers (e.g. the frame recorder of --frames, added by
  // RunOptions::prepare_trial) see every step; a RobotSession gets only this.
  sim::Stepper stepper;
  // What this worker keeps across its trials for the layers above the
  // harness, e.g. the experiments' stereo renderer (worker_cache.hpp).
  WorkerCache& worker;

  const mjModel* model() const { return workcell.model.get(); }
  // Steps physics n times (divergence-checked), calling the step observers.
  void step(int n = 1) { stepper.step(n); }
  // Steps until `seconds` of simulated time have passed.
  void advance(double seconds) { stepper.advance(seconds); }

  // Sessions and observers hold references into it: it stays where it was made.
  TrialContext(const TrialContext&) = delete;
  TrialContext& operator=(const TrialContext&) = delete;

 private:
  friend class TrialWorker;
  TrialContext(const Scenario& scenario, const Params& params, const sim::Workcell& workcell, mjData* data,
               int index, std::uint64_t seed, Rng& rng, std::filesystem::path image_dir,
               std::filesystem::path run_dir, WorkerCache& worker)
      : scenario(scenario),
        params(params),
        workcell(workcell),
        data(data),
        index(index),
        seed(seed),
        rng(rng),
        image_dir(std::move(image_dir)),
        run_dir(std::move(run_dir)),
        stepper(workcell.model.get(), data),
        worker(worker) {}
};

struct TrialResult {
  TrialStatus status = TrialStatus::ok;     // the runner sets sim_error and error; experiments may set failed or skipped
  std::string message;                      // why it did not end ok (the warning text of a sim_error)
  std::map<std::string, double> metrics;    // aggregated over trials into summary.json
  nlohmann::json details = nlohmann::json::object();  // per-trial extra record (attempt lists, ...)
  std::vector<nlohmann::json> events;       // e.g. F/T overload events
  std::vector<std::string> images;          // files written, relative to the run folder
  double sim_time = 0;                      // simulated seconds
};

// A metric an experiment reports: its name in trials.jsonl and summary.json,
// its unit ("" for a count or a pure number) and what it means, for
// `oacbench list EXPERIMENT` and the tables of docs/scenarios.md. Converts from
// a bare name, so a list of names still declares metrics.
struct MetricDecl {
  MetricDecl(const char* metric_name) : name(metric_name) {}
  MetricDecl(std::string metric_name, std::string metric_unit = "", std::string metric_meaning = "")
      : name(std::move(metric_name)), unit(std::move(metric_unit)), meaning(std::move(metric_meaning)) {}
  bool operator==(const std::string& other) const { return name == other; }
  std::string name;
  std::string unit;
  std::string meaning;
};

// The unit strings a MetricDecl may carry, one list so that a metric in mm is
// never also declared in "millimetres" (a test holds every registered
// experiment to it): "" for a count, a flag (1 yes, 0 no), a share and any
// other pure number; otherwise SI and the units the sources report in.
const std::vector<std::string>& known_metric_units();

// The robot bundles with the RX60 arm, which most experiments drive.
inline const std::vector<std::string> kArmRobots = {"rx60_pg70", "rx60_pg70_tactile"};

// What a run did, in its experiment's terms, read from the trial records
// (the trials.jsonl lines) by Experiment::diagnose.
struct RunWarning {
  std::string text;                         // what did not happen and why, from the trials' own records
  std::vector<std::string> metrics;         // the metrics it explains: a failed expectation on one quotes it
};
struct RunDiagnosis {
  // Counts summed over the trials that ended ok, for the summary line and
  // summary.json "totals" (e.g. attempts and successful of a grasping run).
  std::map<std::string, double> totals;
  std::vector<RunWarning> warnings;         // the work the run was for did not happen
};

// What a params struct's own check (typed_params.hpp) found wrong with a
// value that its range alone cannot say: the parameter and why.
struct ParamProblem {
  std::string name;
  std::string message;
};

struct Experiment {
  std::string name;
  std::string description;
  std::string source;                       // where in the seed it comes from
  std::vector<ParamDecl> params;
  // Set with `params` by set_params<P>() (harness/typed_params.hpp): the
  // effective parameters read into the experiment's params struct and written
  // back, which is what summary.json records. Empty: the values as validated.
  std::function<Params(const Params&)> typed_params;
  // Set by set_params<P>() when P has a check method: what validate_against
  // reports as bad input beyond the declared kinds and ranges.
  std::function<std::vector<ParamProblem>(const Params&)> check_params;
  std::vector<MetricDecl> metrics;          // what it reports (expectations must use these names)
  // The robot bundles it can run on (`robot:` of the scenario); empty: the
  // RX60 cells (kArmRobots).
  std::vector<std::string> robots;
  // Changes to the workcell the experiment needs (e.g. which objects), before compile.
  std::function<void(sim::WorkcellSpec&, const Params&)> prepare_workcell;
  std::function<TrialResult(TrialContext&)> run_trial;
  // Optional: the camera rig of a scenario whose file has no `cameras:` key
  // (empty: sim::StereoCameraSpec's defaults).
  std::optional<sim::StereoCameraSpec> default_camera;
  // Set by an experiment that takes a `strategy:` (the grasping experiment):
  // checks the scenario's strategy spec (known name, declared parameters),
  // adding what is wrong as InputErrors at the spec's lines. Without it a
  // scenario's `strategy:` is bad input.
  std::function<void(const Scenario&, std::vector<InputError>&)> check_strategy;
  // With check_strategy: the scenario's strategy as summary.json records it
  // (its name, its effective parameters, an external one's command).
  std::function<nlohmann::json(const Scenario&)> describe_strategy;
  // Optional: totals and warnings from a run's trial records (summarise()).
  std::function<RunDiagnosis(const std::vector<nlohmann::json>& trials)> diagnose;
};

class Registry {
 public:
  void add(Experiment e);
  const Experiment* find(const std::string& name) const;
  const std::vector<Experiment>& all() const { return experiments_; }
 private:
  std::vector<Experiment> experiments_;
};

// Checks a loaded scenario against its experiment: the experiment exists, every
// param is declared with the right type and range, every expectation names a
// metric the experiment reports. Returns the effective parameters; throws
// InputErrors with every problem found.
Params validate_against(const Scenario& s, const Experiment& e);
// The same with the problems added to `errors` (a param at fault keeps its default).
Params validate_against(const Scenario& s, const Experiment& e, std::vector<InputError>& errors);

// Checks the given parameter values against their declarations (kinds,
// ranges, choices, then `check`), each problem an InputError at
// line_of(key) and field_of(key); `owner` names whose parameters they are in
// the unknown-name message ("experiment 'grasp'", "strategy 'reflex'").
// Returns the effective values (a value at fault keeps its default).
Params validate_param_values(const std::map<std::string, ParamValue>& given,
                             const std::function<int(const std::string&)>& line_of,
                             const std::function<std::string(const std::string&)>& field_of, const std::string& owner,
                             const std::vector<ParamDecl>& decls,
                             const std::function<std::vector<ParamProblem>(const Params&)>& check, const std::string& file,
                             std::vector<InputError>& errors);

// Throws InputError at the `experiment:` line when the registry has no
// experiment of the scenario's name (listing the known ones).
void check_experiment_known(const Scenario& s, const Registry& registry);

}  // namespace oac::harness
