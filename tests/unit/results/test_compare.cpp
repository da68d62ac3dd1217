// compare's statistics against hand-computed values and its table (the same
// scenes for every strategy: tests/unit/experiments/test_compare_strategies.cpp;
// a short run of the CLI: tests/e2e/test_compare_cli.cpp).
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "results/compare.hpp"
#include "results/stats.hpp"

using nlohmann::json;
using oac::results::mcnemar_exact_p;
using oac::results::wilson_interval;

TEST(CompareStats, WilsonIntervalMatchesHandComputedValues) {
  // 8/10: centre (0.8 + 1.92/10) / 1.384 = 0.7167, half 1.416 * sqrt(0.016 + 0.0096) = 0.2266.
  auto i = wilson_interval(8, 10);
  EXPECT_NEAR(i.low, 0.4902, 1e-4);
  EXPECT_NEAR(i.high, 0.9433, 1e-4);
  // 0/10: [0, z^2 / (n + z^2)] = [0, 3.8415 / 13.8415].
  i = wilson_interval(0, 10);
  EXPECT_NEAR(i.low, 0.0, 1e-12);
  EXPECT_NEAR(i.high, 0.27753, 1e-4);
  i = wilson_interval(10, 10);
  EXPECT_NEAR(i.low, 1 - 0.27753, 1e-4);
  EXPECT_NEAR(i.high, 1.0, 1e-12);
  // 1/2: centre 0.5, half 1.96 / 2.921 * sqrt(0.125 + 0.2401) = 0.4054.
  i = wilson_interval(1, 2);
  EXPECT_NEAR(i.low, 0.0945, 1e-4);
  EXPECT_NEAR(i.high, 0.9055, 1e-4);
  i = wilson_interval(0, 0);
  EXPECT_EQ(i.low, 0.0);
  EXPECT_EQ(i.high, 1.0);
}

TEST(CompareStats, ExactMcNemarMatchesTheBinomialTail) {
  // b = 1, c = 9: 2 (C(10,0) + C(10,1)) / 2^10 = 22 / 1024.
  EXPECT_NEAR(mcnemar_exact_p(1, 9), 22.0 / 1024.0, 1e-12);
  EXPECT_NEAR(mcnemar_exact_p(9, 1), 22.0 / 1024.0, 1e-12);
  // 0 vs 5: 2 / 32.
  EXPECT_NEAR(mcnemar_exact_p(0, 5), 0.0625, 1e-12);
  // 2 vs 8: 2 (1 + 10 + 45) / 1024.
  EXPECT_NEAR(mcnemar_exact_p(2, 8), 112.0 / 1024.0, 1e-12);
  // Balanced or no discordant pairs: no evidence at all.
  EXPECT_EQ(mcnemar_exact_p(3, 3), 1.0);
  EXPECT_EQ(mcnemar_exact_p(0, 0), 1.0);
  // Large n stays finite: 0 vs 30 is 2 / 2^30.
  EXPECT_NEAR(mcnemar_exact_p(0, 30) / (2.0 / 1073741824.0), 1.0, 1e-9);
}

TEST(CompareStats, PairsTrialsByIndex) {
  auto rec = [](int trial, double successes) {
    return json{{"trial", trial}, {"status", "ok"}, {"metrics", {{"successful", successes}, {"attempts", 2}}}};
  };
  oac::results::SceneRecords scene{"s", "f", {}};
  // a succeeds on trials 0-5, b only on trial 0: five discordant pairs, all for a.
  std::vector<json> a, b;
  for (int i = 0; i < 6; ++i) a.push_back(rec(i, 1));
  for (int i = 0; i < 6; ++i) b.push_back(rec(i, i == 0 ? 1 : 0));
  std::reverse(b.begin(), b.end());  // order does not matter, the index does
  scene.by_strategy = {a, b};
  const json c = oac::results::compare_statistics({"a", "b"}, {scene}, oac::results::TrialSuccess::any);
  const json& p = c["scenes"][0]["pairs"][0];
  EXPECT_EQ(p["both"], 1);
  EXPECT_EQ(p["a_only"], 5);
  EXPECT_EQ(p["b_only"], 0);
  EXPECT_NEAR(p["p_value"].get<double>(), 0.0625, 1e-12);
  EXPECT_EQ(c["scenes"][0]["strategies"]["a"]["attempts"], 12);
  EXPECT_EQ(c["scenes"][0]["strategies"]["b"]["successful"], 1);
}

