// `oacbench compare FILES... --strategies A,B[,...] --out DIR`: several grasp
// strategies on the same scenes and seeds, and the tests of their differences
// (docs/compare.md).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/command_support.hpp"
#include "app/subcommands.hpp"
#include "core/paths.hpp"
#include "experiments/experiments.hpp"
#include "harness/experiment.hpp"
#include "harness/runner.hpp"
#include "harness/scenario.hpp"
#include "results/compare.hpp"
#include "results/shards.hpp"

namespace oac::app {

namespace fs = std::filesystem;

namespace {

struct CompareArgs {
  std::vector<std::string> files;
  std::string strategies, out, db, paired = "any";
  int trials = 0, jobs = 0;
  long long seed = -1;
  bool quick = false;
};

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

int execute_compare(const CompareArgs& a, const std::string& command_line) {
  std::vector<std::string> strategies = split_list(a.strategies);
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
  for (const auto& f : a.files) {
    harness::Scenario s = harness::load_scenario(f);
    print_input_warnings(s);
    if (a.quick) s = harness::quick_variant(s);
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
  Recorder rec = open_recorder(a.db, a.out, "compare", command_line);
  harness::install_interrupt_handlers();
  std::vector<results::SceneRecords> scenes;
  for (const auto& p : plan) {
    results::SceneRecords sr{p.scene, p.file.string(), {}};
    for (std::size_t k = 0; k < strategies.size(); ++k) {
      harness::RunOptions o;
      // One level deep, so the report finds every run folder as in a suite.
      o.out = fs::path(a.out) / (p.scene + "-" + strategies[k]);
      o.jobs = a.jobs;
      if (a.trials > 0) o.trials = a.trials;
      if (a.seed >= 0) o.seed = static_cast<std::uint64_t>(a.seed);
      o.command_line = command_line;
      const auto outcome = run_recorded(rec, p.runs[k], o, p.scene + "-" + strategies[k], strategies[k]);
      if (outcome.exit_code == 130) return 130;
      // compare_statistics still takes the records as JSON (its success rules read metrics and details).
      std::vector<nlohmann::json> records;
      for (const auto& r : results::read_trial_records(o.out / "trials.jsonl")) records.push_back(harness::to_json(r));
      sr.by_strategy.push_back(std::move(records));
    }
    scenes.push_back(std::move(sr));
  }
  nlohmann::json result = results::compare_statistics(strategies, scenes, results::trial_success_from(a.paired));
  result["command"] = command_line;
  result["quick"] = a.quick;
  write_file_atomic(fs::path(a.out) / "compare.json", result.dump(2) + "\n");
  std::fputs(results::format_compare_table(result).c_str(), stdout);
  std::fflush(stdout);
  return run_report(a.out) == 0 ? 0 : 1;
}

}  // namespace

Subcommand add_compare(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  auto* compare = app.add_subcommand("compare", "Run several grasp strategies on the same scenes and seeds, and test their differences");
  compare->add_option("files", a->files, "scenario files (their scenes)")->required()->check(CLI::ExistingFile);
  compare->add_option("--strategies", a->strategies, "comma-separated: reflex, random, circle_brim (or experiment names)")->required();
  compare->add_option("--out", a->out, "output folder")->required();
  compare->add_option("--trials", a->trials, "trials per scene and strategy (default: the file's)")->check(CLI::Range(1, 10000000));
  compare->add_option("--seed", a->seed, "run seed (default: the file's)")->check(CLI::NonNegativeNumber);
  compare->add_option("--jobs,-j", a->jobs, "worker threads")->check(CLI::Range(0, 1024));
  compare->add_flag("--quick", a->quick, "the files' quick variant (quick_params, quick_trials)");
  compare->add_option("--paired-on", a->paired, "per-trial success of the paired test: any (an object grasped) or first (first attempt succeeded)")
      ->check(CLI::IsMember({"any", "first"}));
  compare->add_option("--db", a->db, "results database to append to (default: OUT/results.sqlite)");
  return {compare, [a](const std::string& command_line) { return execute_compare(*a, command_line); }};
}

}  // namespace oac::app
