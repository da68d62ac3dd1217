// Metric baselines: the noise interval of check, and the CLI on real results.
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

void write_summary(const fs::path& dir, const json& metrics, int ok = 10, int sim_errors = 0) {
  fs::create_directories(dir);
  oac::write_file_atomic(dir / "summary.json",
                         json{{"scenario", dir.filename().string()}, {"experiment", "e"}, {"trials", ok + sim_errors},
                              {"trials_ok", ok}, {"trials_sim_error", sim_errors}, {"metrics", metrics}}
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
                                     {"fresh", stats(2, 0, 10)}, {"unmeasured", {{"mean", nullptr}, {"std", nullptr}, {"n", 0}}}});
  write_summary(dir / "near" / "b", {{"x", stats(1, 0, 1)}});
  const auto near = oac::results::check_against(dir / "near", baseline);
  EXPECT_EQ(near.failures(), 0) << oac::results::format_check_report(near);
  EXPECT_NEAR(find(near, "noisy")->tolerance, 3.29 * std::sqrt(0.2), 1e-12);
  EXPECT_EQ(find(near, "fresh")->status, "new");
  EXPECT_EQ(find(near, "unmeasured"), nullptr) << "a declared metric the run did not measure is not new";
  EXPECT_EQ(near.new_scenarios, std::vector<std::string>{"b"});

  write_summary(dir / "far" / "a", {{"noisy", stats(11.6, 1, 10)}, {"exact", stats(5.001, 0, 10)}, {"gone", {{"mean", nullptr}, {"std", nullptr}, {"n", 0}}}});
  const auto far = oac::results::check_against(dir / "far", baseline);
  EXPECT_EQ(find(far, "noisy")->status, "moved");
  EXPECT_EQ(find(far, "exact")->status, "moved") << "a deterministic metric has only the round-off floor";
  EXPECT_EQ(find(far, "gone")->status, "missing");
  EXPECT_EQ(far.failures(), 3);
  const std::string text = oac::results::format_check_report(far);
  EXPECT_NE(text.find("FAIL a noisy"), std::string::npos) << text;
  EXPECT_NE(text.find("FAIL a gone: was 1 (n 10), now missing"), std::string::npos) << text;
  EXPECT_EQ(text.find("vanished"), std::string::npos) << "one word, missing: " << text;
  fs::remove_all(dir);
}

// A check that compared nothing cannot pass by accident: an unrelated results
// folder against a baseline fails, unless both flags allow it.
TEST(Baseline, AnUnrelatedFolderFailsTheCheck) {
  const fs::path dir = oac::test::fresh_dir("baseline", "unrelated");
  write_summary(dir / "base" / "a", {{"x", stats(1, 0, 1)}});
  const json baseline = oac::results::make_baseline(dir / "base");
  write_summary(dir / "other" / "c", {{"x", stats(1, 0, 1)}});
  oac::results::CheckRule rule;
  const auto other = oac::results::check_against(dir / "other", baseline, rule);
  EXPECT_EQ(other.failures(), 0) << "no metric moved";
  EXPECT_EQ(other.compared(), 0);
  EXPECT_EQ(other.missing_scenarios, std::vector<std::string>{"a"});
  EXPECT_FALSE(other.passed());
  const std::string text = oac::results::format_check_report(other);
  EXPECT_NE(text.find("FAIL nothing compared"), std::string::npos) << text;
  EXPECT_NE(text.find("FAIL missing scenario a"), std::string::npos) << text;
  EXPECT_NE(text.find("check: FAILED: 0 metrics compared"), std::string::npos) << text;

  rule.allow_missing_scenarios = true;
  EXPECT_FALSE(oac::results::check_against(dir / "other", baseline, rule).passed()) << "still nothing compared";
  rule.allow_nothing_compared = true;
  const auto allowed = oac::results::check_against(dir / "other", baseline, rule);
  EXPECT_TRUE(allowed.passed()) << oac::results::format_check_report(allowed);
  fs::remove_all(dir);
}

// Scenarios of the baseline that are not in the results fail the check; with
// --allow-missing (checking part of a suite) they are only reported.
TEST(Baseline, AScenarioOfTheBaselineMissingFromTheResultsFails) {
  const fs::path dir = oac::test::fresh_dir("baseline", "missing");
  write_summary(dir / "base" / "a", {{"x", stats(1, 0, 1)}});
  write_summary(dir / "base" / "b", {{"x", stats(2, 0, 1)}});
  const json baseline = oac::results::make_baseline(dir / "base");
  write_summary(dir / "part" / "a", {{"x", stats(1, 0, 1)}});
  oac::results::CheckRule rule;
  const auto part = oac::results::check_against(dir / "part", baseline, rule);
  EXPECT_EQ(part.failures(), 0);
  EXPECT_GT(part.compared(), 0);
  EXPECT_EQ(part.missing_scenarios, std::vector<std::string>{"b"});
  EXPECT_FALSE(part.passed()) << oac::results::format_check_report(part);
  rule.allow_missing_scenarios = true;
  const auto allowed = oac::results::check_against(dir / "part", baseline, rule);
  EXPECT_TRUE(allowed.passed());
  const std::string text = oac::results::format_check_report(allowed);
  EXPECT_NE(text.find("missing scenario b (in the baseline, not in these results; allowed by --allow-missing)"),
            std::string::npos) << text;
  EXPECT_NE(text.find("check: passed:"), std::string::npos) << text;
  fs::remove_all(dir);
}