namespace {

// A hand-made trial record: `attempts` attempts of which the first
// `successes` succeeded, the rest "unsuccessful".
json trial_record(int trial, int attempts, int successes) {
  json list = json::array();
  for (int k = 0; k < attempts; ++k)
    list.push_back(json{{"outcome", k < successes ? "success" : "unsuccessful"}, {"sim_seconds", 2.0}});
  return json{{"trial", trial},
              {"status", "ok"},
              {"wall_seconds", 1.0},
              {"metrics", {{"successful", successes}, {"attempts", attempts}, {"hypotheses_generated", 10}}},
              {"details", {{"attempts", list}}}};
}

// The rows of `text` that start with `prefix`, cut into their cells (a table's
// cells are apart by two spaces or more; a cell has single spaces at most).
std::vector<std::vector<std::string>> rows_starting(const std::string& text, const std::string& prefix) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::vector<std::string> cells;
    std::size_t at = 0;
    while (at < line.size()) {
      const std::size_t gap = line.find("  ", at);
      cells.push_back(line.substr(at, gap == std::string::npos ? std::string::npos : gap - at));
      if (gap == std::string::npos) break;
      at = line.find_first_not_of(' ', gap);
    }
    out.push_back(cells);
  }
  return out;
}

// The record of a trial of strategy `name` (version 2): its cycles took the
// strategy `strategy_ms`, it proposed `invalid` grasps that could not be
// tried, and it saw ground truth (`observation` "oracle") or the planner
// knew the true objects (`scene_knowledge` "oracle"), or neither.
json proposed_by(json record, const std::string& name, const std::vector<double>& strategy_ms, int invalid,
                 const std::string& observation, const std::string& scene_knowledge) {
  record["details"]["strategy"] = {{"name", name}, {"version", "2"}, {"observation", observation},
                                   {"scene_knowledge", scene_knowledge}};
  record["details"]["cycles"] = json::array();
  for (double ms : strategy_ms) record["details"]["cycles"].push_back({{"wall_strategy_ms", ms}, {"generated", 10}});
  record["metrics"]["invalid_grasps"] = invalid;
  return record;
}

// Two scenes, the strategies given as zeta, alpha (not alphabetical):
// zeta succeeds on every trial with 1 of 3 attempts, alpha on none.
json two_strategy_compare(int trials) {
  std::vector<oac::results::SceneRecords> scenes;
  for (const char* name : {"scene_one", "scene_two"}) {
    oac::results::SceneRecords scene{name, std::string(name) + ".yaml", {}};
    std::vector<json> zeta, alpha;
    for (int i = 0; i < trials; ++i) {
      zeta.push_back(trial_record(i, 3, 1));
      alpha.push_back(trial_record(i, 2, 0));
    }
    scene.by_strategy = {zeta, alpha};
    scenes.push_back(scene);
  }
  return oac::results::compare_statistics({"zeta", "alpha"}, scenes, oac::results::TrialSuccess::any);
}

}  // namespace

