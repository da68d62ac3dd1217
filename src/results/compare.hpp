#pragma once
// `oacbench compare` (docs/compare.md): several grasp strategies on the same
// scenes with the same per-trial seeds, and the statistics that say whether
// their success differs by more than noise.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "harness/experiment.hpp"

namespace oac::results {

// The scenario as the grasping experiment `grasp` runs it with `strategy`
// (docs/compare.md, "The variant of a scene"): the same scene, cameras, seed
// and trial count; the experiment becomes `grasp` and the strategy `strategy`.
// Of the file's parameters (and quick parameters, and the parameters of its
// own `strategy:`), those `grasp` declares are kept; those the strategy
// declares (`strategy_params`) go to the strategy unless its block sets them;
// the others are dropped. Expectations are dropped (they belong to the file's
// experiment, and compare judges by its own statistics). A parameter given to
// the strategy is checked against its declaration here, at the scenario's
// line: one at fault is reported in `errors` and not passed on.
struct StrategyVariant {
  harness::Scenario scenario;
  std::vector<std::string> dropped;      // declared by neither (noted on stdout)
  std::vector<std::string> to_strategy;  // the file's, given to the strategy
  std::vector<std::string> overridden;   // declared by the strategy, but its block sets them
};
StrategyVariant strategy_variant(const harness::Scenario& s, const harness::Experiment& grasp,
                                 const harness::StrategySpec& strategy,
                                 const std::vector<harness::ParamDecl>& strategy_params,
                                 std::vector<harness::InputError>& errors);

// Which per-trial outcome the paired test compares.
enum class TrialSuccess {
  any,     // the trial grasped at least one object (metric successful > 0)
  first,   // its first attempt was a success
};
TrialSuccess trial_success_from(const std::string& name);  // "any" | "first"
bool trial_succeeded(const nlohmann::json& record, TrialSuccess rule);

// The trial records of each strategy on one scene, in the order of `strategies`.
struct SceneRecords {
  std::string scene;
  std::string file;
  std::vector<std::vector<nlohmann::json>> by_strategy;
};

// compare.json: per scene and strategy the statistics, per pair of strategies
// the exact McNemar test on the paired per-trial success, and the same over
// all scenes pooled ("overall"). Records are paired by trial index.
nlohmann::json compare_statistics(const std::vector<std::string>& strategies, const std::vector<SceneRecords>& scenes,
                                  TrialSuccess rule);

// The table printed on stdout.
std::string format_compare_table(const nlohmann::json& compare);

}  // namespace oac::results
