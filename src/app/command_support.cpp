#include "app/command_support.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <utility>

#include "core/paths.hpp"
#include "experiments/experiments.hpp"

namespace oac::app {

namespace fs = std::filesystem;

namespace {

std::string python_interpreter() {
  // The checkout's environment (tools/setup.sh): Debian's interpreter with
  // its matplotlib, pandas and OpenCV, and the pinned MuJoCo. A pyenv python3
  // first on PATH may have none of them.
  const fs::path environment = data_dir() / ".venv/bin/python";
  if (fs::exists(environment)) return environment.string();
  return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

}  // namespace

void print_input_warnings(const harness::Scenario& s) {
  std::fflush(stdout);  // after the lines before it, when both go to one file
  for (const auto& w : s.warnings) std::fprintf(stderr, "%s\n", w.text().c_str());
}

Loaded load_checked(const fs::path& file, bool quick) {
  std::vector<harness::InputError> errors;
  harness::Scenario s = harness::read_scenario(file, errors);
  print_input_warnings(s);
  const harness::Experiment* e = nullptr;
  if (!s.experiment.empty()) {
    try {
      harness::check_experiment_known(s, experiments::builtin_registry());
      e = experiments::builtin_registry().find(s.experiment);
    } catch (const harness::InputError& err) {
      errors.push_back(err);
    }
  }
  if (!e) {
    if (errors.empty()) throw std::logic_error("a scenario without an experiment passed the schema");
    throw harness::InputErrors(std::move(errors));
  }
  harness::Params params = harness::validate_against(s, *e, errors);
  harness::Scenario q = harness::quick_variant(s);
  harness::Params quick_params = harness::validate_against(q, *e, errors);
  if (!errors.empty()) throw harness::InputErrors(std::move(errors));
  if (quick) return {std::move(q), e, std::move(quick_params)};
  return {std::move(s), e, std::move(params)};
}

void print_input_error(const harness::InputError& err) {
  std::fflush(stdout);
  std::fprintf(stderr, "%s\n", err.what());
}

std::vector<fs::path> shipped_scenarios() {
  std::vector<fs::path> files;
  const fs::path root = scenarios_dir();
  if (!fs::exists(root)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string suite_name(const fs::path& file) {
  std::string rel = fs::relative(file, scenarios_dir()).replace_extension("").string();
  std::replace(rel.begin(), rel.end(), '/', '-');
  return rel;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

int run_report(const fs::path& dir, const std::string& options) {
  const std::string cmd = python_interpreter() + " " + shell_quote((tools_dir() / "report.py").string()) + " " +
                          shell_quote(dir.string()) + (options.empty() ? "" : " " + options);
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::fprintf(stderr, "report failed (%s)\n", cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 2;
  }
  return 0;
}

void print_summary_line(const nlohmann::json& summary) {
  int failed = 0;
  for (const auto& x : summary["expect"]) failed += !x["pass"].get<bool>();
  // The experiment's totals, e.g. "attempts 3, successful 1" of a grasping run.
  std::string totals;
  if (summary.contains("totals"))
    for (const auto& [name, value] : summary["totals"].items()) {
      char number[32];
      std::snprintf(number, sizeof number, "%.15g", value.get<double>());
      totals += (totals.empty() ? "" : ", ") + name + " " + number;
    }
  if (!totals.empty()) totals += "  ";
  // Trials that ended in an error (not a divergence) are shown only when there
  // are some, so the common line keeps its columns.
  const int errors = summary.value("trials_error", 0);
  const std::string error_column = errors > 0 ? " error " + std::to_string(errors) : "";
  std::printf("%-40s %-16s trials %3d ok %3d sim_error %2d%s  %sexpectations %zu, failed %d\n",
              summary["scenario"].get<std::string>().c_str(), summary["experiment"].get<std::string>().c_str(),
              summary["trials"].get<int>(), summary["trials_ok"].get<int>(), summary["trials_sim_error"].get<int>(),
              error_column.c_str(), totals.c_str(), summary["expect"].size(), failed);
  if (const int errored = summary.value("trials_errored", 0); errored > 0)
    std::printf("    ERRORED %d of %d trials (sim_error, error or strategy_error; their records are kept): exit 1\n",
                errored, summary["trials"].get<int>());
  std::vector<std::string> quoted;
  for (const auto& x : summary["expect"])
    if (!x["pass"].get<bool>()) {
      const std::string cause = x.value("cause", "");
      std::printf("    FAILED %s %s = %s (bound %s..%s)%s\n", x["metric"].get<std::string>().c_str(),
                  x["stat"].get<std::string>().c_str(), x["value"].dump().c_str(),
                  x.contains("min") ? x["min"].dump().c_str() : "-inf",
                  x.contains("max") ? x["max"].dump().c_str() : "inf", cause.empty() ? "" : (": " + cause).c_str());
      if (!cause.empty()) quoted.push_back(cause);
    }
  if (summary.contains("warnings"))
    for (const auto& w : summary["warnings"]) {
      const std::string text = w.get<std::string>();
      const bool already = std::any_of(quoted.begin(), quoted.end(),
                                       [&](const std::string& c) { return c.find(text) != std::string::npos; });
      if (!already) std::printf("    warning: %s\n", text.c_str());
    }
}

Recorder open_recorder(const std::string& db_flag, const fs::path& out_dir, const std::string& command,
                       const std::string& command_line) {
  Recorder r;
  r.db = std::make_unique<results::ResultsDb>(db_flag.empty() ? out_dir / "results.sqlite" : fs::path(db_flag));
  r.provenance = results::current_provenance();
  r.command = command;
  r.command_line = command_line;
  return r;
}

harness::RunOutcome run_recorded(Recorder& rec, const Loaded& l, harness::RunOptions o, const std::string& scenario_key,
                                 const std::string& strategy) {
  results::RunRecord run;
  run.command = rec.command;
  run.command_line = rec.command_line;
  run.scenario = l.scenario.name;
  run.scenario_key = scenario_key;
  run.scenario_file = l.scenario.file.string();
  run.experiment = l.experiment->name;
  run.strategy = strategy;
  run.seed = o.seed.value_or(l.scenario.seed);
  run.trials_planned = harness::effective_trials(l.scenario, o);
  run.shard_index = o.shard_index;
  run.shard_count = o.shard_count;
  run.out_dir = o.out.string();
  run.params = l.params.to_json();
  std::int64_t id = 0;
  {
    const std::lock_guard lock(*rec.db_mutex);
    id = rec.db->begin_run(run, rec.provenance);
  }
  o.on_trial = [&rec, id](const harness::TrialRecord& record) {
    const std::lock_guard lock(*rec.db_mutex);
    rec.db->add_trial(id, record);
  };
  harness::RunOutcome outcome;
  try {
    outcome = harness::run_scenario(l.scenario, *l.experiment, l.params, o);
  } catch (const harness::TrialBug&) {
    const std::lock_guard lock(*rec.db_mutex);
    rec.db->finish_run(id, "failed", harness::kBugExitCode);
    throw;
  } catch (...) {
    const std::lock_guard lock(*rec.db_mutex);
    rec.db->finish_run(id, "failed", 2);
    throw;
  }
  const std::lock_guard lock(*rec.db_mutex);
  rec.db->finish_run(id, outcome.exit_code == 130 ? "interrupted" : "finished", outcome.exit_code);
  return outcome;
}

}  // namespace oac::app