// Every success column reads "successes/total rate [interval]", the headers
// are words, and the strategies come in the order given.
TEST(CompareTable, SuccessColumnsHaveOneFormAndStrategiesTheGivenOrder) {
  const json c = two_strategy_compare(4);
  EXPECT_EQ(c["strategies"], json::array({"zeta", "alpha"}));
  const std::string table = oac::results::format_compare_table(c);
  const std::string stats = table.substr(0, table.find("\n\n"));
  const auto one = rows_starting(stats, "scene_one ");
  ASSERT_EQ(one.size(), 2u) << table;
  ASSERT_EQ(one[0].size(), 16u) << table;
  // zeta: 4 of 4 trials with a success, 4 of 12 attempts, with their Wilson intervals.
  const auto trial_ci = wilson_interval(4, 4), attempt_ci = wilson_interval(4, 12);
  char expected[160];
  EXPECT_EQ(one[0][1], "zeta") << "the first strategy given comes first:\n" << table;
  std::snprintf(expected, sizeof expected, "4/4 1.00 [%.2f, %.2f]", trial_ci.low, trial_ci.high);
  EXPECT_EQ(one[0][4], expected) << table;
  std::snprintf(expected, sizeof expected, "4/12 0.33 [%.2f, %.2f]", attempt_ci.low, attempt_ci.high);
  EXPECT_EQ(one[0][5], expected) << table;
  EXPECT_EQ(one[0][7], "4") << "outcome success";
  EXPECT_EQ(one[0][8], "8") << "outcome unsuccessful";
  EXPECT_EQ(one[1][1], "alpha") << table;
  EXPECT_EQ(one[1][4], "0/4 0.00 [0.00, 0.49]") << table;
  EXPECT_EQ(one[1][5], "0/8 0.00 [0.00, 0.32]") << table;
  const auto pooled = rows_starting(stats, "(all scenes) ");
  ASSERT_EQ(pooled.size(), 2u) << table;
  EXPECT_EQ(pooled[0][1], "zeta") << table;
  EXPECT_EQ(pooled[0][4].substr(0, 9), "8/8 1.00 ") << table;
  EXPECT_EQ(pooled[0][5].substr(0, 10), "8/24 0.33 ") << table;
  EXPECT_EQ(pooled[1][1], "alpha") << table;
  for (const char* header : {"successful trials", "successes/trials rate [95% CI]", "attempt successes",
                             "successes/attempts rate [95% CI]", "attempts to", "first success", "hypotheses",
                             "generated", "sim s per", "wall s per"})
    EXPECT_NE(table.find(header), std::string::npos) << header << "\n" << table;
  for (const char* abbreviation : {"first@", "hyp.gen", "succ/unsu", "sim s/a", "wall s/a"})
    EXPECT_EQ(table.find(abbreviation), std::string::npos) << abbreviation << "\n" << table;
}

