// An experiment's parameters and metrics as text for `oacbench list
// EXPERIMENT` and as the generated tables of docs/scenarios.md, from the same
// declarations (the CLI's side: tests/e2e/test_list_cli.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/experiment_docs.hpp"
#include "core/paths.hpp"
#include "experiments/experiments.hpp"
#include "harness/scenario.hpp"
#include "strategies/registry.hpp"

namespace fs = std::filesystem;
using namespace oac;

namespace {

const fs::path kScenariosPage = fs::path(OACBENCH_SOURCE_DIR) / "docs" / "scenarios.md";

}  // namespace

TEST(ListExperiment, PrintsAMetricsUnitAndMeaning) {
  harness::Experiment e;
  e.name = "lift";
  e.description = "Lifts a cup.";
  e.source = "[D] §III-C";
  e.params.push_back({"lift_m", harness::ParamKind::Number, 0.01, "m", "lift height", "[D]: 1 cm", 0.001, 0.1, {}});
  e.metrics = {{"rise_mm", "mm", "how far the cup rose"}, {"dropped"}};
  const std::string text = app::experiment_listing(e);
  EXPECT_NE(text.find("  rise_mm  mm  how far the cup rose\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  dropped\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  lift_m  number, default 0.01 m, [0.001, 0.1] m; source: [D]: 1 cm\n          lift height\n"),
            std::string::npos)
      << text;
  const std::string md = app::experiment_markdown(e);
  EXPECT_NE(md.find("| `rise_mm` | mm | how far the cup rose |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `lift_m` | number | `0.01` | [0.001, 0.1] | m | lift height | [D]: 1 cm |"), std::string::npos) << md;
}

TEST(ListExperiment, EveryParameterSaysWhereItsDefaultComesFrom) {
  for (const auto& e : experiments::builtin_registry().all())
    for (const auto& p : e.params) {
      EXPECT_FALSE(p.meaning.empty()) << e.name << " " << p.name;
      EXPECT_FALSE(p.source.empty()) << e.name << " " << p.name;
      if (p.kind == harness::ParamKind::Bool || p.kind == harness::ParamKind::String) {
        EXPECT_TRUE(p.unit.empty()) << e.name << " " << p.name << " has a unit: " << p.unit;
      }
    }
}

TEST(ScenariosPage, ExperimentTablesMatchTheDeclarations) {
  const std::string page = read_text_file(kScenariosPage);
  const std::string generated =
      app::with_generated_part(
          page, app::generated_scenarios_part(experiments::builtin_registry(), strategies::builtin_strategies()),
          kScenariosPage.string());
  const int line = app::first_difference(page, generated);
  EXPECT_EQ(line, 0) << "docs/scenarios.md:" << line
                     << ": the experiment tables differ from the declarations in src/experiments/; regenerate them "
                        "with tools/update_docs.sh";
  for (const auto& e : experiments::builtin_registry().all())
    EXPECT_NE(page.find("### `" + e.name + "`\n"), std::string::npos) << "no section for " << e.name;
}

TEST(ScenariosPage, AMissingMarkerIsAnErrorNamingTheFile) {
  try {
    app::with_generated_part("# page\nno markers\n", "x\n", "page.md");
    FAIL() << "no error";
  } catch (const harness::InputError& e) {
    EXPECT_EQ(e.file, "page.md");
    EXPECT_NE(e.reason.find("no begin marker"), std::string::npos) << e.reason;
  }
  const std::string end_first = std::string(app::kGeneratedEnd) + "\n" + app::kGeneratedBegin + "\n";
  EXPECT_THROW(app::with_generated_part(end_first, "x\n", "page.md"), harness::InputError);
}
