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

// {"format": 1, "rule": ..., "scenarios": {key: {"experiment", "trials",
//  "metrics": {name: {"mean", "std", "n"}}}}}. Besides the experiment's
// metrics, trials_ok and trials_sim_error are stored (std 0), so a trial that
// starts diverging is caught.
nlohmann::json make_baseline(const std::filesystem::path& dir);

struct CheckRule {
  double z = 3.29;
  double relative_floor = 1e-6;   // floor = relative_floor * max(1, |mean_base|)
};

struct MetricCheck {
  std::string scenario, metric;
  // ok | moved (failure) | vanished (failure: the baseline has a value, the run none) |
  // new (not in the baseline: reported only)
  std::string status;
  double base_mean = 0, base_std = 0, mean = 0, std = 0, tolerance = 0;
  long long base_n = 0, n = 0;
};

struct CheckReport {
  std::vector<MetricCheck> metrics;
  std::vector<std::string> new_scenarios;       // in the run, not in the baseline (reported)
  std::vector<std::string> missing_scenarios;   // in the baseline, not in the run (reported)
  int failures() const;
};

CheckReport check_against(const std::filesystem::path& dir, const nlohmann::json& baseline, const CheckRule& rule = {});

// Human-readable lines: every failure, the new and missing ones, a count line.
std::string format_check_report(const CheckReport& report);

}  // namespace oac::results