// The paired test names its strategies A and B; with too few trials for
// p < 0.05 it says no verdict is possible, and a note says why.
TEST(CompareTable, NamesThePairedStrategiesAndSaysWhenNoVerdictIsPossible) {
  const json few = two_strategy_compare(1);
  const json& pair = few["scenes"][0]["pairs"][0];
  EXPECT_EQ(pair["a"], "zeta");
  EXPECT_EQ(pair["a_only"], 1);
  EXPECT_DOUBLE_EQ(pair["p_value"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(pair["smallest_possible_p"].get<double>(), 1.0);
  EXPECT_FALSE(pair["verdict_possible"].get<bool>());
  EXPECT_EQ(pair["verdict"], "no verdict possible: 1 paired trial, smallest possible p 1");
  // Pooled over both scenes: 2 pairs, 2 * 0.5^2 = 0.5.
  EXPECT_DOUBLE_EQ(few["overall"]["pairs"][0]["smallest_possible_p"].get<double>(), 0.5);
  const std::string table = oac::results::format_compare_table(few);
  const std::string tests = table.substr(table.find("\n\n"));
  EXPECT_NE(tests.find("strategy A  strategy B"), std::string::npos) << table;
  EXPECT_NE(tests.find("only A"), std::string::npos) << table;
  EXPECT_NE(tests.find("only B"), std::string::npos) << table;
  const auto rows = rows_starting(tests, "scene_one ");
  ASSERT_EQ(rows.size(), 1u) << table;
  ASSERT_EQ(rows[0].size(), 10u) << table;
  EXPECT_EQ(rows[0][1], "zeta") << "strategy A: " << table;
  EXPECT_EQ(rows[0][2], "alpha") << "strategy B: " << table;
  EXPECT_EQ(rows[0][5], "1") << "only A succeeded";
  EXPECT_EQ(rows[0][6], "0") << "only B succeeded";
  EXPECT_EQ(rows[0][9], "no verdict possible: 1 paired trial, smallest possible p 1") << table;
  EXPECT_NE(table.find("note: with n discordant pairs the smallest two-sided p is 2 * 0.5^n, so p < 0.05 needs at least 6 "
                       "paired trials"),
            std::string::npos)
      << table;

  // Six trials per scene, all discordant for zeta: p = 2 / 64, a verdict, no note.
  const json enough = two_strategy_compare(6);
  const json& six = enough["scenes"][0]["pairs"][0];
  EXPECT_TRUE(six["verdict_possible"].get<bool>());
  EXPECT_NEAR(six["p_value"].get<double>(), 2.0 / 64.0, 1e-12);
  EXPECT_EQ(six["verdict"], "zeta succeeds more often (p < 0.05)");
  EXPECT_EQ(oac::results::format_compare_table(enough).find("note:"), std::string::npos);
  // Five give at best p = 2 / 32 = 0.0625: still no verdict possible.
  EXPECT_FALSE(two_strategy_compare(5)["scenes"][0]["pairs"][0]["verdict_possible"].get<bool>());
}

// Per strategy, who proposed the grasps (name and version from the records),
// whether it ran in an oracle mode, its own median time per cycle and the
// invalid grasps it proposed, in compare.json and in the table.
TEST(CompareTable, ShowsWhoProposedTheGraspsAndTheirOracleMode) {
  oac::results::SceneRecords scene{"scene_one", "scene_one.yaml", {}};
  std::vector<json> zeta, alpha;
  for (int i = 0; i < 2; ++i) {
    // zeta's cycles: 1, 3 and 10 ms on trial 0, 2 and 30 ms on trial 1: median 3 ms over all five.
    zeta.push_back(proposed_by(trial_record(i, 3, 1), "z_planner", i == 0 ? std::vector<double>{1, 3, 10} : std::vector<double>{2, 30},
                               2, "oracle", "perceived"));
    alpha.push_back(proposed_by(trial_record(i, 2, 0), "a_planner", {5, 7}, 0, "sensors", i == 1 ? "oracle" : "perceived"));
  }
  scene.by_strategy = {zeta, alpha};
  const json c = oac::results::compare_statistics({"zeta", "alpha"}, {scene}, oac::results::TrialSuccess::any);
  const json& z = c["scenes"][0]["strategies"]["zeta"];
  const json& a = c["scenes"][0]["strategies"]["alpha"];
  EXPECT_EQ(z["strategy"], "z_planner");
  EXPECT_EQ(z["strategy_version"], "2");
  EXPECT_EQ(z["oracle"], true);
  EXPECT_EQ(z["oracle_modes"], json::array({"observation"}));
  EXPECT_DOUBLE_EQ(z["strategy_ms_per_cycle_median"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(z["invalid_grasps"].get<double>(), 4.0);
  // One trial with the planner's oracle knowledge marks the strategy.
  EXPECT_EQ(a["oracle"], true);
  EXPECT_EQ(a["oracle_modes"], json::array({"scene_knowledge"}));
  EXPECT_DOUBLE_EQ(a["strategy_ms_per_cycle_median"].get<double>(), 6.0);
  EXPECT_DOUBLE_EQ(a["invalid_grasps"].get<double>(), 0.0);

  const std::string table = oac::results::format_compare_table(c);
  const auto rows = rows_starting(table.substr(0, table.find("\n\n")), "scene_one ");
  ASSERT_EQ(rows.size(), 2u) << table;
  EXPECT_EQ(rows[0][2], "z_planner 2") << table;
  EXPECT_EQ(rows[0][3], "ORACLE: observation") << table;
  EXPECT_EQ(rows[0][12], "4") << "invalid grasps\n" << table;
  EXPECT_EQ(rows[0][13], "3.00") << "strategy ms per cycle\n" << table;
  EXPECT_EQ(rows[1][3], "ORACLE: scene_knowledge") << table;
  for (const char* header : {"invalid", "strategy ms per", "cycle (median)", "oracle", "mode"})
    EXPECT_NE(table.find(header), std::string::npos) << header << "\n" << table;

  // Records without a strategy (older runs) show "-" and no oracle mode.
  oac::results::SceneRecords plain{"scene_two", "scene_two.yaml", {{trial_record(0, 1, 1)}, {trial_record(0, 1, 0)}}};
  const json p = oac::results::compare_statistics({"x", "y"}, {plain}, oac::results::TrialSuccess::any);
  EXPECT_EQ(p["scenes"][0]["strategies"]["x"]["oracle"], false);
  const auto plain_rows = rows_starting(oac::results::format_compare_table(p), "scene_two ");
  ASSERT_FALSE(plain_rows.empty());
  EXPECT_EQ(plain_rows[0][2], "-");
  EXPECT_EQ(plain_rows[0][3], "no");
}
