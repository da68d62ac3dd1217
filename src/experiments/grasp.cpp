// `grasp`: one grasping experiment for every strategy (docs/strategies.md).
// The scenario names the strategy (`strategy:`, a registered name with its
// parameters, an external process, or a grasp file); the trial settles the
// scene, calibrates the F/T sensor and runs the exploration cycle of thesis
// §3.3 and §5.2 with it: the same scenes, seeds and physics for every
// strategy, as OMPL runs many planners on one problem. What a built-in
// strategy perceived is scored beside it (strategy_scoring.hpp).
#include <atomic>
#include <set>

#include "core/text.hpp"
#include "experiments/experiments.hpp"
#include "experiments/grasp_params.hpp"
#include "experiments/strategy_scoring.hpp"
#include "strategies/registry.hpp"

namespace oac::experiments {

namespace {

// The exploration group (by default the planner knows only what the strategy
// perceived: no ground truth) and the approach until touch of grasps that
// ask for it (the brim grasp's, under the names circle_grasp gives them).
struct GraspParams {
  ExplorationParams exploring = perceiving_exploration_params();

  template <class Visitor>
  void visit(Visitor& v) {
    exploring.visit(v);
    v("max_proposal_size", exploring.exploration.max_proposal_size,
      {.meaning = "more grasps than this in one answer of the strategy is a strategy error", .source = "ours",
       .min = 1.0, .max = 10000000.0});
    visit_touch_params(v, exploring.exploration.attempt);
  }
};

// The file the strategy block was written in: the scenario's, or a strategies
// file of `compare` (its lines and relative paths are that file's).
std::filesystem::path strategy_file(const harness::Scenario& s) {
  return s.strategy && !s.strategy->file.empty() ? s.strategy->file : s.file;
}

const strategies::StrategyEntry& entry_of(const harness::StrategySpec& spec) {
  const strategies::StrategyEntry* e = strategies::builtin_strategies().find(spec.name);
  if (!e) throw std::logic_error("strategy '" + spec.name + "' passed validation but is not registered");
  return *e;
}

// The strategy's effective parameters (validated before the run).
harness::Params strategy_params(const harness::Scenario& s, const strategies::StrategyEntry& entry,
                                std::vector<harness::InputError>& errors) {
  const harness::StrategySpec& spec = *s.strategy;
  auto line_of = [&](const std::string& key) {
    const auto it = spec.param_lines.find(key);
    return it == spec.param_lines.end() ? spec.line : it->second;
  };
  auto field_of = [](const std::string& key) { return "strategy." + key; };
  return harness::validate_param_values(spec.params, line_of, field_of, "strategy '" + entry.name + "'", entry.params,
                                        entry.check_params, strategy_file(s).string(), errors);
}

strategies::StrategySetup setup_of(const harness::Scenario& s, harness::Params params,
                                   const std::filesystem::path& run_dir) {
  strategies::StrategySetup setup;
  setup.params = std::move(params);
  setup.command = s.strategy->command;
  setup.scenario_name = s.name;
  setup.scenario_dir = strategy_file(s).parent_path();
  setup.run_dir = run_dir;
  return setup;
}

void check_strategy(const harness::Scenario& s, std::vector<harness::InputError>& errors) {
  const std::string file = s.file.string();
  if (!s.strategy) {
    errors.push_back(harness::InputError(file, s.experiment_line, "strategy",
                                         "experiment 'grasp' needs `strategy:`, one of " +
                                             join(strategies::builtin_strategies().names())));
    return;
  }
  const harness::StrategySpec& spec = *s.strategy;
  const std::string spec_file = strategy_file(s).string();
  const strategies::StrategyEntry* entry = strategies::builtin_strategies().find(spec.name);
  if (!entry) {
    const auto names = strategies::builtin_strategies().names();
    errors.push_back(harness::InputError(spec_file, spec.line, "strategy",
                                         "no strategy '" + spec.name + "'" + harness::did_you_mean(spec.name, names) +
                                             "; registered: " + join(names)));
    return;
  }
  if (spec.name != "external" && !spec.command.empty())
    errors.push_back(harness::InputError(spec_file, spec.line, "strategy.external", "only an external strategy has a command"));
  const std::size_t before = errors.size();
  harness::Params params = strategy_params(s, *entry, errors);
  if (errors.size() == before && entry->check_setup)
    entry->check_setup(setup_of(s, std::move(params), {}), spec_file, spec.line, errors);
}

nlohmann::json describe_strategy(const harness::Scenario& s) {
  const strategies::StrategyEntry& entry = entry_of(*s.strategy);
  std::vector<harness::InputError> ignored;  // validated before the run
  const harness::Params params = strategy_params(s, entry, ignored);
  nlohmann::json j{{"name", entry.name}, {"params", (entry.typed_params ? entry.typed_params(params) : params).to_json()}};
  if (!s.strategy->command.empty()) j["command"] = s.strategy->command;
  return j;
}

// The worker's strategy, for an entry that keeps one across trials (an
// external process started once per worker). The worker cache lasts one
// run of one scenario (harness::TrialWorker), so the strategy is that run's.
struct WorkerStrategy {
  std::unique_ptr<strategies::Strategy> strategy;
};

std::atomic<int> next_worker_index{0};

harness::TrialResult run_grasp(harness::TrialContext& ctx, const GraspParams& p) {
  const strategies::StrategyEntry& entry = entry_of(*ctx.scenario.strategy);
  std::vector<harness::InputError> ignored;  // validated before the run
  strategies::StrategySetup setup = setup_of(ctx.scenario, strategy_params(ctx.scenario, entry, ignored), ctx.run_dir);
  std::unique_ptr<strategies::Strategy> fresh;
  strategies::Strategy* strategy = nullptr;
  if (entry.keep_across_trials) {
    strategy = ctx.worker
                   .get<WorkerStrategy>([&] {
                     setup.worker = next_worker_index.fetch_add(1);
                     return std::make_unique<WorkerStrategy>(WorkerStrategy{entry.make(setup)});
                   })
                   .strategy.get();
  } else {
    fresh = entry.make(setup);
    strategy = fresh.get();
  }

  harness::TrialResult r = explore_trial(ctx, p.exploring, *strategy);
  // Ground truth in the robot's decisions is an oracle mode too: say so.
  r.details["strategy"]["scene_knowledge"] = choice_name(skills::kSceneKnowledgeNames, p.exploring.exploration.knowledge);
  if (p.exploring.exploration.knowledge == skills::SceneKnowledge::oracle) r.details["strategy"]["observation"] = "oracle";
  return r;
}

// Every metric a strategy or its scoring can report, once each.
std::vector<harness::MetricDecl> grasp_metrics() {
  std::vector<harness::MetricDecl> out = exploration_metric_names();
  std::set<std::string> seen;
  for (const auto& m : out) seen.insert(m.name);
  auto add = [&](const std::vector<harness::MetricDecl>& more) {
    for (const auto& m : more)
      if (seen.insert(m.name).second) out.push_back(m);
  };
  for (const auto& e : strategies::builtin_strategies().all()) add(e.metrics);
  add(circle_scoring_metric_decls());
  add(box_scoring_metric_decls());
  return out;
}

}  // namespace

harness::Experiment grasp_experiment() {
  harness::Experiment e;
  e.name = "grasp";
  e.description =
      "Any grasp strategy (`strategy:` a registered one, an external process or a grasp file) through the "
      "exploration cycle, on the same scenes, seeds and physics.";
  e.source = "thesis [F] §3.3, §5.2, §7; the strategies' own sources (oacbench list --strategies)";
  harness::set_params<GraspParams>(e);
  e.metrics = grasp_metrics();
  e.check_strategy = check_strategy;
  e.describe_strategy = describe_strategy;
  e.run_trial = harness::with_params<GraspParams>(run_grasp);
  e.default_camera = grasping_camera_rig();
  e.diagnose = diagnose_exploration_run;
  return e;
}

}  // namespace oac::experiments
