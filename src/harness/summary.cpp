#include "harness/summary.hpp"
#include "harness/run_workcell.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>

namespace oac::harness {

using nlohmann::json;

namespace {

// The rig as summary.json records it, so a reader sees which camera a run had.
json camera_json(const sim::StereoCameraSpec& c) {
  return json{{"model", c.name},          {"lens", c.lens},         {"resolution", {c.width, c.height}},
              {"baseline_m", c.baseline}, {"position_m", c.position}, {"look_at_m", c.look_at},
              {"znear_m", c.znear},       {"zfar_m", c.zfar}};
}

json metric_stats(const std::vector<double>& v) {
  if (v.empty()) return json{{"n", 0}, {"mean", nullptr}, {"std", nullptr}, {"min", nullptr}, {"max", nullptr}};
  double sum = 0, lo = v.front(), hi = v.front();
  for (double x : v) {
    sum += x;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  const double mean = sum / static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double sd = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  return json{{"n", v.size()}, {"mean", mean}, {"std", sd}, {"min", lo}, {"max", hi}};
}

// Trials that did not end ok: their metrics are missing from the summary, so
// the run did less than it was asked to.
std::optional<RunWarning> unfinished_trials_warning(const Experiment& e, const std::vector<json>& trials) {
  int unfinished = 0;
  std::string first;
  for (const auto& t : trials) {
    const std::string status = t.value("status", "");
    if (status == to_string(TrialStatus::ok)) continue;
    if (unfinished++ == 0)
      first = "trial " + std::to_string(t.value("trial", -1)) + ": " + status +
              (t.contains("message") ? ": " + t["message"].get<std::string>() : std::string());
  }
  if (unfinished == 0) return std::nullopt;
  RunWarning w{std::to_string(unfinished) + " of " + std::to_string(trials.size()) + " trials did not end ok (" + first + ")",
               {}};
  // With no trial left, every expectation fails for this reason.
  if (unfinished == static_cast<int>(trials.size()))
    for (const auto& m : e.metrics) w.metrics.push_back(m.name);
  return w;
}

}  // namespace

json summarise(const Scenario& s, const Experiment& e, const Params& params, std::uint64_t seed,
               const std::vector<json>& trials, double wall_seconds) {
  std::map<std::string, std::vector<double>> values;
  int ok = 0, sim_errors = 0, errors = 0, errored = 0;
  double sim_seconds = 0;
  json images = json::array();
  for (const auto& t : trials) {
    const std::string status = t.value("status", "");
    sim_seconds += t.value("sim_seconds", 0.0);
    if (t.contains("images"))
      for (const auto& img : t["images"]) images.push_back(img);
    if (status == to_string(TrialStatus::sim_error)) ++sim_errors;
    if (trial_errored(status)) ++errored;
    if (status != to_string(TrialStatus::ok)) {
      if (status != to_string(TrialStatus::sim_error)) ++errors;
      continue;
    }
    ++ok;
    for (const auto& [name, v] : t["metrics"].items())
      if (v.is_number()) values[name].push_back(v.get<double>());
  }
  for (const auto& m : e.metrics) values.try_emplace(m.name);
  json metrics = json::object();
  for (const auto& [name, v] : values) metrics[name] = metric_stats(v);

  RunDiagnosis diagnosis = e.diagnose ? e.diagnose(trials) : RunDiagnosis{};
  if (auto w = unfinished_trials_warning(e, trials)) diagnosis.warnings.insert(diagnosis.warnings.begin(), std::move(*w));
  json warnings = json::array();
  for (const auto& w : diagnosis.warnings) warnings.push_back(w.text);
  // The scenario file's own warnings (e.g. objects overlapping at their start
  // poses), printed when it was loaded, kept here for the report.
  json input_warnings = json::array();
  for (const auto& w : s.warnings) input_warnings.push_back(w.text());

  json expect = json::array();
  bool all_pass = true;
  for (const auto& x : s.expect) {
    json row{{"metric", x.metric}, {"stat", x.stat}};
    if (x.min) row["min"] = *x.min;
    if (x.max) row["max"] = *x.max;
    const json& stats = metrics[x.metric];
    bool pass = false;
    if (stats.contains(x.stat) && stats[x.stat].is_number()) {
      const double value = stats[x.stat].get<double>();
      row["value"] = value;
      pass = std::isfinite(value) && (!x.min || value >= *x.min) && (!x.max || value <= *x.max);
    } else {
      row["value"] = nullptr;
    }
    row["pass"] = pass;
    // A failed expectation names the cause when a warning explains its metric.
    std::string cause;
    for (const auto& w : diagnosis.warnings)
      if (!pass && std::find(w.metrics.begin(), w.metrics.end(), x.metric) != w.metrics.end())
        cause += (cause.empty() ? "" : "; ") + w.text;
    if (!cause.empty()) row["cause"] = cause;
    all_pass = all_pass && pass;
    expect.push_back(row);
  }
  char mujoco_version[16];
  std::snprintf(mujoco_version, sizeof mujoco_version, "%s", mj_versionString());
  json summary{{"scenario", s.name},
              {"scenario_file", s.file.string()},
              {"experiment", e.name},
              {"description", s.description},
              {"seed", seed},
              {"trials", trials.size()},
              {"trials_ok", ok},
              {"trials_sim_error", sim_errors},
              {"trials_error", errors},
              {"params", (e.typed_params ? e.typed_params(params) : params).to_json()},
              {"camera", camera_json(effective_camera(s, e))},
              {"metrics", metrics},
              {"expect", expect},
              {"all_expectations_pass", all_pass},
              {"trials_errored", errored},
              {"totals", diagnosis.totals},
              {"warnings", warnings},
              {"input_warnings", input_warnings},
              {"images", images},
              {"timing",
               {{"wall_seconds", wall_seconds},
                {"sim_seconds", sim_seconds},
                {"realtime_factor", wall_seconds > 0 ? sim_seconds / wall_seconds : 0.0}}},
              {"versions", {{"oacbench", OACBENCH_VERSION}, {"mujoco", mujoco_version}}}};
  if (s.strategy) summary["strategy"] = e.describe_strategy ? e.describe_strategy(s) : json{{"name", s.strategy->name}};
  return summary;
}

int run_exit_code(const nlohmann::json& summary) {
  const bool pass = summary.value("all_expectations_pass", false);
  return pass && summary.value("trials_errored", 0) == 0 ? 0 : 1;
}

}  // namespace oac::harness
