#include "app/commands.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "app/experiment_docs.hpp"
#include "core/paths.hpp"
#include "experiments/experiments.hpp"
#include "harness/runner.hpp"
#include "harness/scenario.hpp"
#include "results/baseline.hpp"
#include "results/compare.hpp"
#include "results/database.hpp"
#include "results/shards.hpp"
#include "render/calibration.hpp"
#include "render/image_io.hpp"
#include "render/stereo_renderer.hpp"
#include "sim/objects.hpp"

namespace oac::app {

namespace fs = std::filesystem;

namespace {

struct Loaded {
  harness::Scenario scenario;
  const harness::Experiment* experiment;
  harness::Params params;
};

// Warnings about a file (objects overlapping at their start poses): the run goes on.
void print_input_warnings(const harness::Scenario& s) {
  std::fflush(stdout);  // after the lines before it, when both go to one file
  for (const auto& w : s.warnings) std::fprintf(stderr, "%s\n", w.text().c_str());
}

// Loads and checks a scenario; `quick` gives the variant `suite --quick` runs.
// Both variants are always checked, so a bad quick_params fails validation too.
// Every problem of the file, the schema's and the experiment's, comes in one
// InputErrors.
Loaded load_checked(const fs::path& file, bool quick = false) {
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

// FILE:LINE: field: reason, one line per problem (all of a file's, for InputErrors).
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

// The folder name of a shipped scenario in a suite: its path under scenarios/.
std::string suite_name(const fs::path& file) {
  std::string rel = fs::relative(file, scenarios_dir()).replace_extension("").string();
  std::replace(rel.begin(), rel.end(), '/', '-');
  return rel;
}

std::string python_interpreter() {
  // Debian's python3 has matplotlib; a pyenv python3 first on PATH may not.
  return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

int run_report(const fs::path& dir, const std::string& options = "") {
  const std::string cmd = python_interpreter() + " " + shell_quote((tools_dir() / "report.py").string()) + " " +
                          shell_quote(dir.string()) + (options.empty() ? "" : " " + options);
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::fprintf(stderr, "report failed (%s)\n", cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 2;
  }
  return 0;
}

// One line per run, then its failed expectations (with their cause, when a
// warning explains them) and the warnings no failure quoted.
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
  std::printf("%-40s %-16s trials %3d ok %3d sim_error %2d  %sexpectations %zu, failed %d\n",
              summary["scenario"].get<std::string>().c_str(), summary["experiment"].get<std::string>().c_str(),
              summary["trials"].get<int>(), summary["trials_ok"].get<int>(), summary["trials_sim_error"].get<int>(),
              totals.c_str(), summary["expect"].size(), failed);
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

std::string joined_command(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) {
    if (i) s += ' ';
    s += argv[i];
  }
  return s;
}

// The results database of a command (docs/results-db.md): --db PATH, else
// results.sqlite in the command's output folder.
struct Recorder {
  std::unique_ptr<results::ResultsDb> db;
  // One connection, and a transaction per call: scenarios run at once take turns.
  std::unique_ptr<std::mutex> db_mutex = std::make_unique<std::mutex>();
  results::Provenance provenance;
  std::string command, command_line;
};

Recorder open_recorder(const std::string& db_flag, const fs::path& out_dir, const std::string& command,
                       const std::string& command_line) {
  Recorder r;
  r.db = std::make_unique<results::ResultsDb>(db_flag.empty() ? out_dir / "results.sqlite" : fs::path(db_flag));
  r.provenance = results::current_provenance();
  r.command = command;
  r.command_line = command_line;
  return r;
}

// Runs a scenario and appends the run and each trial, as it finishes, to the database.
harness::RunOutcome run_recorded(Recorder& rec, const Loaded& l, harness::RunOptions o, const std::string& scenario_key,
                                 const std::string& strategy = "") {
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
  o.on_trial = [&rec, id](const nlohmann::json& record) {
    const std::lock_guard lock(*rec.db_mutex);
    rec.db->add_trial(id, record);
  };
  harness::RunOutcome outcome;
  try {
    outcome = harness::run_scenario(l.scenario, *l.experiment, l.params, o);
  } catch (...) {
    const std::lock_guard lock(*rec.db_mutex);
    rec.db->finish_run(id, "failed", 2);
    throw;
  }
  const std::lock_guard lock(*rec.db_mutex);
  rec.db->finish_run(id, outcome.exit_code == 130 ? "interrupted" : "finished", outcome.exit_code);
  return outcome;
}

// A scene's folder name under compare's output: its suite name when shipped, else the file stem.
std::string scene_name(const fs::path& file) {
  const fs::path rel = fs::weakly_canonical(file).lexically_relative(fs::weakly_canonical(scenarios_dir()));
  if (!rel.empty() && *rel.begin() != "..") return suite_name(scenarios_dir() / rel);
  return file.stem().string();
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const auto comma = text.find(',', pos);
    const std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    if (!item.empty()) out.push_back(item);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return out;
}

}  // namespace

int main_entry(int argc, char** argv) {
  sim::install_mujoco_handlers();
  CLI::App app{"oacbench: the PACO-PLUS D4.1.2 experiments as scored, repeatable MuJoCo scenarios"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("oacbench ") + OACBENCH_VERSION + ", MuJoCo " + mj_versionString());

  std::string list_experiment;
  bool list_markdown = false;
  auto* list = app.add_subcommand("list", "List the experiments, object types and shipped scenarios; "
                                          "with EXPERIMENT, its parameters and metrics");
  list->add_option("experiment", list_experiment, "an experiment: print its parameters and metrics");
  list->add_flag("--markdown", list_markdown, "print the experiment's section of docs/scenarios.md instead");

  std::string docs_file;
  bool docs_check = false;
  auto* docs = app.add_subcommand("docs", "Rewrite the experiment tables of docs/scenarios.md from the declarations");
  docs->add_option("file", docs_file, "the page (docs/scenarios.md), between its generated-part markers")
      ->required()
      ->check(CLI::ExistingFile);
  docs->add_flag("--check", docs_check, "write nothing; exit 1 when the page's tables differ from the declarations");

  std::vector<std::string> validate_files;
  auto* validate = app.add_subcommand("validate", "Check scenario files against the schema (exit 2 with FILE:LINE: field: reason)");
  validate->add_option("files", validate_files, "scenario files")->required()->check(CLI::ExistingFile);

  std::string run_file;
  harness::RunOptions run_opts;
  std::string run_out;
  std::string run_frames;
  int run_trials = 0;
  long long run_seed = -1;
  auto* run = app.add_subcommand("run", "Run one scenario's trials and write trials.jsonl and summary.json");
  run->add_option("file", run_file, "scenario file")->required();
  run->add_option("--out", run_out, "output folder")->required();
  run->add_option("--trials", run_trials, "number of trials (default: the scenario's)")->check(CLI::Range(1, 10000000));
  run->add_option("--seed", run_seed, "run seed (default: the scenario's)")->check(CLI::NonNegativeNumber);
  run->add_option("--jobs,-j", run_opts.jobs, "worker threads (default: the core count)")->check(CLI::Range(0, 1024));
  run->add_option("--frames", run_frames, "also record a stereo image sequence of every trial into this folder");
  run->add_option("--every", run_opts.frame_every, "seconds of simulated time between recorded frames")->check(CLI::PositiveNumber);
  run->add_flag("--resume", run_opts.resume, "run only the trials missing from an interrupted run in --out");
  std::string run_shard, run_db;
  run->add_option("--shard", run_shard, "K/N: run only the trials i with i % N == K (0-based; merge puts the shards together)");
  run->add_option("--db", run_db, "results database to append to (default: OUT/results.sqlite)");

  bool suite_quick = false;
  std::string suite_out;
  int suite_jobs = 0, suite_scenarios = 1;
  std::string suite_filter;
  auto* suite = app.add_subcommand("suite", "Run every shipped scenario, then write the report");
  suite->add_flag("--quick", suite_quick, "fewer trials per scenario (the test suite uses this)");
  suite->add_option("--out", suite_out, "output folder")->required();
  suite->add_option("--jobs,-j", suite_jobs, "worker threads per scenario")->check(CLI::Range(0, 1024));
  suite->add_option("--scenarios-at-once", suite_scenarios,
                    "scenarios run at the same time, each with --jobs threads (default 1; results do not depend on it)")
      ->check(CLI::Range(1, 64));
  suite->add_option("--filter", suite_filter, "only scenarios whose name contains this text");
  std::string suite_db;
  suite->add_option("--db", suite_db, "results database to append to (default: OUT/results.sqlite)");

  std::vector<std::string> compare_files;
  std::string compare_strategies, compare_out, compare_db, compare_paired = "any";
  int compare_trials = 0, compare_jobs = 0;
  long long compare_seed = -1;
  bool compare_quick = false;
  auto* compare = app.add_subcommand("compare", "Run several grasp strategies on the same scenes and seeds, and test their differences");
  compare->add_option("files", compare_files, "scenario files (their scenes)")->required()->check(CLI::ExistingFile);
  compare->add_option("--strategies", compare_strategies, "comma-separated: reflex, random, circle_brim (or experiment names)")->required();
  compare->add_option("--out", compare_out, "output folder")->required();
  compare->add_option("--trials", compare_trials, "trials per scene and strategy (default: the file's)")->check(CLI::Range(1, 10000000));
  compare->add_option("--seed", compare_seed, "run seed (default: the file's)")->check(CLI::NonNegativeNumber);
  compare->add_option("--jobs,-j", compare_jobs, "worker threads")->check(CLI::Range(0, 1024));
  compare->add_flag("--quick", compare_quick, "the files' quick variant (quick_params, quick_trials)");
  compare->add_option("--paired-on", compare_paired, "per-trial success of the paired test: any (an object grasped) or first (first attempt succeeded)")
      ->check(CLI::IsMember({"any", "first"}));
  compare->add_option("--db", compare_db, "results database to append to (default: OUT/results.sqlite)");

  std::vector<std::string> merge_dirs;
  std::string merge_out;
  auto* merge = app.add_subcommand("merge", "Merge the output folders of run --shard K/N into one run's trials.jsonl and summary.json");
  merge->add_option("dirs", merge_dirs, "the shards' output folders")->required()->check(CLI::ExistingDirectory);
  merge->add_option("--out", merge_out, "output folder")->required();

  auto* baseline = app.add_subcommand("baseline", "Metric baselines");
  baseline->require_subcommand(1);
  std::string baseline_dir, baseline_to;
  auto* baseline_save = baseline->add_subcommand("save", "Store each scenario's metric means with their spread");
  baseline_save->add_option("dir", baseline_dir, "results folder of run or suite")->required()->check(CLI::ExistingDirectory);
  baseline_save->add_option("--to", baseline_to, "baseline file (JSON)")->required();

  std::string check_dir, check_against;
  results::CheckRule check_rule;
  auto* check = app.add_subcommand("check", "Fail (exit 1) when a metric moved beyond its noise from a baseline, a scenario of it "
                                             "is missing, or nothing was compared");
  check->add_option("dir", check_dir, "results folder of run or suite")->required()->check(CLI::ExistingDirectory);
  check->add_option("--against", check_against, "baseline file (baseline save)")->required()->check(CLI::ExistingFile);
  check->add_option("--z", check_rule.z, "z of the interval (default 3.29, two-sided 99.9 %)")->check(CLI::PositiveNumber);
  check->add_flag("--allow-missing", check_rule.allow_missing_scenarios,
                  "scenarios of the baseline that are not in DIR are reported, not failures (checking part of a suite)");
  check->add_flag("--allow-nothing-compared", check_rule.allow_nothing_compared,
                  "pass even when no metric of the baseline was found in DIR");

  std::string render_file, render_out;
  int render_frames = 50;
  double render_every = 0.1;
  bool render_depth = false;
  auto* render_cmd = app.add_subcommand(
      "render", "Render trial 0 of a scenario (the trial `run` makes first, same seed) as a stereo PNG sequence with its "
                "calibration, into OUT/trial0000 (docs/rendering.md)");
  render_cmd->add_option("file", render_file, "scenario file")->required();
  render_cmd->add_option("--out", render_out, "output folder: trial0000/ holds the frames, run/ the trial's results")
      ->required();
  render_cmd->add_option("--frames", render_frames, "number of frames at most (fewer when the trial ends first)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  render_cmd->add_option("--every", render_every, "seconds of simulated time between frames")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  render_cmd->add_flag("--depth", render_depth,
                       "also write both cameras' depth: _depth.png (16-bit, mm) and _depth.yml.gz (float, m)");

  std::string report_dir;
  bool report_embed = false, report_no_plots = false, report_source_figures_only = false;
  int report_max_images = 0;
  auto* report = app.add_subcommand("report", "Write report.html (tables, plots, images) for a results folder (docs/report.md)");
  report->add_option("dir", report_dir, "results folder of run or suite")->required()->check(CLI::ExistingDirectory);
  // Passed on to tools/report.py, which owns their defaults.
  report->add_flag("--embed", report_embed, "put plots and images into the page as base64 (one self-contained file)");
  report->add_flag("--no-plots", report_no_plots, "skip matplotlib: no plots, for speed");
  report->add_flag("--source-figures-only", report_source_figures_only,
                   "draw the source papers' figures but not one plot per metric");
  auto* report_max_images_option =
      report->add_option("--max-images", report_max_images, "stereo images shown per scenario (default 24)")
          ->check(CLI::Range(0, 1000000));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }

