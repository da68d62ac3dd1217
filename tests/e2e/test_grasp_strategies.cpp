// The grasping experiment with its strategy named in the scenario
// (`experiment: grasp`, `strategy:`; docs/strategies.md), end to end: a
// built-in strategy gives the trials of its own experiment, the oracle
// strategy grasps single objects from the truth nearly always and its
// records say it ran in an oracle mode, and a strategy the scenario names
// wrongly is bad input at its line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = oac::test::fresh_dir("grasp_strategies", name);
  fs::create_directories(dir);
  return dir;
}
using oac::test::run_cli;
using oac::test::run_cli_stderr;

std::string data(const std::string& dir, const std::string& name) {
  return (fs::path(OACBENCH_TEST_DATA) / dir / name).string();
}

json summary_of(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return json::parse(in);
}

fs::path write_file(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

// A shipped scenario's text with its experiment line replaced.
std::string with_experiment(const fs::path& file, const std::string& experiment_and_strategy) {
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return std::regex_replace(text, std::regex("experiment: [a-z_]+"), experiment_and_strategy);
}

}  // namespace

// `experiment: grasp` with `strategy: reflex` is grasp_reflex: the same trial
// records, attempt by attempt; only the record of what the planner knew is new.
TEST(GraspStrategies, TheReflexAsAStrategyGivesTheReflexExperimentsTrials) {
  const auto a = fresh_dir("reflex_experiment"), b = fresh_dir("reflex_strategy");
  ASSERT_EQ(run_cli({"run", data("reflex", "box_alone.yaml"), "--out", a.string(), "--jobs", "2"}), 0);
  ASSERT_EQ(run_cli({"run", data("grasp", "box_alone_reflex_strategy.yaml"), "--out", b.string(), "--jobs", "2"}), 0);
  auto ra = oac::test::records(a / "trials.jsonl", true), rb = oac::test::records(b / "trials.jsonl", true);
  ASSERT_EQ(ra.size(), 2u);
  ASSERT_EQ(rb.size(), 2u);
  double attempts = 0;
  for (std::size_t k = 0; k < ra.size(); ++k) {
    EXPECT_EQ(rb[k]["details"]["strategy"]["name"], "reflex");
    EXPECT_EQ(rb[k]["details"]["strategy"]["observation"], "sensors");
    EXPECT_EQ(rb[k]["details"]["strategy"]["scene_knowledge"], "perceived");
    rb[k]["details"]["strategy"].erase("scene_knowledge");
    EXPECT_EQ(ra[k], rb[k]) << "trial " << k;
    for (const auto& att : rb[k]["details"]["attempts"]) {
      EXPECT_EQ(att["strategy"], "reflex");
      EXPECT_EQ(att["strategy_version"], "1");
      EXPECT_GE(att["rank"].get<int>(), 0);
      EXPECT_TRUE(att.contains("score"));
    }
    attempts += rb[k]["metrics"]["attempts"].get<double>();
  }
  EXPECT_GT(attempts, 0);
  // The strategy's own time per cycle, apart from planning and physics (a
  // wall time, so left out of the comparison above).
  std::ifstream raw(b / "trials.jsonl");
  std::string line;
  ASSERT_TRUE(std::getline(raw, line));
  const json first = json::parse(line);
  for (const auto& c : first["details"]["cycles"]) EXPECT_GE(c["wall_strategy_ms"].get<double>(), 0.0);
  for (const auto& att : first["details"]["attempts"]) EXPECT_GT(att["wall_strategy_ms"].get<double>(), 0.0);
  const json s = summary_of(b);
  EXPECT_EQ(s["experiment"], "grasp");
  EXPECT_EQ(s["strategy"]["name"], "reflex");
  EXPECT_EQ(s["strategy"]["params"]["ega_definition"], "popovic2008");
  EXPECT_EQ(s["strategy"]["params"]["selection"], "verticality") << "every effective parameter is recorded";
}

