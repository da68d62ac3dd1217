#pragma once
// Metric baselines (docs/results-db.md, "Baselines"): `baseline save` stores,
// per scenario and metric, the mean with its spread (std, n) of a results
// folder; `check` compares a new folder against it and fails when a metric
// moved further than its noise allows.
//
// The rule (Welch's standard error of a difference of two means):
//   |mean_new - mean_base| <= max(z * sqrt(std_base^2 / n_base + std_new^2 / n_new), floor)
// with z = 3.29 (two-sided 99.9 %: a suite checks hundreds of metrics, so a
// 95 % interval would flag a few by chance on every run) and floor =
// 1e-6 * max(1, |mean_base|), a round-off allowance, not a tolerance: the
// simulation is deterministic, so a metric with std 0 (one trial, or equal
// values) must come out equal up to floating-point noise.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace oac::results {

// The run folders (holding summary.json) in a results folder, keyed by their
// path under it with '/' as '-' (a suite's folder names); a run folder itself
// gives one entry keyed by its scenario name.
std::vector<std::pair<std::string, std::filesystem::path>> find_run_folders(const std::filesystem::path& dir);

// Whether a metric is a measurement of the machine (wall_* and *_ms timings),
// left out of baselines because it changes from run to run.
bool is_timing_metric(const std::string& name);

// Reads and parses a JSON file. A syntax error, or a file that cannot be read,
// throws harness::InputError naming the file and the line, so bad input exits
// 2 with FILE:LINE like a bad scenario file.
nlohmann::json read_json_file(const std::filesystem::path& file);

// {"format": 2, "rule": ..., "made_at": {"git_revision", "git_dirty"},
//  "scenarios": {key: {"experiment", "trials", "seed",
//  "metrics": {name: {"mean", "std", "n"}}}}}. Besides the experiment's
// metrics, trials_ok_rate and trials_sim_error_rate (trials_ok / trials and
// trials_sim_error / trials, std 0) are stored, so a trial that starts
// diverging is caught, and a run with more or fewer trials compares as a rate.
// made_at is results::current_provenance() when the baseline was saved
// (git_revision null outside a git checkout).
nlohmann::json make_baseline(const std::filesystem::path& dir);

// A baseline file, checked: harness::InputError naming the file and the field
// when it is not one. Format 1 files (trial counts trials_ok and
// trials_sim_error, no made_at) are read with their counts turned into the
// rates of format 2.
nlohmann::json load_baseline(const std::filesystem::path& file);

struct CheckRule {
  double z = 3.29;
  double relative_floor = 1e-6;   // floor = relative_floor * max(1, |mean_base|)
  // A scenario of the baseline that is not in the results fails the check
  // unless allowed (`check --allow-missing`: checking part of a suite).
  bool allow_missing_scenarios = false;
  // A check that compared no metric at all fails unless allowed
  // (`check --allow-nothing-compared`): an unrelated folder must not pass.
  bool allow_nothing_compared = false;
};

struct MetricCheck {
  std::string scenario, metric;
  // ok | moved (failure) | missing (failure: the baseline has a value, the run none) |
  // new (not in the baseline: reported only)
  std::string status;
  double base_mean = 0, base_std = 0, mean = 0, std = 0, tolerance = 0;
  long long base_n = 0, n = 0;
};

struct CheckReport {
  std::vector<MetricCheck> metrics;
  std::vector<std::string> new_scenarios;       // in the run, not in the baseline (reported)
  std::vector<std::string> missing_scenarios;   // in the baseline, not in the run (a failure unless allowed)
  CheckRule rule;                               // the rule the check ran with
  std::string baseline_revision;                // the baseline's made_at git revision ("" when unknown)
  bool baseline_dirty = false;                  // made with uncommitted changes
  int compared() const;   // metrics with a baseline value: ok, moved or missing
  int failures() const;   // metrics moved or missing
  // No failed metric, no missing scenario (unless allowed), and at least one
  // metric compared (unless allowed): `check` exits 0 exactly then.
  bool passed() const;
};

CheckReport check_against(const std::filesystem::path& dir, const nlohmann::json& baseline, const CheckRule& rule = {});

// Human-readable lines: every failure, the new and missing ones, and a last
// line with the verdict and the counts.
std::string format_check_report(const CheckReport& report);

}  // namespace oac::results
