// `oacbench list [EXPERIMENT] [--markdown]`: the experiments, robot bundles,
// object types and shipped scenarios; with EXPERIMENT, its parameters and metrics.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/command_support.hpp"
#include "app/experiment_docs.hpp"
#include "app/subcommands.hpp"
#include "core/paths.hpp"
#include "experiments/experiments.hpp"
#include "harness/scenario.hpp"
#include "sim/objects.hpp"
#include "sim/workcell.hpp"
#include "strategies/registry.hpp"

namespace oac::app {

namespace fs = std::filesystem;

namespace {

struct ListArgs {
  std::string experiment;
  bool markdown = false;
};

int execute_list(const ListArgs& a) {
  const auto& registry = experiments::builtin_registry();
  if (!a.experiment.empty()) {
    const harness::Experiment* e = registry.find(a.experiment);
    if (!e) {
      if (const auto* strategy = strategies::builtin_strategies().find(a.experiment)) {
        std::fputs((a.markdown ? strategy_markdown(*strategy) : strategy_listing(*strategy)).c_str(), stdout);
        return 0;
      }
      std::vector<std::string> known;
      for (const auto& x : registry.all()) known.push_back(x.name);
      for (const auto& x : strategies::builtin_strategies().all()) known.push_back(x.name);
      std::string names;
      for (const auto& k : known) names += (names.empty() ? "" : ", ") + k;
      std::fprintf(stderr, "list: no experiment or strategy '%s'%s; known: %s\n", a.experiment.c_str(),
                   harness::did_you_mean(a.experiment, known).c_str(), names.c_str());
      return 2;
    }
    std::fputs((a.markdown ? experiment_markdown(*e) : experiment_listing(*e)).c_str(), stdout);
    return 0;
  }
  if (a.markdown) {
    std::fputs(experiments_markdown(registry).c_str(), stdout);
    return 0;
  }
  std::printf("Experiments:\n");
  for (const auto& e : experiments::builtin_registry().all())
    std::printf("  %-18s %s\n", e.name.c_str(), e.description.c_str());
  std::printf("\nStrategies (`strategy:` of a `grasp` scenario, docs/strategies.md):\n");
  for (const auto& e : strategies::builtin_strategies().all())
    std::printf("  %-18s %s\n", e.name.c_str(), e.description.c_str());
  std::printf("\nRobot bundles:\n");
  for (const auto& b : sim::robot_bundles()) std::printf("  %-18s %s\n", b.name.c_str(), b.description.c_str());
  std::printf("\nObject types:\n");
  for (const auto& t : sim::object_types()) std::printf("  %-18s %s\n", t.name.c_str(), t.description.c_str());
  std::printf("\nShipped scenarios (%s):\n", scenarios_dir().c_str());
  for (const auto& f : shipped_scenarios()) std::printf("  %s\n", fs::relative(f, scenarios_dir()).c_str());
  std::printf("\n`oacbench list EXPERIMENT` (or STRATEGY) prints its parameters and metrics.\n");
  return 0;
}

}  // namespace

Subcommand add_list(CLI::App& app) {
  auto a = std::make_shared<ListArgs>();
  auto* list = app.add_subcommand("list", "List the experiments, object types and shipped scenarios; "
                                          "with EXPERIMENT, its parameters and metrics");
  list->add_option("experiment", a->experiment, "an experiment: print its parameters and metrics");
  list->add_flag("--markdown", a->markdown, "print the experiment's section of docs/scenarios.md instead");
  return {list, [a](const std::string&) { return execute_list(*a); }};
}

}  // namespace oac::app
