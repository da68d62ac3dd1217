// `oacbench merge DIRS... --out DIR`: the shards of `run --shard K/N` put
// together into one run (docs/cluster.md).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/command_support.hpp"
#include "app/subcommands.hpp"
#include "experiments/experiments.hpp"
#include "results/shards.hpp"

namespace oac::app {

namespace fs = std::filesystem;

namespace {

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
};

int execute_merge(const MergeArgs& a, const std::string& command_line) {
  std::vector<fs::path> dirs(a.dirs.begin(), a.dirs.end());
  const auto outcome = results::merge_shards(dirs, a.out, experiments::builtin_registry(), command_line);
  print_summary_line(outcome.summary);
  return outcome.exit_code;
}

}  // namespace

Subcommand add_merge(CLI::App& app) {
  auto a = std::make_shared<MergeArgs>();
  auto* merge = app.add_subcommand("merge", "Merge the output folders of run --shard K/N into one run's trials.jsonl and summary.json");
  merge->add_option("dirs", a->dirs, "the shards' output folders")->required()->check(CLI::ExistingDirectory);
  merge->add_option("--out", a->out, "output folder")->required();
  return {merge, [a](const std::string& command_line) { return execute_merge(*a, command_line); }};
}

}  // namespace oac::app
