// Metric baselines through the CLI on real results: check, its input errors,
// and suite --scenarios-at-once recording what one at a time does.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_run.hpp"
#include "core/paths.hpp"
#include "harness/scenario.hpp"
#include "results/baseline.hpp"
#include "results/database.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A trial's records without what the machine decides: wall_* metrics (dropped
// by records()) and the timings named *_ms, as the baseline leaves them out.
std::vector<json> machine_free_records(const fs::path& file) {
  auto out = oac::test::records(file, true);
  for (auto& j : out)
    for (auto it = j["metrics"].begin(); it != j["metrics"].end();) {
      const std::string& k = it.key();
      it = k.size() > 3 && k.compare(k.size() - 3, 3, "_ms") == 0 ? j["metrics"].erase(it) : std::next(it);
    }
  return out;
}

}  // namespace

// A broken baseline or summary.json is bad input: an InputError naming the
// file and the line, and exit 2 from the CLI with FILE:LINE on stderr.
TEST(Baseline, ABrokenFileIsAnInputErrorNamingIt) {
  const fs::path dir = oac::test::fresh_dir("baseline", "broken");
  // Results of one scenario, "a", with one metric.
  fs::create_directories(dir / "run" / "a");
  oac::write_file_atomic(dir / "run" / "a" / "summary.json",
                         R"({"scenario": "a", "experiment": "e", "trials": 10, "trials_ok": 10, "trials_sim_error": 0, )"
                         R"("metrics": {"x": {"mean": 1, "std": 0, "n": 1}}})");
  const fs::path broken = dir / "broken.json";
  oac::write_file_atomic(broken, "{\n  \"format\": 2,\n  \"scenarios\": {\n    <oops\n");
  try {
    oac::results::load_baseline(broken);
    ADD_FAILURE() << "no error";
  } catch (const oac::harness::InputError& e) {
    EXPECT_EQ(e.file, broken.string());
    EXPECT_EQ(e.line, 4);
    EXPECT_EQ(e.field, "JSON syntax");
  }
  const auto cli = oac::test::run_cli_captured({"check", (dir / "run").string(), "--against", broken.string()});
  EXPECT_EQ(cli.exit_code, 2) << cli.output;
  EXPECT_NE(cli.output.find(broken.string() + ":4: JSON syntax: "), std::string::npos) << cli.output;

  // Valid JSON that is not a baseline names the field.
  oac::write_file_atomic(dir / "not_a_baseline.json", R"({"format": 2, "scenarios": {"a": {"metrics": {"x": {"mean": "1"}}}}})");
  const auto shape = oac::test::run_cli_captured({"check", (dir / "run").string(), "--against", (dir / "not_a_baseline.json").string()});
  EXPECT_EQ(shape.exit_code, 2) << shape.output;
  EXPECT_NE(shape.output.find("not_a_baseline.json: scenarios.a.metrics.x.mean: "), std::string::npos) << shape.output;

  // A truncated summary.json in the results (a killed copy) names that file, for check and baseline save.
  const fs::path summary = dir / "run" / "a" / "summary.json";
  oac::write_file_atomic(summary, "{\"metrics\": ");
  const fs::path baseline = dir / "base.json";
  oac::write_file_atomic(baseline, R"({"format": 2, "scenarios": {"a": {"metrics": {}}}})");
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"check", (dir / "run").string(), "--against", baseline.string()},
           {"baseline", "save", (dir / "run").string(), "--to", (dir / "new.json").string()}}) {
    const auto r = oac::test::run_cli_captured(args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(summary.string() + ":1: JSON syntax: "), std::string::npos) << r.output;
  }
  fs::remove_all(dir);
}

