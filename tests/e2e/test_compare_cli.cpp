// compare end to end: two strategies, two quick trials, through the CLI; its
// compare.json agrees with the statistics computed here.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "core/paths.hpp"
#include "results/stats.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using oac::results::mcnemar_exact_p;
using oac::results::wilson_interval;

namespace {
const std::string kScenarios = std::string(OACBENCH_SOURCE_DIR) + "/scenarios/";
}

TEST(Compare, EndToEndTwoQuickTrials) {
  const fs::path dir = oac::test::fresh_dir("compare", "e2e");
  // The reflex's file: its cameras see the scene (compare gives every strategy the file's cameras).
  const auto r = oac::test::run_cli_captured({"compare", kScenarios + "grasp_reflex/complex/complex_scene_1.yaml", "--strategies",
                                              "random,reflex", "--trials", "2", "--quick", "-j", "2", "--out", dir.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("exact McNemar"), std::string::npos) << r.output;
  const json c = json::parse(oac::read_text_file(dir / "compare.json"));
  ASSERT_EQ(c["scenes"].size(), 1u);
  const json& scene = c["scenes"][0];
  EXPECT_EQ(scene["scene"], "grasp_reflex-complex-complex_scene_1");
  const fs::path random_dir = dir / "grasp_reflex-complex-complex_scene_1-random";
  const fs::path reflex_dir = dir / "grasp_reflex-complex-complex_scene_1-reflex";
  const auto random = oac::test::records(random_dir / "trials.jsonl", true);
  const auto reflex = oac::test::records(reflex_dir / "trials.jsonl", true);
  ASSERT_EQ(random.size(), 2u);
  ASSERT_EQ(reflex.size(), 2u);
  for (int i = 0; i < 2; ++i) EXPECT_EQ(random[i]["seed"], reflex[i]["seed"]) << "trial " << i;
  EXPECT_EQ(oac::read_text_file(random_dir / "workcell.xml"), oac::read_text_file(reflex_dir / "workcell.xml"));
  for (const char* strategy : {"random", "reflex"}) {
    const json& s = scene["strategies"][strategy];
    const auto& recs = std::string(strategy) == "random" ? random : reflex;
    double attempts = 0, successes = 0;
    for (const auto& t : recs) {
      attempts += t["metrics"]["attempts"].get<double>();
      successes += t["metrics"]["successful"].get<double>();
    }
    EXPECT_EQ(s["trials"], 2);
    EXPECT_EQ(s["attempts"].get<double>(), attempts);
    EXPECT_EQ(s["successful"].get<double>(), successes);
    const auto ci = wilson_interval(static_cast<long long>(successes), static_cast<long long>(attempts));
    EXPECT_DOUBLE_EQ(s["attempt_success_ci95"][0].get<double>(), ci.low);
    EXPECT_DOUBLE_EQ(s["attempt_success_ci95"][1].get<double>(), ci.high);
    EXPECT_TRUE(s["hypotheses_generated_mean"].is_number());
  }
  const json& pair = scene["pairs"][0];
  EXPECT_EQ(pair["pairs"], 2);
  EXPECT_DOUBLE_EQ(pair["p_value"].get<double>(), mcnemar_exact_p(pair["a_only"].get<long long>(), pair["b_only"].get<long long>()));
  // Both strategies' runs are in the results database.
  EXPECT_TRUE(fs::exists(dir / "results.sqlite"));
  // The report has the compare page (when the report could run at all).
  if (fs::exists(dir / "report.html")) {
    const std::string html = oac::read_text_file(dir / "report.html");
    EXPECT_NE(html.find("id=\"compare\""), std::string::npos);
  }
  fs::remove_all(dir);
}
