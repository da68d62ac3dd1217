// Metric baselines: the noise interval of check, and the CLI on real results.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_run.hpp"
#include "core/paths.hpp"
#include "results/baseline.hpp"
#include "results_cli.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

void write_summary(const fs::path& dir, const json& metrics, int ok = 10) {
  fs::create_directories(dir);
  oac::write_file_atomic(dir / "summary.json",
                         json{{"scenario", dir.filename().string()}, {"experiment", "e"}, {"trials", ok},
                              {"trials_ok", ok}, {"trials_sim_error", 0}, {"metrics", metrics}}
                             .dump());
}

json stats(double mean, double std, int n) { return json{{"mean", mean}, {"std", std}, {"n", n}}; }

const oac::results::MetricCheck* find(const oac::results::CheckReport& r, const std::string& metric) {
  for (const auto& m : r.metrics)
    if (m.metric == metric) return &m;
  return nullptr;
}

}  // namespace

TEST(Baseline, FailsOnlyBeyondTheNoiseOfBothRuns) {
  const fs::path dir = oac::test::fresh_dir("baseline", "rule");
  write_summary(dir / "base" / "a", {{"noisy", stats(10, 1, 10)}, {"exact", stats(5, 0, 10)}, {"gone", stats(1, 0, 10)},
                                     {"wall_ms", stats(3, 1, 10)}});
  const json baseline = oac::results::make_baseline(dir / "base");
  ASSERT_TRUE(baseline["scenarios"].contains("a"));
  EXPECT_FALSE(baseline["scenarios"]["a"]["metrics"].contains("wall_ms")) << "timings are not baselined";

  // se = sqrt(1/10 + 1/10) = 0.447, tolerance 3.29 se = 1.47.
  write_summary(dir / "near" / "a", {{"noisy", stats(11.4, 1, 10)}, {"exact", stats(5 + 1e-9, 0, 10)}, {"gone", stats(1, 0, 10)},
                                     {"fresh", stats(2, 0, 10)}});
  write_summary(dir / "near" / "b", {{"x", stats(1, 0, 1)}});
  const auto near = oac::results::check_against(dir / "near", baseline);
  EXPECT_EQ(near.failures(), 0) << oac::results::format_check_report(near);
  EXPECT_NEAR(find(near, "noisy")->tolerance, 3.29 * std::sqrt(0.2), 1e-12);
  EXPECT_EQ(find(near, "fresh")->status, "new");
  EXPECT_EQ(near.new_scenarios, std::vector<std::string>{"b"});

  write_summary(dir / "far" / "a", {{"noisy", stats(11.6, 1, 10)}, {"exact", stats(5.001, 0, 10)}, {"gone", {{"mean", nullptr}, {"std", nullptr}, {"n", 0}}}});
  const auto far = oac::results::check_against(dir / "far", baseline);
  EXPECT_EQ(find(far, "noisy")->status, "moved");
  EXPECT_EQ(find(far, "exact")->status, "moved") << "a deterministic metric has only the round-off floor";
  EXPECT_EQ(find(far, "gone")->status, "vanished");
  EXPECT_EQ(far.failures(), 3);
  const std::string text = oac::results::format_check_report(far);
  EXPECT_NE(text.find("FAIL a noisy"), std::string::npos) << text;

  // Scenarios of the baseline that were not run are reported, not failures.
  write_summary(dir / "other" / "c", {{"x", stats(1, 0, 1)}});
  const auto other = oac::results::check_against(dir / "other", baseline);
  EXPECT_EQ(other.failures(), 0);
  EXPECT_EQ(other.missing_scenarios, std::vector<std::string>{"a"});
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
  fs::remove_all(dir);
}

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
