// Metric baselines: the noise interval of check, on summaries written by the
// test (tests/e2e/test_baseline_cli.cpp runs the CLI on real results).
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
