// Through the CLI: `oacbench list EXPERIMENT`, `docs --check` of the
// experiment tables of docs/scenarios.md, and the page's table of top-level
// keys (the text itself from the declarations: tests/unit/app/).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "cli_run.hpp"
#include "core/paths.hpp"
#include "experiments/experiments.hpp"
#include "strategies/registry.hpp"
#include "harness/scenario.hpp"

namespace fs = std::filesystem;
using namespace oac;

namespace {

const fs::path kScenariosPage = fs::path(OACBENCH_SOURCE_DIR) / "docs" / "scenarios.md";

// The line of `text` that starts with `prefix` (after its indentation), and the one after it.
std::pair<std::string, std::string> line_starting(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line, next;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(' ') != std::string::npos && line.substr(line.find_first_not_of(' ')).rfind(prefix, 0) == 0) {
      std::getline(in, next);
      return {line, next};
    }
  }
  return {"", ""};
}

}  // namespace

TEST(ListExperiment, PrintsEachParameterWithTypeDefaultRangeUnitSourceAndMeaning) {
  const auto r = test::run_cli_captured({"list", "grasp_reflex"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto [force, force_meaning] = line_starting(r.output, "L_force ");
  EXPECT_NE(force.find("number, default 15 N, [0.1, 300] N; source: thesis §6.3"), std::string::npos) << force;
  EXPECT_NE(force_meaning.find("total force collision limit of eq. 6.3"), std::string::npos) << force_meaning;
  // A string with choices, at grasp_reflex's own default (the shared declaration says oracle).
  const auto [knowledge, unused] = line_starting(r.output, "scene_knowledge ");
  EXPECT_NE(knowledge.find("string, default perceived, one of oracle, none, perceived; source: thesis Fig. 5.7"),
            std::string::npos)
      << knowledge;
  const auto [attempts, attempts_meaning] = line_starting(r.output, "attempts ");
  EXPECT_NE(attempts.find("integer, default 30, [1, 1000]; source: thesis §7.2: 30"), std::string::npos) << attempts;
  // Every declared parameter and metric is there.
  const auto* e = experiments::builtin_registry().find("grasp_reflex");
  ASSERT_NE(e, nullptr);
  const std::size_t metrics_at = r.output.find("\nMetrics");
  ASSERT_NE(metrics_at, std::string::npos) << r.output;
  for (const auto& p : e->params)
    EXPECT_NE(line_starting(r.output.substr(0, metrics_at), p.name + " ").first, "") << p.name;
  for (const auto& m : e->metrics) EXPECT_NE(r.output.find("\n  " + m.name, metrics_at), std::string::npos) << m.name;
}

TEST(ListExperiment, UnknownExperimentExitsTwoWithTheKnownNamesAndANearMiss) {
  const auto r = test::run_cli_captured({"list", "grasp_reflx"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no experiment or strategy 'grasp_reflx' (did you mean 'grasp_reflex'?); known: "),
            std::string::npos)
      << r.output;
  for (const auto& e : experiments::builtin_registry().all())
    EXPECT_NE(r.output.find(e.name), std::string::npos) << e.name;
  for (const auto& e : strategies::builtin_strategies().all())
    EXPECT_NE(r.output.find(e.name), std::string::npos) << e.name;
}

// A strategy's name lists its parameters (under `strategy:`) and metrics.
TEST(ListExperiment, AStrategysNameListsItsParameters) {
  const auto r = test::run_cli_captured({"list", "reflex"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("strategy reflex: ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("under `strategy:` of a `grasp` scenario"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("  ega_definition "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("  primitives_2d "), std::string::npos) << r.output;
}

TEST(ListExperiment, PlainListStillListsEverythingAndPointsToTheDetails) {
  const auto r = test::run_cli_captured({"list"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("Experiments:\n", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("Object types:"), std::string::npos);
  EXPECT_NE(r.output.find("\nStrategies ("), std::string::npos);
  for (const auto& e : strategies::builtin_strategies().all())
    EXPECT_NE(r.output.find("\n  " + e.name + " "), std::string::npos) << e.name;
  EXPECT_NE(r.output.find("`oacbench list EXPERIMENT` (or STRATEGY) prints its parameters and metrics."),
            std::string::npos);
}

TEST(ScenariosPage, DocsCheckFailsOnAStaleTableAndDocsRewritesIt) {
  const fs::path dir = test::fresh_dir("list", "docs");
  fs::create_directories(dir);
  const fs::path copy = dir / "scenarios.md";
  std::string page = read_text_file(kScenariosPage);
  const std::string row = "| `L_force` | number | `15` |";
  const auto at = page.find(row);
  ASSERT_NE(at, std::string::npos);
  page.replace(at, row.size(), "| `L_force` | number | `16` |");
  std::ofstream(copy, std::ios::binary) << page;

  auto r = test::run_cli_captured({"docs", "--check", copy.string()});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("regenerate them with tools/update_docs.sh"), std::string::npos) << r.output;
  EXPECT_EQ(read_text_file(copy), page) << "--check wrote the file";

  r = test::run_cli_captured({"docs", copy.string()});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_text_file(copy), read_text_file(kScenariosPage));
  r = test::run_cli_captured({"docs", "--check", copy.string()});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  fs::remove_all(dir);
}

// The "Top level" table of docs/scenarios.md lists exactly the keys the parser accepts.
TEST(ScenariosPage, TopLevelTableListsEveryKeyTheParserAccepts) {
  std::ifstream in(kScenariosPage);
  std::string line;
  while (std::getline(in, line) && line != "## Top level") {}
  ASSERT_EQ(line, "## Top level") << "no \"## Top level\" section";
  std::set<std::string> documented;
  while (std::getline(in, line) && line.rfind("## ", 0) != 0) {
    if (line.rfind("| `", 0) != 0) continue;
    const auto end = line.find('`', 3);
    documented.insert(line.substr(3, end - 3));
  }
  const auto& keys = harness::scenario_top_level_keys();
  const std::set<std::string> accepted(keys.begin(), keys.end());
  EXPECT_EQ(documented, accepted);
  for (const char* key : {"quick_params", "quick_expect", "quick_trials"}) EXPECT_TRUE(documented.count(key)) << key;

  // Each listed key is one the parser takes (an unknown one is refused, naming the allowed ones).
  const fs::path dir = test::fresh_dir("list", "keys");
  fs::create_directories(dir);
  std::ofstream(dir / "bad.yaml") << "experiment: settle\nquick_expects: {}\n";
  const auto r = test::run_cli_captured({"validate", (dir / "bad.yaml").string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("(did you mean 'quick_expect'?)"), std::string::npos) << r.output;
  for (const auto& key : documented) EXPECT_NE(r.output.find(key), std::string::npos) << key;
  fs::remove_all(dir);
}
