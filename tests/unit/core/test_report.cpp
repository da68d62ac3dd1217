// tools/report.py on a small hand-written results tree (tests/data/report_fixture):
// brim_cup has a failing expectation and stereo images, reflex_plate a sim_error
// trial and a truncated last line in trials.jsonl (a killed run).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "core/paths.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kFixture = fs::path(OACBENCH_TEST_DATA) / "report_fixture";
const fs::path kScript = fs::path(OACBENCH_TEST_DATA "/../../tools/report.py");

// The Debian interpreter carries python3-matplotlib; a pyenv python3 on PATH may not.
std::string python_interpreter() {
  return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

std::string shell_quoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool interpreter_has_matplotlib() {
  return oac::test::run_shell_captured(python_interpreter() + " -c 'import matplotlib'").exit_code == 0;
}

// The script's exit code and its stdout + stderr (for failure messages).
// env_prefix: "NAME=value ..." put before the interpreter.
oac::test::CliResult run_report(const fs::path& results, const std::string& options = "",
                                const std::string& env_prefix = "") {
  return oac::test::run_shell_captured(env_prefix + " " + python_interpreter() + " " + shell_quoted(kScript.string()) +
                                       " " + options + " " + shell_quoted(results.string()));
}

fs::path fresh_temp_folder(const std::string& tag) {
  const fs::path folder = oac::test::fresh_dir("report", tag);
  fs::create_directories(folder);
  return folder;
}

fs::path copy_of_fixture(const std::string& tag) {
  const fs::path folder = fresh_temp_folder(tag);
  fs::copy(kFixture, folder, fs::copy_options::recursive);
  return folder;
}

// The <tr ...> element whose opening tag contains `marker`, up to its </tr>.
std::string table_row_with(const std::string& page, const std::string& marker) {
  const auto at = page.find(marker);
  if (at == std::string::npos) return {};
  const auto start = page.rfind("<tr", at);
  const auto end = page.find("</tr>", at);
  if (start == std::string::npos || end == std::string::npos) return {};
  return page.substr(start, end - start);
}

std::vector<std::string> plot_sources(const std::string& page) {
  static const std::regex plot_img(R"re(<img class="plot" src="([^"]+)")re");
  std::vector<std::string> sources;
  for (auto it = std::sregex_iterator(page.begin(), page.end(), plot_img);
       it != std::sregex_iterator(); ++it)
    sources.push_back((*it)[1]);
  return sources;
}

// The whole suite folder is reported once; the tests read the same page.
class SuiteReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    results_ = new fs::path(copy_of_fixture("suite"));
    run_ = new oac::test::CliResult(run_report(*results_));
    page_ = new std::string(read_file(*results_ / "report.html"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*results_);
    delete results_;
    delete run_;
    delete page_;
  }
  static inline fs::path* results_ = nullptr;
  static inline oac::test::CliResult* run_ = nullptr;
  static inline std::string* page_ = nullptr;
};

TEST_F(SuiteReport, WritesThePageWithEveryScenario) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  ASSERT_TRUE(fs::is_regular_file(*results_ / "report.html")) << run_->output;
  EXPECT_NE(page_->find("brim_cup"), std::string::npos);
  EXPECT_NE(page_->find("reflex_plate"), std::string::npos);
  EXPECT_NE(page_->find("<section id=\"s-brim_cup\">"), std::string::npos);
  EXPECT_NE(page_->find("<section id=\"s-reflex_plate\">"), std::string::npos);
  // Versions come from summary.json; the header names them.
  EXPECT_NE(page_->find("2.2.2"), std::string::npos);
}

TEST_F(SuiteReport, MarksTheFailingExpectationAsFailing) {
  const std::string failing = table_row_with(*page_, "id=\"expect-s-brim_cup-brim_grasp_success-mean\"");
  ASSERT_FALSE(failing.empty()) << "no row for brim_grasp_success";
  EXPECT_NE(failing.find("data-pass=\"false\""), std::string::npos) << failing;
  EXPECT_NE(failing.find("class=\"fail\">FAIL<"), std::string::npos) << failing;

  const std::string passing = table_row_with(*page_, "id=\"expect-s-brim_cup-circle_center_error_mm-max\"");
  ASSERT_FALSE(passing.empty());
  EXPECT_NE(passing.find("class=\"pass\">PASS<"), std::string::npos) << passing;

  // The overview colours the whole scenario by its verdict.
  EXPECT_NE(table_row_with(*page_, "href=\"#s-brim_cup\"").find("class=\"fail\">FAIL<"), std::string::npos);
  EXPECT_NE(table_row_with(*page_, "href=\"#s-reflex_plate\"").find("class=\"pass\">PASS<"), std::string::npos);
}

TEST_F(SuiteReport, SkipsTheTruncatedLastTrialLine) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  const auto section = page_->find("<section id=\"s-reflex_plate\">");
  ASSERT_NE(section, std::string::npos);
  const std::string reflex = page_->substr(section);
  EXPECT_NE(reflex.find("last line of trials.jsonl is incomplete"), std::string::npos);
  EXPECT_NE(reflex.find("All 5 trials"), std::string::npos);  // 5 whole lines, the 6th cut
  // The sim_error trial is listed with its message.
  EXPECT_NE(reflex.find("Nan, Inf or huge value in QACC"), std::string::npos);
}