// Trial counts compare as rates of the trials: more trials with every one ok
// pass, a trial that stops being ok fails, and a format-1 baseline (counts)
// reads the same way.
TEST(Baseline, ComparesTrialCountsAsRates) {
  const fs::path dir = oac::test::fresh_dir("baseline", "rates");
  write_summary(dir / "base" / "a", {{"x", stats(1, 0, 1)}}, 1);
  const json baseline = oac::results::make_baseline(dir / "base");
  const json& stored = baseline["scenarios"]["a"]["metrics"];
  EXPECT_FALSE(stored.contains("trials_ok")) << stored.dump();
  EXPECT_EQ(stored["trials_ok_rate"]["mean"], 1.0);
  EXPECT_EQ(stored["trials_sim_error_rate"]["mean"], 0.0);

  write_summary(dir / "two" / "a", {{"x", stats(1, 0, 2)}}, 2);
  const auto two = oac::results::check_against(dir / "two", baseline);
  EXPECT_TRUE(two.passed()) << oac::results::format_check_report(two);
  EXPECT_EQ(find(two, "trials_ok_rate")->status, "ok");

  write_summary(dir / "diverged" / "a", {{"x", stats(1, 0, 1)}}, 1, 1);
  const auto diverged = oac::results::check_against(dir / "diverged", baseline);
  EXPECT_EQ(find(diverged, "trials_ok_rate")->status, "moved");
  EXPECT_EQ(find(diverged, "trials_sim_error_rate")->status, "moved");
  EXPECT_NEAR(find(diverged, "trials_ok_rate")->mean, 0.5, 1e-15);
  EXPECT_FALSE(diverged.passed());

  // A format-1 file, as tests/baselines/quick.json was first written: counts, no made_at.
  const json format_1{{"format", 1},
                      {"scenarios",
                       {{"a",
                         {{"experiment", "e"}, {"trials", 1}, {"seed", 0},
                          {"metrics",
                           {{"x", stats(1, 0, 1)}, {"trials_ok", stats(1, 0, 1)}, {"trials_sim_error", stats(0, 0, 1)}}}}}}}};
  oac::write_file_atomic(dir / "format_1.json", format_1.dump(2));
  const json loaded = oac::results::load_baseline(dir / "format_1.json");
  EXPECT_EQ(loaded["scenarios"]["a"]["metrics"]["trials_ok_rate"]["mean"], 1.0);
  const auto old_two = oac::results::check_against(dir / "two", loaded);
  EXPECT_TRUE(old_two.passed()) << oac::results::format_check_report(old_two);
  EXPECT_TRUE(old_two.baseline_revision.empty());
  fs::remove_all(dir);
}

// The baseline says which commit it was made at (the source tree's HEAD, as
// the results database records it).
TEST(Baseline, RecordsTheCommitItWasMadeAt) {
  const fs::path dir = oac::test::fresh_dir("baseline", "made_at");
  write_summary(dir / "base" / "a", {{"x", stats(1, 0, 1)}});
  const json baseline = oac::results::make_baseline(dir / "base");
  ASSERT_TRUE(baseline.contains("made_at")) << baseline.dump();
  const auto provenance = oac::results::current_provenance();
  if (provenance.git_revision.empty()) {
    EXPECT_TRUE(baseline["made_at"]["git_revision"].is_null());
  } else {
    EXPECT_EQ(baseline["made_at"]["git_revision"], provenance.git_revision);
    EXPECT_EQ(baseline["made_at"]["git_dirty"], provenance.git_dirty);
  }
  const auto report = oac::results::check_against(dir / "base", baseline);
  EXPECT_EQ(report.baseline_revision, provenance.git_revision);
  fs::remove_all(dir);
}

// A broken baseline or summary.json is bad input: an InputError naming the
// file and the line, and exit 2 from the CLI with FILE:LINE on stderr.
TEST(Baseline, ABrokenFileIsAnInputErrorNamingIt) {
  const fs::path dir = oac::test::fresh_dir("baseline", "broken");
  write_summary(dir / "run" / "a", {{"x", stats(1, 0, 1)}});
  fs::create_directories(dir);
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
