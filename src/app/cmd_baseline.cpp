// `oacbench baseline save DIR --to FILE`: each scenario's metric means with
// their spread, for `check` to compare later runs against.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "app/subcommands.hpp"
#include "core/paths.hpp"
#include "results/baseline.hpp"

namespace oac::app {

namespace fs = std::filesystem;

namespace {

struct BaselineSaveArgs {
  std::string dir, to;
};

int execute_baseline_save(const BaselineSaveArgs& a) {
  const nlohmann::json b = results::make_baseline(a.dir);
  if (b["scenarios"].empty()) {
    std::fprintf(stderr, "baseline: no summary.json under %s\n", a.dir.c_str());
    return 2;
  }
  if (fs::path(a.to).has_parent_path()) fs::create_directories(fs::path(a.to).parent_path());
  write_file_atomic(a.to, b.dump(2) + "\n");
  std::printf("baseline: %zu scenarios -> %s\n", b["scenarios"].size(), a.to.c_str());
  return 0;
}

}  // namespace

Subcommand add_baseline(CLI::App& app) {
  auto a = std::make_shared<BaselineSaveArgs>();
  auto* baseline = app.add_subcommand("baseline", "Metric baselines");
  baseline->require_subcommand(1);
  auto* save = baseline->add_subcommand("save", "Store each scenario's metric means with their spread");
  save->add_option("dir", a->dir, "results folder of run or suite")->required()->check(CLI::ExistingDirectory);
  save->add_option("--to", a->to, "baseline file (JSON)")->required();
  return {save, [a](const std::string&) { return execute_baseline_save(*a); }};
}

}  // namespace oac::app