// The oracle grasps from the true poses: on single objects the PG70 can take
// from above it should succeed at its first attempt nearly always. Its
// records say it ran in an oracle mode.
TEST(GraspStrategies, TheOracleGraspsSingleObjectsNearlyAlwaysAndSaysItIsAnOracle) {
  const fs::path shipped = fs::path(OACBENCH_SOURCE_DIR) / "scenarios" / "grasp_reflex" / "thesis_objects";
  const auto dir = fresh_dir("oracle");
  int trials = 0, first_successes = 0;
  for (const char* object : {"object02_box", "object03_pan", "object04_bottle", "object08_bowl", "object12_thin_plate",
                             "object13_carton"}) {
    std::string text = with_experiment(shipped / (std::string(object) + ".yaml"), "experiment: grasp\nstrategy: oracle");
    text = std::regex_replace(text, std::regex("\nexpect:[\\s\\S]*"), "\n");  // the reflex's expectations
    const fs::path file = write_file(dir / (std::string(object) + ".yaml"), text);
    const fs::path out = dir / object;
    ASSERT_EQ(run_cli({"run", file.string(), "--out", out.string(), "--trials", "3", "--jobs", "2"}), 0) << object;
    for (const auto& r : oac::test::records(out / "trials.jsonl", true)) {
      ++trials;
      EXPECT_EQ(r["details"]["strategy"]["observation"], "oracle");
      const auto& attempts = r["details"]["attempts"];
      ASSERT_FALSE(attempts.empty()) << object << " trial " << r["trial"];
      if (attempts[0]["outcome"] == "success") ++first_successes;
      else ADD_FAILURE() << object << " trial " << r["trial"] << ": the oracle's first attempt ended "
                         << attempts[0]["outcome"] << " (" << attempts[0]["label"] << ")";
    }
  }
  EXPECT_EQ(trials, 18);
  EXPECT_GE(first_successes, 17) << "the evaluator's upper bound";
}

// A strategy named wrongly is bad input at its line and field, and nothing runs.
TEST(GraspStrategies, AStrategyNamedWronglyIsBadInputAtItsLine) {
  const auto dir = fresh_dir("bad");
  const std::string scene =
      "cameras:\n  stereo: {lens: 43deg, position: [1.05, -0.30, 0.45], look_at: [0.45, 0.0, -0.22]}\n"
      "scene:\n  floor: foam\n  objects:\n"
      "    - {type: box, name: tea_box, pose: {position: [0.42, 0.02, -0.25], rpy_deg: [0, 0, 0]}}\n";
  struct Case {
    const char* name;
    std::string head;
    std::string expected;  // a part of the one message
  };
  const std::vector<Case> cases = {
      {"unknown", "experiment: grasp\nstrategy: reflx\n", ":2: strategy: no strategy 'reflx' (did you mean 'reflex'?)"},
      {"misspelt_param", "experiment: grasp\nstrategy:\n  name: reflex\n  ega_defintion: aarno2007\n",
       ":4: strategy.ega_defintion: strategy 'reflex' has no parameter 'ega_defintion'"},
      {"bad_choice", "experiment: grasp\nstrategy: {name: reflex, selection: best}\n", ":2: strategy.selection:"},
      {"missing", "experiment: grasp\n", ":1: strategy: experiment 'grasp' needs `strategy:`"},
      {"not_grasp", "experiment: settle\nstrategy: random\n", ":2: strategy: experiment 'settle' takes no strategy"},
      {"two_forms", "experiment: grasp\nstrategy: {name: random, grasps_file: g.jsonl}\n",
       ":2: strategy: give one of `name`, `external` and `grasps_file`"},
  };
  for (const auto& c : cases) {
    const fs::path file = write_file(dir / (std::string(c.name) + ".yaml"), c.head + scene);
    const auto r = run_cli_stderr({"validate", file.string()});
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(file.string() + c.expected), std::string::npos) << c.name << ": " << r.output;
    const auto run = run_cli_stderr({"run", file.string(), "--out", (dir / c.name).string()});
    EXPECT_EQ(run.exit_code, 2) << c.name;
    EXPECT_FALSE(fs::exists(dir / c.name / "trials.jsonl")) << c.name;
  }
}