TEST_F(SuiteReport, DrawsOnePlotPerMetricWhenMatplotlibImports) {
  if (!interpreter_has_matplotlib()) GTEST_SKIP() << python_interpreter() << " has no matplotlib";
  const auto sources = plot_sources(*page_);
  EXPECT_EQ(sources.size(), 7u) << "brim_cup has 3 metrics, reflex_plate 4";
  for (const auto& source : sources) {
    EXPECT_EQ(source.rfind("report_files/", 0), 0u) << source;
    const std::string png = read_file(*results_ / source);
    ASSERT_GE(png.size(), 8u) << source;
    EXPECT_EQ(png.substr(1, 3), "PNG") << source;
  }
}

TEST_F(SuiteReport, LinksNothingOnTheNetwork) {
  static const std::regex remote(R"re((src|href)\s*=\s*["']?\s*(https?:)?//)re", std::regex::icase);
  static const std::regex remote_css(R"re(url\(\s*["']?\s*(https?:)?//)re", std::regex::icase);
  EXPECT_FALSE(std::regex_search(*page_, remote));
  EXPECT_FALSE(std::regex_search(*page_, remote_css));
  EXPECT_EQ(page_->find("http://"), std::string::npos);
  EXPECT_EQ(page_->find("https://"), std::string::npos);
}

TEST_F(SuiteReport, EscapesTextFromTheResults) {
  EXPECT_NE(page_->find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_EQ(page_->find("<script"), std::string::npos);
  EXPECT_NE(page_->find("&lt;b&gt;from 3D circles&lt;/b&gt; &amp; ellipses"), std::string::npos);
}

TEST_F(SuiteReport, ShowsStereoThumbnailsLinkingToFullSize) {
  for (const std::string side : {"left", "right"}) {
    const std::string relative = "brim_cup/images/trial0000_" + side + ".png";
    EXPECT_NE(page_->find("<a href=\"" + relative + "\"><img src=\"" + relative + "\""), std::string::npos)
        << relative;
  }
}

TEST(Report, MissingOrEmptyResultsFolderExitsTwo) {
  const fs::path empty = fresh_temp_folder("empty");
  EXPECT_EQ(run_report(empty / "does_not_exist").exit_code, 2);
  const auto on_empty = run_report(empty);
  EXPECT_EQ(on_empty.exit_code, 2);
  EXPECT_NE(on_empty.output.find("no results"), std::string::npos) << on_empty.output;
  EXPECT_FALSE(fs::exists(empty / "report.html"));
  fs::remove_all(empty);
}

TEST(Report, ReadsASingleRunFolder) {
  const fs::path results = copy_of_fixture("single");
  const auto run = run_report(results / "brim_cup", "--no-plots");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string page = read_file(results / "brim_cup" / "report.html");
  EXPECT_NE(page.find("<section id=\"s-brim_cup\">"), std::string::npos);
  EXPECT_EQ(page.find("reflex_plate"), std::string::npos);
  // Image links are relative to the page, now inside the run folder.
  EXPECT_NE(page.find("href=\"images/trial0000_left.png\""), std::string::npos);
  fs::remove_all(results);
}

// A run's warnings (summary.json: warnings, input_warnings) are on its section
// of the page, as the terminal showed them.
TEST(Report, ShowsTheRunsWarnings) {
  const fs::path results = copy_of_fixture("warnings");
  const fs::path summary_file = results / "brim_cup" / "summary.json";
  nlohmann::json summary = nlohmann::json::parse(read_file(summary_file));
  summary["warnings"] = {"the trial made no grasp attempt: all 20 hypotheses rejected (19 unreachable, 1 in collision)"};
  summary["input_warnings"] = {"brim_cup.yaml:9: warning: scene.objects[1]: objects 'a' (line 8) and 'b' (line 9) overlap"};
  oac::write_file_atomic(summary_file, summary.dump());
  const auto run = run_report(results / "brim_cup", "--no-plots");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string page = read_file(results / "brim_cup" / "report.html");
  EXPECT_NE(page.find("Warning: the trial made no grasp attempt: all 20 hypotheses rejected"), std::string::npos);
  EXPECT_NE(page.find("Warning: brim_cup.yaml:9: warning: scene.objects[1]: objects &#x27;a&#x27;"), std::string::npos)
      << page.substr(0, 2000);
  fs::remove_all(results);
}

TEST(Report, WithoutMatplotlibWritesThePageAndSaysSo) {
  // A matplotlib that fails to import shadows the real one; no re-run under
  // /usr/bin/python3 either, so the script must degrade on its own.
  const fs::path results = copy_of_fixture("nompl");
  const fs::path fake_site = results / "fake_site";
  fs::create_directories(fake_site / "matplotlib");
  std::ofstream(fake_site / "matplotlib" / "__init__.py") << "raise ImportError('hidden by test_report')\n";
  const auto run =
      run_report(results, "", "PYTHONPATH=" + shell_quoted(fake_site.string()) + " OACBENCH_REPORT_NO_REEXEC=1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string page = read_file(results / "report.html");
  EXPECT_NE(page.find("No plots: matplotlib could not be imported"), std::string::npos);
  EXPECT_TRUE(plot_sources(page).empty());
  EXPECT_NE(page.find("id=\"expect-s-brim_cup-brim_grasp_success-mean\""), std::string::npos);
  fs::remove_all(results);
}

// A compare folder (oacbench compare --out DIR): DIR/<scene>-<strategy> run
// folders whose summaries carry the same scenario name, and DIR/compare.json
// with the strategies in the order given, reflex before random (compare.json's
// objects are keyed by name, so alphabetically random comes first).
TEST(Report, ShowsTheStrategyOfEachCompareRunInTheGivenOrder) {
  const fs::path results = fresh_temp_folder("compare");
  for (const char* strategy : {"reflex", "random"})
    fs::copy(kFixture / "reflex_plate", results / (std::string("plate-") + strategy), fs::copy_options::recursive);
  const std::string stats_random =
      R"({"trials": 1, "trial_successes": 0, "trial_success_rate": 0.0, "trial_success_ci95": [0.0, 0.79],
          "attempts": 4, "successful": 0, "attempt_success_rate": 0.0, "attempt_success_ci95": [0.0, 0.49],
          "outcomes": {"unsuccessful": 4}, "strategy": "random", "strategy_version": "1", "oracle": true,
          "oracle_modes": ["scene_knowledge"], "invalid_grasps": 3, "strategy_ms_per_cycle_median": 0.25})";
  const std::string stats_reflex =
      R"({"trials": 1, "trial_successes": 1, "trial_success_rate": 1.0, "trial_success_ci95": [0.21, 1.0],
          "attempts": 3, "successful": 1, "attempt_success_rate": 0.333, "attempt_success_ci95": [0.06, 0.79],
          "outcomes": {"success": 1, "unsuccessful": 2}})";
  std::ofstream(results / "compare.json")
      << R"({"strategies": ["reflex", "random"], "paired_success": "any",
             "scenes": [{"scene": "plate", "file": "plate.yaml",
                         "strategies": {"random": )" << stats_random << R"(, "reflex": )" << stats_reflex << R"(},
                         "pairs": [{"a": "reflex", "b": "random", "pairs": 1, "both": 0, "a_only": 1, "b_only": 0,
                                    "neither": 0, "p_value": 1.0, "smallest_possible_p": 1.0, "verdict_possible": false,
                                    "verdict": "no verdict possible: 1 paired trial, smallest possible p 1"}]}],
             "overall": {"strategies": {}, "pairs": []}})";
  const auto run = run_report(results, "--no-plots");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string page = read_file(results / "report.html");

  // The overview and the section titles name the strategy, not only the shared scenario name.
  for (const char* strategy : {"reflex", "random"}) {
    const std::string title = std::string("reflex_plate, strategy ") + strategy;
    const std::string anchor = std::string("s-reflex_plate-strategy-") + strategy;
    EXPECT_NE(table_row_with(page, "href=\"#" + anchor + "\"").find(title), std::string::npos) << strategy;
    EXPECT_NE(page.find("<section id=\"" + anchor + "\">\n<h2>" + title + " <span"), std::string::npos) << strategy;
  }

  // The compare table in the given order, both success columns as successes/total (rate).
  const auto compare_at = page.find("<section id=\"compare\">");
  ASSERT_NE(compare_at, std::string::npos);
  const std::string compare = page.substr(compare_at, page.find("</section>", compare_at) - compare_at);
  const auto reflex_row = compare.find("<td>reflex</td>"), random_row = compare.find("<td>random</td>");
  ASSERT_NE(reflex_row, std::string::npos) << compare;
  ASSERT_NE(random_row, std::string::npos) << compare;
  EXPECT_LT(reflex_row, random_row) << "reflex was given first";
  const std::string reflex = compare.substr(reflex_row, compare.find("</tr>", reflex_row) - reflex_row);
  EXPECT_NE(reflex.find(">1/1 (1)</td>"), std::string::npos) << reflex;
  EXPECT_NE(reflex.find(">1/3 (0.333)</td>"), std::string::npos) << reflex;
  EXPECT_NE(compare.find("<th>successful trials: successes/trials (rate)</th>"), std::string::npos) << compare;
  // Who proposed the grasps and whether in an oracle mode (marked), its own time and invalid grasps.
  const std::string random = compare.substr(random_row, compare.find("</tr>", random_row) - random_row);
  EXPECT_NE(random.find("<td>random 1</td>"), std::string::npos) << random;
  EXPECT_NE(random.find("<td class=\"fail\">ORACLE: scene_knowledge</td>"), std::string::npos) << random;
  EXPECT_NE(random.find(">3</td>"), std::string::npos) << "invalid grasps: " << random;
  EXPECT_NE(random.find(">0.25</td>"), std::string::npos) << "strategy ms per cycle: " << random;
  EXPECT_NE(reflex.find("<td class=\"none\">no</td>"), std::string::npos) << reflex;
  for (const char* header : {"name version", "oracle mode", "invalid grasps", "strategy ms / cycle (median)"})
    EXPECT_NE(compare.find(std::string("<th>") + header + "</th>"), std::string::npos) << header;

  // The paired test names A and B, and says why no verdict is possible.
  EXPECT_NE(compare.find("<th>strategy A</th><th>strategy B</th>"), std::string::npos) << compare;
  EXPECT_NE(compare.find("<th>only A succeeded</th><th>only B succeeded</th>"), std::string::npos) << compare;
  EXPECT_NE(compare.find("<td>plate</td><td>reflex</td><td>random</td>"), std::string::npos) << compare;
  EXPECT_NE(compare.find("p &lt; 0.05 needs at least 6 paired trials"), std::string::npos) << compare;
  fs::remove_all(results);
}

}  // namespace
