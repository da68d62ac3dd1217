#pragma once
// `oacbench compare` (docs/compare.md): several grasp strategies on the same
// scenes with the same per-trial seeds, and the statistics that say whether
// their success differs by more than noise.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "harness/experiment.hpp"

namespace oac::results {

// A strategy is an experiment that grasps on a scene.
struct StrategyName {
  std::string name;         // as the user types it
  std::string experiment;   // the registered experiment
};
// reflex -> grasp_reflex, random -> random_grasp, circle_brim -> circle_grasp.
const std::vector<StrategyName>& known_strategies();
// The experiment of a strategy name (or of an experiment name given as is);
// empty when unknown.
std::string strategy_experiment(const std::string& name);

// The scenario as strategy experiment `e` runs it: the same scene, cameras,
// seed and trial count; the experiment becomes e; parameters (and quick
// parameters) e does not declare are dropped and their names returned in
// `dropped`; expectations are dropped (they belong to the file's experiment,
// and compare judges by its own statistics).
harness::Scenario strategy_variant(const harness::Scenario& s, const harness::Experiment& e,
                                   std::vector<std::string>& dropped);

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