TEST(Baseline, CheckPassesOnTheSameResultsAndFailsOnAWorsenedMetric) {
  const fs::path dir = oac::test::fresh_dir("baseline", "cli");
  const std::string file = std::string(OACBENCH_SOURCE_DIR) + "/scenarios/settle/foam_10_random.yaml";
  ASSERT_EQ(oac::test::run_cli({"run", file, "--out", (dir / "suite" / "settle-foam").string(), "--trials", "2"}), 0);
  const std::string baseline = (dir / "baseline.json").string();
  ASSERT_EQ(oac::test::run_cli({"baseline", "save", (dir / "suite").string(), "--to", baseline}), 0);

  // A re-run of the same revision passes.
  ASSERT_EQ(oac::test::run_cli({"run", file, "--out", (dir / "rerun" / "settle-foam").string(), "--trials", "2"}), 0);
  const auto same = oac::test::run_cli_captured({"check", (dir / "rerun").string(), "--against", baseline});
  EXPECT_EQ(same.exit_code, 0) << same.output;

  // The same results with one metric worsened by a few of its standard deviations fail, naming it.
  fs::copy(dir / "rerun", dir / "worse", fs::copy_options::recursive);
  const fs::path summary = dir / "worse" / "settle-foam" / "summary.json";
  json s = json::parse(oac::read_text_file(summary));
  json& m = s["metrics"]["time_to_rest_s"];
  m["mean"] = m["mean"].get<double>() + 5 * std::max(m["std"].get<double>(), 0.01);
  oac::write_file_atomic(summary, s.dump(2));
  const auto worse = oac::test::run_cli_captured({"check", (dir / "worse").string(), "--against", baseline});
  EXPECT_EQ(worse.exit_code, 1) << worse.output;
  EXPECT_NE(worse.output.find("FAIL settle-foam time_to_rest_s"), std::string::npos) << worse.output;

  // An unrelated results folder exits 1 (nothing compared, the baseline's scenario missing), unless allowed.
  fs::create_directories(dir / "unrelated");
  fs::copy(dir / "rerun" / "settle-foam", dir / "unrelated" / "other-name", fs::copy_options::recursive);
  const auto unrelated = oac::test::run_cli_captured({"check", (dir / "unrelated").string(), "--against", baseline});
  EXPECT_EQ(unrelated.exit_code, 1) << unrelated.output;
  EXPECT_NE(unrelated.output.find("FAIL nothing compared"), std::string::npos) << unrelated.output;
  const auto allowed = oac::test::run_cli_captured(
      {"check", (dir / "unrelated").string(), "--against", baseline, "--allow-missing", "--allow-nothing-compared"});
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
  fs::remove_all(dir);
}

// Running scenarios at the same time changes nothing a scenario records: each
// one's trials depend only on its own seed.
TEST(Suite, ScenariosAtOnceRecordTheSameTrialsAsOneAtATime) {
  const fs::path dir = oac::test::fresh_dir("baseline", "suite_at_once");
  const std::string one = (dir / "one").string(), three = (dir / "three").string();
  ASSERT_EQ(oac::test::run_cli({"suite", "--quick", "--filter", "_t09", "--jobs", "1", "--out", one}), 0);
  const auto at_once = oac::test::run_cli_captured(
      {"suite", "--quick", "--filter", "_t09", "--scenarios-at-once", "3", "--jobs", "1", "--out", three});
  ASSERT_EQ(at_once.exit_code, 0) << at_once.output;
  std::size_t folders = 0;
  for (const auto& entry : fs::directory_iterator(one)) {
    if (!fs::exists(entry.path() / "trials.jsonl")) continue;
    ++folders;
    const fs::path twin = fs::path(three) / entry.path().filename();
    ASSERT_TRUE(fs::exists(twin / "trials.jsonl")) << twin;
    EXPECT_EQ(machine_free_records(entry.path() / "trials.jsonl"), machine_free_records(twin / "trials.jsonl"))
        << entry.path().filename();
  }
  EXPECT_GE(folders, 15u);
  // Each scenario's summary line was printed once.
  std::size_t lines = 0;
  for (std::size_t at = at_once.output.find("mvbb_decomposition"); at != std::string::npos;
       at = at_once.output.find("mvbb_decomposition", at + 1))
    ++lines;
  EXPECT_GE(lines, folders);
  fs::remove_all(dir);
}
