// The scenario schema through the CLI: validate and run print every problem of
// a file and exit 2, and a warning is printed with exit 0 (the schema itself:
// tests/unit/harness/test_scenario.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "harness/scenario.hpp"

namespace oac::harness {
namespace {

std::filesystem::path data(const std::string& name) {
  return std::filesystem::path(OACBENCH_TEST_DATA) / "scenarios" / name;
}

// Through the command line: validate and run print every problem, in file
// order, and exit 2; run writes nothing.
TEST(ScenarioErrors, CliPrintsThemAllAndExitsTwo) {
  const std::string file = data("three_mistakes.yaml").string();
  const auto out = oac::test::fresh_dir("scenario", "three_mistakes_out");
  for (const auto& args : {std::vector<std::string>{"validate", file}, {"run", file, "--out", out.string()}}) {
    const auto r = oac::test::run_cli_captured(args);
    EXPECT_EQ(r.exit_code, 2) << args[0];
    std::size_t at = 0;
    for (const char* where : {":3: params.max_settle: ", ":4: trails: ", ":7: scene.objects[0].mass: "}) {
      const std::size_t found = r.output.find(file + where, at);
      EXPECT_NE(found, std::string::npos) << args[0] << ": " << where << " in order in\n" << r.output;
      if (found != std::string::npos) at = found + 1;
    }
    EXPECT_FALSE(std::filesystem::exists(out)) << args[0];
  }
}

TEST(ScenarioWarnings, ObjectsAtOnePositionAreNamedWithTheirLines) {
  const Scenario s = load_scenario(data("minimal_overlapping_objects.yaml"));
  ASSERT_EQ(s.warnings.size(), 1u);  // the two boxes only touch
  const InputWarning& w = s.warnings[0];
  EXPECT_EQ(std::filesystem::path(w.file), data("minimal_overlapping_objects.yaml"));
  EXPECT_EQ(w.line, 7);
  EXPECT_EQ(w.field, "scene.objects[1]");
  EXPECT_NE(w.reason.find("'red_mug' (line 6)"), std::string::npos) << w.reason;
  EXPECT_NE(w.reason.find("'blue_mug' (line 7)"), std::string::npos) << w.reason;
  EXPECT_EQ(w.text().rfind(w.file + ":7: warning: scene.objects[1]: objects 'red_mug'", 0), 0u) << w.text();

  // A warning, not an error: validate prints it and exits 0.
  const auto r = oac::test::run_cli_captured({"validate", w.file});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(w.text()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(w.file + ": ok"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace oac::harness
