// `oacbench docs FILE [--check]`: rewrites (or compares) the experiment tables
// of docs/scenarios.md generated from the parameter and metric declarations.
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "app/experiment_docs.hpp"
#include "app/subcommands.hpp"
#include "core/paths.hpp"
#include "experiments/experiments.hpp"
#include "strategies/registry.hpp"

namespace oac::app {

namespace {

struct DocsArgs {
  std::string file;
  bool check = false;
};

int execute_docs(const DocsArgs& a) {
  const std::string text = read_text_file(a.file);
  const std::string updated = with_generated_part(
      text, generated_scenarios_part(experiments::builtin_registry(), strategies::builtin_strategies()), a.file);
  const int line = first_difference(text, updated);
  if (a.check) {
    if (line == 0) return 0;
    std::fprintf(stderr,
                 "%s:%d: the experiment tables differ from the parameter and metric declarations in "
                 "src/experiments/; regenerate them with tools/update_docs.sh (oacbench docs %s)\n",
                 a.file.c_str(), line, a.file.c_str());
    return 1;
  }
  if (line == 0) {
    std::printf("%s: up to date\n", a.file.c_str());
    return 0;
  }
  std::ofstream out(a.file, std::ios::binary | std::ios::trunc);
  out << updated;
  if (!out.flush()) {
    std::fprintf(stderr, "%s: cannot write the file\n", a.file.c_str());
    return 2;
  }
  std::printf("%s: experiment tables rewritten (from line %d)\n", a.file.c_str(), line);
  return 0;
}

}  // namespace

Subcommand add_docs(CLI::App& app) {
  auto a = std::make_shared<DocsArgs>();
  auto* docs = app.add_subcommand("docs", "Rewrite the experiment tables of docs/scenarios.md from the declarations");
  docs->add_option("file", a->file, "the page (docs/scenarios.md), between its generated-part markers")
      ->required()
      ->check(CLI::ExistingFile);
  docs->add_flag("--check", a->check, "write nothing; exit 1 when the page's tables differ from the declarations");
  return {docs, [a](const std::string&) { return execute_docs(*a); }};
}

}  // namespace oac::app
