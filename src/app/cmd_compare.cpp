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
#include "core/text.hpp"
#include "experiments/experiments.hpp"
#include "harness/experiment.hpp"
#include "harness/runner.hpp"
#include "harness/scenario.hpp"
#include "results/compare.hpp"
#include "results/shards.hpp"
#include "strategies/registry.hpp"

namespace oac::app {

namespace fs = std::filesystem;

namespace {

struct CompareArgs {
  std::vector<std::string> files;
  std::string strategies, strategies_file, out, db, paired = "any";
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
    std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    // "reflex, random" as typed with a space after the comma.
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (!item.empty()) out.push_back(item);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return out;
}

// One column of the comparison: its label and the `strategy:` it runs.
struct ComparedStrategy {
  std::string label;
  harness::StrategySpec spec;
};

[[noreturn]] void bad_strategies_flag(const std::string& message) {
  throw harness::InputError("--strategies", 0, "", message);
}

// An item of --strategies: a registered name, external:PATH (a program, or a
// .py file run with python3) or grasps:FILE.jsonl; PATH and FILE relative to
// the current directory.
ComparedStrategy strategy_from_item(const std::string& item) {
  ComparedStrategy c;
  auto existing_file = [&](const std::string& form, const std::string& path) {
    if (path.empty()) bad_strategies_flag(form + ": give a path, e.g. " + form + "my_strategy.py");
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) bad_strategies_flag("'" + item + "': no file '" + path + "'");
    return fs::absolute(path).lexically_normal().string();
  };
  if (item.rfind("external:", 0) == 0) {
    const std::string program = existing_file("external:", item.substr(9));
    c.spec.name = "external";
    c.spec.command = fs::path(program).extension() == ".py" ? std::vector<std::string>{"python3", program}
                                                             : std::vector<std::string>{program};
  } else if (item.rfind("grasps:", 0) == 0) {
    c.spec.name = "grasps_file";
    c.spec.params["grasps_file"] = existing_file("grasps:", item.substr(7));
  } else {
    c.spec.name = item;
    const auto names = strategies::builtin_strategies().names();
    if (!strategies::builtin_strategies().find(item))
      bad_strategies_flag("no strategy '" + item + "'" + harness::did_you_mean(item, names) + "; registered: " +
                          join(names) + "; or external:PATH, grasps:FILE.jsonl, or --strategies-file FILE.yaml");
  }
  c.label = harness::default_strategy_label(c.spec);
  return c;
}

std::vector<ComparedStrategy> compared_strategies(const CompareArgs& a) {
  std::vector<ComparedStrategy> out;
  if (a.strategies.empty() == a.strategies_file.empty())
    bad_strategies_flag("give the strategies either as --strategies A,B,... or as --strategies-file FILE.yaml");
  if (!a.strategies_file.empty()) {
    std::vector<harness::InputError> errors;
    for (auto& ls : harness::read_strategies_file(a.strategies_file, errors)) out.push_back({ls.label, ls.spec});
    if (!errors.empty()) throw harness::InputErrors(std::move(errors));
  } else {
    for (const auto& item : split_list(a.strategies)) {
      out.push_back(strategy_from_item(item));
      for (std::size_t k = 0; k + 1 < out.size(); ++k)
        if (out[k].label == out.back().label)
          bad_strategies_flag("two strategies have the label '" + out.back().label +
                              "'; to compare two parameter blocks of one strategy, label them in a --strategies-file");
    }
  }
  if (out.size() < 2)
    throw harness::InputError(a.strategies_file.empty() ? "--strategies" : a.strategies_file, 0, "",
                              "give at least two strategies to compare, got " + std::to_string(out.size()));
  return out;
}

int execute_compare(const CompareArgs& a, const std::string& command_line) {
  const std::vector<ComparedStrategy> strategies = compared_strategies(a);
  std::vector<std::string> labels;
  for (const auto& c : strategies) labels.push_back(c.label);
  const harness::Experiment& grasp = *experiments::builtin_registry().find("grasp");
  // Load and check every variant first: a bad file or strategy fails before any trial runs.
  struct Planned { std::string scene; fs::path file; std::vector<Loaded> runs; };
  std::vector<Planned> plan;
  std::vector<harness::InputError> errors;
  std::vector<std::string> notes;  // printed once the plan holds
  for (const auto& f : a.files) {
    harness::Scenario s = harness::load_scenario(f);
    print_input_warnings(s);
    if (a.quick) s = harness::quick_variant(s);
    Planned p{scene_name(f), f, {}};
    for (const auto& c : strategies) {
      const strategies::StrategyEntry* entry = strategies::builtin_strategies().find(c.spec.name);
      // An unknown name (of a strategies file) is check_strategy's to report, at its line.
      static const std::vector<harness::ParamDecl> none;
      results::StrategyVariant v = results::strategy_variant(s, grasp, c.spec, entry ? entry->params : none, errors);
      for (const auto& name : v.dropped)
        notes.push_back("note: " + p.scene + ": " + c.label + " does not declare parameter '" + name + "'; dropped for it");
      for (const auto& name : v.overridden)
        notes.push_back("note: " + p.scene + ": " + c.label + ": its strategy block sets '" + name +
                        "'; the file's value is not used");
      harness::Params params = harness::validate_against(v.scenario, grasp, errors);
      p.runs.push_back({std::move(v.scenario), &grasp, std::move(params)});
    }
    plan.push_back(std::move(p));
  }
  // A strategies file's problem is found once per scene: InputErrors reports it once.
  if (!errors.empty()) throw harness::InputErrors(std::move(errors));
  for (const auto& note : notes) std::printf("%s\n", note.c_str());
  Recorder rec = open_recorder(a.db, a.out, "compare", command_line);
  harness::install_interrupt_handlers();
  std::vector<results::SceneRecords> scenes;
  int errored = 0;  // trials that errored in any run: they make compare exit 1 as they make run
  for (const auto& p : plan) {
    results::SceneRecords sr{p.scene, p.file.string(), {}};
    for (std::size_t k = 0; k < strategies.size(); ++k) {
      harness::RunOptions o;
      // One level deep, so the report finds every run folder as in a suite.
      o.out = fs::path(a.out) / (p.scene + "-" + labels[k]);
      o.jobs = a.jobs;
      if (a.trials > 0) o.trials = a.trials;
      if (a.seed >= 0) o.seed = static_cast<std::uint64_t>(a.seed);
      o.command_line = command_line;
      const auto outcome = run_recorded(rec, p.runs[k], o, p.scene + "-" + labels[k], labels[k]);
      if (outcome.exit_code == 130) return 130;
      errored += outcome.summary.value("trials_errored", 0);
      // compare_statistics still takes the records as JSON (its success rules read metrics and details).
      std::vector<nlohmann::json> records;
      for (const auto& r : results::read_trial_records(o.out / "trials.jsonl")) records.push_back(harness::to_json(r));
      sr.by_strategy.push_back(std::move(records));
    }
    scenes.push_back(std::move(sr));
  }
  nlohmann::json result = results::compare_statistics(labels, scenes, results::trial_success_from(a.paired));
  result["command"] = command_line;
  result["quick"] = a.quick;
  write_file_atomic(fs::path(a.out) / "compare.json", result.dump(2) + "\n");
  std::fputs(results::format_compare_table(result).c_str(), stdout);
  std::fflush(stdout);
  if (errored > 0) std::printf("ERRORED %d trials in all (their records are kept): exit 1\n", errored);
  return run_report(a.out) == 0 && errored == 0 ? 0 : 1;
}

}  // namespace

Subcommand add_compare(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  auto* compare = app.add_subcommand("compare", "Run several grasp strategies on the same scenes and seeds, and test their differences");
  compare->add_option("files", a->files, "scenario files (their scenes)")->required()->check(CLI::ExistingFile);
  auto* list = compare->add_option("--strategies", a->strategies,
                                   "comma-separated: registered strategies (oacbench list), external:PROGRAM (a .py runs "
                                   "with python3), grasps:FILE.jsonl");
  compare->add_option("--strategies-file", a->strategies_file,
                      "a YAML file with a labelled `strategy:` block per strategy (docs/compare.md)")
      ->check(CLI::ExistingFile)
      ->excludes(list);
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
