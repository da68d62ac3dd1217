// `oacbench report DIR`: report.html for a results folder, written by
// tools/report.py (docs/report.md).
#include <memory>
#include <string>

#include "app/command_support.hpp"
#include "app/subcommands.hpp"

namespace oac::app {

namespace {

struct ReportArgs {
  std::string dir;
  bool embed = false, no_plots = false, source_figures_only = false;
  int max_images = 0;
  // Given or not: only a given --max-images is passed on.
  CLI::Option* max_images_option = nullptr;
};

int execute_report(const ReportArgs& a) {
  std::string options;
  if (a.embed) options += " --embed";
  if (a.no_plots) options += " --no-plots";
  if (a.source_figures_only) options += " --source-figures-only";
  if (a.max_images_option->count() > 0) options += " --max-images " + std::to_string(a.max_images);
  return run_report(a.dir, options.empty() ? options : options.substr(1));
}

}  // namespace

Subcommand add_report(CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  auto* report = app.add_subcommand("report", "Write report.html (tables, plots, images) for a results folder (docs/report.md)");
  report->add_option("dir", a->dir, "results folder of run or suite")->required()->check(CLI::ExistingDirectory);
  // Passed on to tools/report.py, which owns their defaults.
  report->add_flag("--embed", a->embed, "put plots and images into the page as base64 (one self-contained file)");
  report->add_flag("--no-plots", a->no_plots, "skip matplotlib: no plots, for speed");
  report->add_flag("--source-figures-only", a->source_figures_only,
                   "draw the source papers' figures but not one plot per metric");
  a->max_images_option = report->add_option("--max-images", a->max_images, "stereo images shown per scenario (default 24)")
                             ->check(CLI::Range(0, 1000000));
  return {report, [a](const std::string&) { return execute_report(*a); }};
}

}  // namespace oac::app
