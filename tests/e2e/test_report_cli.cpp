// `oacbench report` passes the report options through to tools/report.py,
// and the pandas block of docs/report.md runs as written on real run folders.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "core/paths.hpp"

namespace fs = std::filesystem;

namespace {

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// The first ```python block after the first line containing `after`.
std::string python_block(const std::string& text, const std::string& after) {
  const auto start = text.find(after);
  if (start == std::string::npos) return "";
  const auto open = text.find("```python\n", start);
  if (open == std::string::npos) return "";
  const auto body = open + std::string("```python\n").size();
  const auto close = text.find("```", body);
  return close == std::string::npos ? "" : text.substr(body, close - body);
}

}  // namespace

TEST(ReportCli, PassesEmbedNoPlotsAndMaxImagesToTheScript) {
  // The hand-written fixture of tests/test_report.cpp: brim_cup has two stereo images.
  const fs::path results = oac::test::fresh_dir("report_cli", "options");
  fs::copy(fs::path(OACBENCH_TEST_DATA) / "report_fixture", results, fs::copy_options::recursive);
  const auto out =
      oac::test::run_cli_captured({"report", results.string(), "--embed", "--no-plots", "--max-images", "1"});
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const std::string page = oac::read_text_file(results / "report.html");
  EXPECT_NE(page.find("Plots were turned off (--no-plots)."), std::string::npos);
  EXPECT_FALSE(fs::exists(results / "report_files")) << "plots drawn despite --no-plots";
  EXPECT_NE(page.find("Showing 1 of 2 images"), std::string::npos);
  // The one image shown is in the page, not linked.
  EXPECT_EQ(count_of(page, "src=\"data:image/png;base64,"), 1u);
  EXPECT_EQ(page.find("src=\"brim_cup/images/"), std::string::npos);
  const auto negative = oac::test::run_cli_captured({"report", results.string(), "--max-images", "-1"});
  EXPECT_EQ(negative.exit_code, 2) << negative.output;  // bad input
  EXPECT_NE(negative.output.find("--max-images"), std::string::npos) << negative.output;
  fs::remove_all(results);
}

TEST(ReportCli, PandasBlockOfTheDocsRunsOnRealRunFolders) {
  if (oac::test::run_shell_captured("/usr/bin/python3 -c 'import pandas'").exit_code != 0)
    GTEST_SKIP() << "/usr/bin/python3 has no pandas (Debian's python3-pandas)";
  const fs::path doc = fs::path(OACBENCH_SOURCE_DIR) / "docs" / "report.md";
  const std::string code = python_block(oac::read_text_file(doc), "## trials.jsonl in pandas");
  ASSERT_FALSE(code.empty()) << "no python block under '## trials.jsonl in pandas' in " << doc;
  const fs::path root = oac::test::fresh_dir("report_cli", "pandas");
  fs::create_directories(root);
  std::ofstream(root / "recipe.py") << code;
  struct Case {
    std::string scenario, name;
    std::vector<std::string> expected;  // text the block prints
  };
  const std::vector<Case> cases = {
      {"harness/settle_small.yaml", "settle", {"time_to_rest_s", "mean", "std", "ok"}},
      // Three attempts of one trial: the per-attempt table by outcome.
      {"grasping/random_small.yaml", "random", {"attempts", "outcome"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.scenario);
    const fs::path run = root / c.name;
    ASSERT_EQ(oac::test::run_cli({"run", (fs::path(OACBENCH_TEST_DATA) / c.scenario).string(), "--out", run.string(),
                                  "--trials", c.name == "settle" ? "3" : "1", "--jobs", "2"}),
              0);
    const auto out = oac::test::run_shell_captured("/usr/bin/python3 '" + (root / "recipe.py").string() + "'", run);
    ASSERT_EQ(out.exit_code, 0) << out.output;
    for (const auto& text : c.expected)
      EXPECT_NE(out.output.find(text), std::string::npos) << text << "\n" << out.output;
  }
  fs::remove_all(root);
}
