// compare end to end through the CLI: two strategies on quick trials (its
// compare.json agrees with the statistics computed here), two parameter
// blocks of one strategy from a strategies file, the oracle against random
// on one object, and the bad input that stops it before any trial.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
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
    // Who proposed the grasps, as the records say.
    EXPECT_EQ(s["strategy"], strategy);
    EXPECT_EQ(s["strategy_version"], recs[0]["details"]["strategy"]["version"]);
    EXPECT_EQ(s["oracle"], false);
    EXPECT_TRUE(s["strategy_ms_per_cycle_median"].is_number());
    EXPECT_TRUE(s["invalid_grasps"].is_number());
    // Each run is the grasping experiment with that strategy.
    const json summary = json::parse(oac::read_text_file(dir / ("grasp_reflex-complex-complex_scene_1-" + std::string(strategy)) / "summary.json"));
    EXPECT_EQ(summary["experiment"], "grasp");
    EXPECT_EQ(recs[0]["details"]["strategy"]["name"], strategy);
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

namespace {

std::filesystem::path write_text(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
  return file;
}

// The strategy names of the results database's runs, in the order run.
std::vector<std::string> db_strategies(const fs::path& db) {
  const auto r = oac::test::run_shell_captured("python3 -c \"import sqlite3; "
                                               "print(' '.join(s for (s,) in sqlite3.connect('" + db.string() +
                                               "').execute('select strategy from runs order by rowid')))\"");
  std::vector<std::string> out;
  std::string word;
  for (char c : r.output) {
    if (c == ' ' || c == '\n') {
      if (!word.empty()) out.push_back(word);
      word.clear();
    } else {
      word += c;
    }
  }
  return out;
}

}  // namespace