  try {
    if (list->parsed()) {
      const auto& registry = experiments::builtin_registry();
      if (!list_experiment.empty()) {
        const harness::Experiment* e = registry.find(list_experiment);
        if (!e) {
          std::vector<std::string> known;
          for (const auto& x : registry.all()) known.push_back(x.name);
          std::string names;
          for (const auto& k : known) names += (names.empty() ? "" : ", ") + k;
          std::fprintf(stderr, "list: unknown experiment '%s'%s; known: %s\n", list_experiment.c_str(),
                       harness::did_you_mean(list_experiment, known).c_str(), names.c_str());
          return 2;
        }
        std::fputs((list_markdown ? experiment_markdown(*e) : experiment_listing(*e)).c_str(), stdout);
        return 0;
      }
      if (list_markdown) {
        std::fputs(experiments_markdown(registry).c_str(), stdout);
        return 0;
      }
      std::printf("Experiments:\n");
      for (const auto& e : experiments::builtin_registry().all())
        std::printf("  %-18s %s\n", e.name.c_str(), e.description.c_str());
      std::printf("\nRobot bundles:\n");
      for (const auto& b : sim::robot_bundles()) std::printf("  %-18s %s\n", b.name.c_str(), b.description.c_str());
      std::printf("\nObject types:\n");
      for (const auto& t : sim::object_types()) std::printf("  %-18s %s\n", t.name.c_str(), t.description.c_str());
      std::printf("\nShipped scenarios (%s):\n", scenarios_dir().c_str());
      for (const auto& f : shipped_scenarios()) std::printf("  %s\n", fs::relative(f, scenarios_dir()).c_str());
      std::printf("\n`oacbench list EXPERIMENT` prints an experiment's parameters and metrics.\n");
      return 0;
    }
    if (docs->parsed()) {
      const std::string text = read_text_file(docs_file);
      const std::string updated = with_generated_part(text, experiments_markdown(experiments::builtin_registry()), docs_file);
      const int line = first_difference(text, updated);
      if (docs_check) {
        if (line == 0) return 0;
        std::fprintf(stderr,
                     "%s:%d: the experiment tables differ from the parameter and metric declarations in "
                     "src/experiments/; regenerate them with tools/update_docs.sh (oacbench docs %s)\n",
                     docs_file.c_str(), line, docs_file.c_str());
        return 1;
      }
      if (line == 0) {
        std::printf("%s: up to date\n", docs_file.c_str());
        return 0;
      }
      std::ofstream out(docs_file, std::ios::binary | std::ios::trunc);
      out << updated;
      if (!out.flush()) {
        std::fprintf(stderr, "%s: cannot write the file\n", docs_file.c_str());
        return 2;
      }
      std::printf("%s: experiment tables rewritten (from line %d)\n", docs_file.c_str(), line);
      return 0;
    }
    if (validate->parsed()) {
      int rc = 0;
      for (const auto& f : validate_files) {
        try {
          load_checked(f);
          std::printf("%s: ok\n", f.c_str());
        } catch (const harness::InputError& err) {
          print_input_error(err);
          rc = 2;
        }
      }
      return rc;
    }
    if (run->parsed()) {
      Loaded l = load_checked(run_file);
      run_opts.out = run_out;
      run_opts.frames = run_frames;
      if (run_trials > 0) run_opts.trials = run_trials;
      if (run_seed >= 0) run_opts.seed = static_cast<std::uint64_t>(run_seed);
      run_opts.command_line = joined_command(argc, argv);
      if (!run_shard.empty()) {
        const results::Shard shard = results::parse_shard(run_shard);
        run_opts.shard_index = shard.index;
        run_opts.shard_count = shard.count;
      }
      Recorder rec = open_recorder(run_db, run_out, "run", run_opts.command_line);
      harness::install_interrupt_handlers();
      const auto outcome = run_recorded(rec, l, run_opts, l.scenario.name);
      if (outcome.exit_code == 130) {
        std::fprintf(stderr, "interrupted: finished trials are in %s/trials.jsonl; --resume continues\n", run_out.c_str());
        return 130;
      }
      print_summary_line(outcome.summary);
      if (run_opts.shard_count > 1 && outcome.exit_code == 1) {
        // A shard holds only some trials; its expectations are judged after merge.
        std::printf("    (shard %d/%d: expectations are judged on the merged run)\n", run_opts.shard_index, run_opts.shard_count);
        return 0;
      }
      return outcome.exit_code;
    }
    if (suite->parsed()) {
      std::vector<Loaded> scenarios;
      bool bad = false;
      for (const auto& f : shipped_scenarios()) {
        if (!suite_filter.empty() && suite_name(f).find(suite_filter) == std::string::npos) continue;
        try {
          scenarios.push_back(load_checked(f, suite_quick));
        } catch (const harness::InputError& err) {
          print_input_error(err);
          bad = true;
        }
      }
      if (bad) return 2;
      Recorder rec = open_recorder(suite_db, suite_out, "suite", joined_command(argc, argv));
      harness::install_interrupt_handlers();
      // Most quick scenarios are one trial, so one at a time leaves cores idle;
      // each scenario's numbers depend only on its own seed and trials.
      int rc = 0;
      bool interrupted = false;
      std::exception_ptr failure;
      std::mutex progress;
      std::size_t next = 0;
      auto worker = [&] {
        for (;;) {
          std::size_t k = 0;
          {
            const std::lock_guard lock(progress);
            if (next >= scenarios.size() || interrupted || failure) return;
            k = next++;
          }
          const Loaded& l = scenarios[k];
          harness::RunOptions o;
          o.out = fs::path(suite_out) / suite_name(l.scenario.file);
          o.jobs = suite_jobs;
          o.command_line = joined_command(argc, argv);
          try {
            const auto outcome = run_recorded(rec, l, o, suite_name(l.scenario.file));
            const std::lock_guard lock(progress);
            if (outcome.exit_code == 130) {
              interrupted = true;
              return;
            }
            print_summary_line(outcome.summary);
            std::fflush(stdout);
            rc = std::max(rc, outcome.exit_code);
          } catch (...) {
            const std::lock_guard lock(progress);
            if (!failure) failure = std::current_exception();
            return;
          }
        }
      };
      const std::size_t workers = std::min<std::size_t>(static_cast<std::size_t>(suite_scenarios), scenarios.size());
      if (workers <= 1) {
        worker();
      } else {
        std::vector<std::thread> pool;
        for (std::size_t w = 0; w < workers; ++w) pool.emplace_back(worker);
        for (auto& t : pool) t.join();
      }
      if (failure) std::rethrow_exception(failure);
      if (interrupted) return 130;
      // The quick suite is the tests' run: its report draws the source figures
      // (their code runs on real results) but not one plot per metric, which
      // took about 8 of its 18 minutes; the full suite draws everything.
      const int report_rc = run_report(suite_out, suite_quick ? "--source-figures-only" : "");
      return std::max(rc, report_rc == 0 ? 0 : 1);
    }
    if (render_cmd->parsed()) {
      Loaded l = load_checked(render_file);
      harness::RunOptions o;
      o.out = fs::path(render_out) / "run";
      o.trials = 1;
      o.jobs = 1;
      o.frames = render_out;
      o.frame_every = render_every;
      o.max_frames = render_frames;
      o.frame_depth = render_depth;
      harness::install_interrupt_handlers();
      harness::run_scenario(l.scenario, *l.experiment, l.params, o);
      // The frame recorder wrote calibration.yaml and frames.csv with the first frame.
      const fs::path frames = fs::path(render_out) / "trial0000";
      if (!fs::exists(frames / "frames.csv")) {
        std::fprintf(stderr,
                     "render: trial 0 drew no frame: experiment %s does not step the cell's physics through the "
                     "trial (it simulates in a model of its own, or not at all)\n",
                     l.scenario.experiment.c_str());
        return 1;
      }
      if (std::system("command -v ffmpeg >/dev/null 2>&1") == 0) {
        const double fps = std::clamp(1.0 / render_every, 1.0, 60.0);
        for (const char* side : {"left", "right"}) {
          const std::string cmd = "ffmpeg -loglevel error -y -framerate " + std::to_string(fps) + " -i " +
                                  shell_quote((frames / (std::string("frame%05d_") + side + ".png")).string()) +
                                  " -pix_fmt yuv420p -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' " +
                                  shell_quote((frames / (std::string(side) + ".mp4")).string());
          if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "ffmpeg failed for the %s sequence\n", side);
        }
      }
      std::printf("frames: %s\n", frames.c_str());
      return 0;
    }
    if (report->parsed()) {
      std::string options;
      if (report_embed) options += " --embed";
      if (report_no_plots) options += " --no-plots";
      if (report_source_figures_only) options += " --source-figures-only";
      if (report_max_images_option->count() > 0) options += " --max-images " + std::to_string(report_max_images);
      return run_report(report_dir, options.empty() ? options : options.substr(1));
    }
    if (compare->parsed()) {
      std::vector<std::string> strategies = split_list(compare_strategies);
      std::vector<std::string> experiments;
      for (const auto& name : strategies) {
        const std::string e = results::strategy_experiment(name);
        if (e.empty() || !experiments::builtin_registry().find(e)) {
          std::fprintf(stderr, "--strategies: unknown strategy '%s' (known: reflex, random, circle_brim)\n", name.c_str());
          return 2;
        }
        experiments.push_back(e);
      }
      if (strategies.size() < 2) {
        std::fprintf(stderr, "--strategies: give at least two\n");
        return 2;
      }
      // Load everything first: a bad file fails before any trial runs.
      struct Planned { std::string scene; fs::path file; std::vector<Loaded> runs; };
      std::vector<Planned> plan;
      for (const auto& f : compare_files) {
        harness::Scenario s = harness::load_scenario(f);
        print_input_warnings(s);
        if (compare_quick) s = harness::quick_variant(s);
        Planned p{scene_name(f), f, {}};
        for (std::size_t k = 0; k < strategies.size(); ++k) {
          const harness::Experiment* e = experiments::builtin_registry().find(experiments[k]);
          std::vector<std::string> dropped;
          harness::Scenario v = results::strategy_variant(s, *e, dropped);
          for (const auto& name : dropped)
            std::printf("note: %s: %s does not declare parameter '%s'; dropped for it\n", p.scene.c_str(), strategies[k].c_str(),
                        name.c_str());
          harness::Params params = harness::validate_against(v, *e);
          p.runs.push_back({std::move(v), e, std::move(params)});
        }
        plan.push_back(std::move(p));
      }
      Recorder rec = open_recorder(compare_db, compare_out, "compare", joined_command(argc, argv));
      harness::install_interrupt_handlers();
      std::vector<results::SceneRecords> scenes;
      for (const auto& p : plan) {
        results::SceneRecords sr{p.scene, p.file.string(), {}};
        for (std::size_t k = 0; k < strategies.size(); ++k) {
          harness::RunOptions o;
          // One level deep, so the report finds every run folder as in a suite.
          o.out = fs::path(compare_out) / (p.scene + "-" + strategies[k]);
          o.jobs = compare_jobs;
          if (compare_trials > 0) o.trials = compare_trials;
          if (compare_seed >= 0) o.seed = static_cast<std::uint64_t>(compare_seed);
          o.command_line = joined_command(argc, argv);
          const auto outcome = run_recorded(rec, p.runs[k], o, p.scene + "-" + strategies[k], strategies[k]);
          if (outcome.exit_code == 130) return 130;
          sr.by_strategy.push_back(results::read_trial_records(o.out / "trials.jsonl"));
        }
        scenes.push_back(std::move(sr));
      }
      nlohmann::json result = results::compare_statistics(strategies, scenes, results::trial_success_from(compare_paired));
      result["command"] = joined_command(argc, argv);
      result["quick"] = compare_quick;
      write_file_atomic(fs::path(compare_out) / "compare.json", result.dump(2) + "\n");
      std::fputs(results::format_compare_table(result).c_str(), stdout);
      std::fflush(stdout);
      return run_report(compare_out) == 0 ? 0 : 1;
    }
    if (merge->parsed()) {
      std::vector<fs::path> dirs(merge_dirs.begin(), merge_dirs.end());
      const auto outcome = results::merge_shards(dirs, merge_out, experiments::builtin_registry(), joined_command(argc, argv));
      print_summary_line(outcome.summary);
      return outcome.exit_code;
    }
    if (baseline_save->parsed()) {
      const nlohmann::json b = results::make_baseline(baseline_dir);
      if (b["scenarios"].empty()) {
        std::fprintf(stderr, "baseline: no summary.json under %s\n", baseline_dir.c_str());
        return 2;
      }
      if (fs::path(baseline_to).has_parent_path()) fs::create_directories(fs::path(baseline_to).parent_path());
      write_file_atomic(baseline_to, b.dump(2) + "\n");
      std::printf("baseline: %zu scenarios -> %s\n", b["scenarios"].size(), baseline_to.c_str());
      return 0;
    }
    if (check->parsed()) {
      const nlohmann::json b = results::load_baseline(check_against);
      const results::CheckReport r = results::check_against(check_dir, b, check_rule);
      std::fputs(results::format_check_report(r).c_str(), stdout);
      return r.passed() ? 0 : 1;
    }
  } catch (const harness::InputError& err) {
    print_input_error(err);
    return 2;
  } catch (const sim::ModelError& err) {
    std::fprintf(stderr, "model error: %s\n", err.what());
    return 2;
  } catch (const std::exception& err) {
    std::fprintf(stderr, "error: %s\n", err.what());
    return 2;
  }
  return 0;
}

}  // namespace oac::app