// Two parameter blocks of one strategy, labelled: each reaches the reflex
// (aarno2007's grouping leaves fewer hypotheses than without it; popovic2008
// counts similar contour pairs), and the labels name the columns, the run
// folders and the database's runs.
TEST(Compare, StrategiesFileComparesTwoParameterBlocksOfOneStrategy) {
  const fs::path dir = oac::test::fresh_dir("compare", "blocks");
  const fs::path file = write_text(dir / "input" / "two_reflexes.yaml",
                                   "strategies:\n"
                                   "  - label: reflex_popovic\n"
                                   "    strategy: {name: reflex, ega_definition: popovic2008}\n"
                                   "  - label: reflex_aarno\n"
                                   "    strategy: {name: reflex, ega_definition: aarno2007}\n");
  const fs::path out = dir / "out";
  // The file itself says aarno2007: the popovic block must win over it.
  const auto r = oac::test::run_cli_captured({"compare", kScenarios + "grasp_reflex/aarno/cup_gr.yaml", "--strategies-file",
                                              file.string(), "--quick", "--trials", "1", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json c = json::parse(oac::read_text_file(out / "compare.json"));
  EXPECT_EQ(c["strategies"], json::array({"reflex_popovic", "reflex_aarno"}));
  const json& scene = c["scenes"][0];
  EXPECT_EQ(scene["strategies"]["reflex_popovic"]["strategy"], "reflex");
  EXPECT_EQ(scene["strategies"]["reflex_aarno"]["strategy"], "reflex");
  EXPECT_EQ(scene["pairs"][0]["a"], "reflex_popovic");
  EXPECT_EQ(scene["pairs"][0]["b"], "reflex_aarno");
  const auto popovic = oac::test::records(out / "grasp_reflex-aarno-cup_gr-reflex_popovic" / "trials.jsonl", true);
  const auto aarno = oac::test::records(out / "grasp_reflex-aarno-cup_gr-reflex_aarno" / "trials.jsonl", true);
  ASSERT_EQ(popovic.size(), 1u);
  ASSERT_EQ(aarno.size(), 1u);
  EXPECT_EQ(popovic[0]["seed"], aarno[0]["seed"]);
  const json& mp = popovic[0]["metrics"];
  const json& ma = aarno[0]["metrics"];
  EXPECT_GT(mp["similar_contour_pairs"].get<double>(), 0) << "popovic2008 pairs similar contours";
  EXPECT_EQ(ma["similar_contour_pairs"].get<double>(), 0) << "aarno2007 does not";
  EXPECT_EQ(mp["hypotheses_no_grouping"], mp["hypotheses_first_cycle"]);
  EXPECT_GT(ma["hypotheses_no_grouping"].get<double>(), ma["hypotheses_first_cycle"].get<double>());
  // The effective parameters each run records: its block's, and the file's own reflex parameters beside them.
  for (const char* label : {"reflex_popovic", "reflex_aarno"}) {
    const json summary =
        json::parse(oac::read_text_file(out / ("grasp_reflex-aarno-cup_gr-" + std::string(label)) / "summary.json"));
    EXPECT_EQ(summary["strategy"]["name"], "reflex");
    EXPECT_EQ(summary["strategy"]["params"]["ega_definition"], std::string(label) == "reflex_aarno" ? "aarno2007" : "popovic2008");
    EXPECT_EQ(summary["strategy"]["params"]["aarno_relations"], "none") << "the file's value reaches the strategy";
  }
  EXPECT_EQ(db_strategies(out / "results.sqlite"), (std::vector<std::string>{"reflex_popovic", "reflex_aarno"}));
  const std::string table = r.output.substr(r.output.find("scene "));
  EXPECT_NE(table.find("reflex_popovic  reflex 1"), std::string::npos) << table;
  fs::remove_all(dir);
}

// The oracle against the random baseline on one object: both runs get the
// same trial seeds and the same workcell, and the paired test counts every
// trial; the oracle's rows say it saw ground truth.
TEST(Compare, RandomAgainstTheOracleOnOneObjectPairsTheSameTrialSeeds) {
  const fs::path dir = oac::test::fresh_dir("compare", "oracle");
  const auto r = oac::test::run_cli_captured({"compare", kScenarios + "box_grasp/can.yaml", "--strategies", "random,oracle",
                                              "--quick", "--trials", "2", "-j", "2", "--out", dir.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json c = json::parse(oac::read_text_file(dir / "compare.json"));
  const json& scene = c["scenes"][0];
  const auto random = oac::test::records(dir / "box_grasp-can-random" / "trials.jsonl", true);
  const auto oracle = oac::test::records(dir / "box_grasp-can-oracle" / "trials.jsonl", true);
  ASSERT_EQ(random.size(), 2u);
  ASSERT_EQ(oracle.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(random[i]["trial"], oracle[i]["trial"]);
    EXPECT_EQ(random[i]["seed"], oracle[i]["seed"]) << "trial " << i;
  }
  EXPECT_NE(random[0]["seed"], random[1]["seed"]);
  EXPECT_EQ(oac::read_text_file(dir / "box_grasp-can-random" / "workcell.xml"),
            oac::read_text_file(dir / "box_grasp-can-oracle" / "workcell.xml"));
  const json& pair = scene["pairs"][0];
  EXPECT_EQ(pair["a"], "random");
  EXPECT_EQ(pair["b"], "oracle");
  EXPECT_EQ(pair["pairs"], 2);
  EXPECT_EQ(pair["both"].get<int>() + pair["a_only"].get<int>() + pair["b_only"].get<int>() + pair["neither"].get<int>(), 2);
  EXPECT_DOUBLE_EQ(pair["p_value"].get<double>(), mcnemar_exact_p(pair["a_only"].get<long long>(), pair["b_only"].get<long long>()));
  EXPECT_EQ(scene["strategies"]["oracle"]["oracle"], true);
  EXPECT_EQ(scene["strategies"]["oracle"]["oracle_modes"], json::array({"observation"}));
  EXPECT_EQ(scene["strategies"]["random"]["oracle"], false);
  EXPECT_NE(r.output.find("ORACLE: observation"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

// Bad input stops compare with exit 2 and a message naming what is wrong,
// before any trial runs.
TEST(Compare, BadStrategiesExitTwoBeforeAnyTrial) {
  const fs::path dir = oac::test::fresh_dir("compare", "bad");
  const std::string scene = kScenarios + "box_grasp/can.yaml";
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const fs::path typo = write_text(dir / "typo.yaml",
                                   "strategies:\n"
                                   "  - label: one\n"
                                   "    strategy: {name: reflex, ega_defnition: aarno2007}\n"
                                   "  - strategy: random\n");
  const fs::path twice = write_text(dir / "twice.yaml",
                                    "strategies:\n"
                                    "  - strategy: {name: reflex, ega_definition: aarno2007}\n"
                                    "  - strategy: reflex\n");
  const fs::path unknown_key = write_text(dir / "unknown_key.yaml",
                                          "strategies:\n"
                                          "  - strategy: random\n"
                                          "    lable: r\n"
                                          "  - strategy: oracle\n");
  const std::vector<Case> cases = {
      {{"--strategies", "random, orcale"}, "--strategies: no strategy 'orcale' (did you mean 'oracle'?); registered: "},
      {{"--strategies", "random,random"}, "two strategies have the label 'random'"},
      {{"--strategies", "random"}, "give at least two strategies"},
      {{"--strategies", "random,external:no_such_strategy.py"}, "no file 'no_such_strategy.py'"},
      {{"--strategies-file", typo.string()},
       typo.string() + ":3: strategy.ega_defnition: strategy 'reflex' has no parameter 'ega_defnition' (did you mean 'ega_definition'?)"},
      {{"--strategies-file", twice.string()},
       twice.string() + ":3: strategies[1].label: duplicate label 'reflex' (first at line 2)"},
      {{"--strategies-file", unknown_key.string()}, unknown_key.string() + ":3: strategies[0].lable: unknown key 'lable'"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = {"compare", scene};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const fs::path out = dir / "out";
    args.insert(args.end(), {"--out", out.string()});
    const auto r = oac::test::run_cli_captured(args);
    EXPECT_EQ(r.exit_code, 2) << c.args.back() << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << "expected: " << c.message << "\ngot: " << r.output;
    EXPECT_FALSE(fs::exists(out / "box_grasp-can-random")) << "a trial ran: " << r.output;
  }
  fs::remove_all(dir);
}

// External strategies in both forms: external:PATH relative to the current
// directory, and a strategies file's block whose script path is relative to
// that file (not to the current directory); the one that proposes grasps
// outside the workspace has them counted as invalid grasps.
TEST(Compare, ComparesExternalStrategiesFromTheCommandLineAndAStrategiesFile) {
  const fs::path dir = oac::test::fresh_dir("compare", "external");
  const fs::path data = fs::path(OACBENCH_TEST_DATA) / "strategies";
  fs::create_directories(dir / "input" / "sub");
  fs::copy_file(data / "outside_workspace.py", dir / "input" / "sub" / "outside_workspace.py");
  const fs::path file = write_text(dir / "input" / "strategies.yaml",
                                   "strategies:\n"
                                   "  - label: outside\n"
                                   "    strategy: {external: [python3, sub/outside_workspace.py]}\n"
                                   "  - strategy: random\n");
  const std::string scene = kScenarios + "box_grasp/can.yaml";
  const auto from_file = oac::test::run_cli_captured(
      {"compare", scene, "--strategies-file", file.string(), "--quick", "--trials", "1", "--out", (dir / "a").string()});
  ASSERT_EQ(from_file.exit_code, 0) << from_file.output;
  const json a = json::parse(oac::read_text_file(dir / "a" / "compare.json"));
  const json& outside = a["scenes"][0]["strategies"]["outside"];
  EXPECT_EQ(outside["strategy"], "external:outside_workspace");
  EXPECT_GT(outside["invalid_grasps"].get<double>(), 0) << outside.dump();
  EXPECT_EQ(a["scenes"][0]["strategies"]["random"]["invalid_grasps"].get<double>(), 0);

  // external:PATH from the source folder: the label is the script's stem.
  const auto from_flag = oac::test::run_shell_captured(
      oac::test::cli_command({"compare", scene, "--strategies", "random,external:tests/data/strategies/good.py", "--quick",
                              "--trials", "1", "--out", (dir / "b").string()}),
      OACBENCH_SOURCE_DIR);
  ASSERT_EQ(from_flag.exit_code, 0) << from_flag.output;
  const json b = json::parse(oac::read_text_file(dir / "b" / "compare.json"));
  EXPECT_EQ(b["strategies"], json::array({"random", "good"}));
  EXPECT_EQ(b["scenes"][0]["strategies"]["good"]["strategy"], "external:good");
  EXPECT_EQ(b["scenes"][0]["strategies"]["good"]["strategy_version"], "1.2");
  const auto random = oac::test::records(dir / "b" / "box_grasp-can-random" / "trials.jsonl", true);
  const auto good = oac::test::records(dir / "b" / "box_grasp-can-good" / "trials.jsonl", true);
  ASSERT_EQ(good.size(), 1u);
  EXPECT_EQ(good[0]["status"], "ok") << good[0].dump();
  EXPECT_EQ(good[0]["seed"], random[0]["seed"]);
  fs::remove_all(dir);
}

// Saved grasps compared with a strategy: grasps:FILE replays the file's
// grasps per scene, trial and cycle on the same trials as the oracle's.
TEST(Compare, ComparesAGraspFileWithAStrategyOnTheSameTrials) {
  const fs::path dir = oac::test::fresh_dir("compare", "grasps_file");
  const auto r = oac::test::run_shell_captured(
      oac::test::cli_command({"compare", "scenarios/grasp/grasps_file_tea_box.yaml", "--strategies",
                              "oracle,grasps:scenarios/grasp/tea_box_grasps.jsonl", "-j", "2", "--out", dir.string()}),
      OACBENCH_SOURCE_DIR);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json c = json::parse(oac::read_text_file(dir / "compare.json"));
  EXPECT_EQ(c["strategies"], json::array({"oracle", "tea_box_grasps"}));
  const json& saved = c["scenes"][0]["strategies"]["tea_box_grasps"];
  EXPECT_EQ(saved["strategy"], "grasps_file");
  EXPECT_EQ(saved["oracle"], false);
  // The file's trials: 0 the good grasp, 1 an invalid one, one too low and
  // the good one, 2 no entry (scenarios/grasp/grasps_file_tea_box.yaml).
  EXPECT_EQ(saved["trials"], 3);
  EXPECT_EQ(saved["trial_successes"], 2);
  EXPECT_EQ(saved["invalid_grasps"], 1);
  const auto oracle = oac::test::records(dir / "grasp-grasps_file_tea_box-oracle" / "trials.jsonl", true);
  const auto replayed = oac::test::records(dir / "grasp-grasps_file_tea_box-tea_box_grasps" / "trials.jsonl", true);
  ASSERT_EQ(replayed.size(), 3u);
  ASSERT_EQ(oracle.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(oracle[i]["seed"], replayed[i]["seed"]) << "trial " << i;
  EXPECT_EQ(replayed[2]["metrics"]["attempts"], 0.0);
  fs::remove_all(dir);
}

// A strategy that misbehaves in trial 1 costs that trial alone, as in `run`:
// compare runs on, writes its comparison, and exits 1 (issue 26: an errored
// trial counts in the exit code).
TEST(Compare, AnErroredTrialKeepsTheComparisonAndExitsOne) {
  const fs::path dir = oac::test::fresh_dir("compare", "errored");
  const fs::path data = fs::path(OACBENCH_TEST_DATA) / "strategies";
  const auto r = oac::test::run_cli_captured(
      {"compare", (data / "misbehaves_in_trial_1.yaml").string(), "--strategies",
       "random,external:" + (data / "misbehaves_in_trial_1.py").string(), "--trials", "2", "-j", "1", "--out",
       dir.string()});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("ERRORED 1 trials in all"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "compare.json"));
  const auto external = oac::test::records(dir / "misbehaves_in_trial_1-misbehaves_in_trial_1" / "trials.jsonl", true);
  ASSERT_EQ(external.size(), 2u);
  int errored = 0;
  for (const auto& t : external) errored += t["status"] == "strategy_error";
  EXPECT_EQ(errored, 1);
}
