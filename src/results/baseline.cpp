#include "results/baseline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/paths.hpp"

namespace oac::results {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::pair<std::string, fs::path>> find_run_folders(const fs::path& dir) {
  std::vector<std::pair<std::string, fs::path>> out;
  if (fs::exists(dir / "summary.json")) {
    const json s = json::parse(read_text_file(dir / "summary.json"));
    out.emplace_back(s.value("scenario", dir.filename().string()), dir);
    return out;
  }
  if (!fs::exists(dir)) return out;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().filename() != "summary.json") continue;
    std::string key = fs::relative(entry.path().parent_path(), dir).string();
    std::replace(key.begin(), key.end(), '/', '-');
    out.emplace_back(key, entry.path().parent_path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool is_timing_metric(const std::string& name) {
  auto ends_with = [&](const std::string& suffix) {
    return name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return name.rfind("wall_", 0) == 0 || ends_with("_ms") || name.find("_wall") != std::string::npos;
}

namespace {

// The metric statistics of one summary.json, as the baseline stores them.
json baseline_metrics(const json& summary) {
  json metrics = json::object();
  for (const auto& [name, stats] : summary["metrics"].items()) {
    if (is_timing_metric(name)) continue;
    json m{{"mean", stats["mean"]}, {"std", stats["std"]}, {"n", stats["n"]}};
    metrics[name] = m;
  }
  for (const char* count : {"trials_ok", "trials_sim_error"})
    if (summary.contains(count)) metrics[count] = json{{"mean", summary[count]}, {"std", 0.0}, {"n", 1}};
  return metrics;
}

double number_or(const json& v, double fallback) { return v.is_number() ? v.get<double>() : fallback; }

}  // namespace

json make_baseline(const fs::path& dir) {
  json scenarios = json::object();
  for (const auto& [key, folder] : find_run_folders(dir)) {
    const json s = json::parse(read_text_file(folder / "summary.json"));
    scenarios[key] = json{{"experiment", s.value("experiment", "")}, {"trials", s.value("trials", 0)},
                          {"seed", s.value("seed", std::uint64_t{0})}, {"metrics", baseline_metrics(s)}};
  }
  return json{{"format", 1},
              {"rule", "fail when |mean - base_mean| > max(z * sqrt(base_std^2/base_n + std^2/n), "
                       "relative_floor * max(1, |base_mean|)), z = 3.29, relative_floor = 1e-6"},
              {"versions", {{"oacbench", OACBENCH_VERSION}}},
              {"scenarios", scenarios}};
}

int CheckReport::failures() const {
  return static_cast<int>(std::count_if(metrics.begin(), metrics.end(), [](const MetricCheck& m) {
    return m.status == "moved" || m.status == "vanished";
  }));
}

CheckReport check_against(const fs::path& dir, const json& baseline, const CheckRule& rule) {
  CheckReport report;
  const json& base_scenarios = baseline.at("scenarios");
  std::set<std::string> seen;
  for (const auto& [key, folder] : find_run_folders(dir)) {
    seen.insert(key);
    if (!base_scenarios.contains(key)) {
      report.new_scenarios.push_back(key);
      continue;
    }
    const json now = baseline_metrics(json::parse(read_text_file(folder / "summary.json")));
    const json& base = base_scenarios[key]["metrics"];
    for (const auto& [name, b] : base.items()) {
      MetricCheck c;
      c.scenario = key;
      c.metric = name;
      if (!b["mean"].is_number()) continue;  // the baseline has no value to hold on to
      c.base_mean = b["mean"].get<double>();
      c.base_std = number_or(b["std"], 0.0);
      c.base_n = b["n"].get<long long>();
      if (!now.contains(name) || !now[name]["mean"].is_number()) {
        c.status = "vanished";
        report.metrics.push_back(c);
        continue;
      }
      const json& m = now[name];
      c.mean = m["mean"].get<double>();
      c.std = number_or(m["std"], 0.0);
      c.n = m["n"].get<long long>();
      const double se = std::sqrt(c.base_std * c.base_std / static_cast<double>(std::max(1LL, c.base_n)) +
                                  c.std * c.std / static_cast<double>(std::max(1LL, c.n)));
      c.tolerance = std::max(rule.z * se, rule.relative_floor * std::max(1.0, std::abs(c.base_mean)));
      c.status = std::abs(c.mean - c.base_mean) <= c.tolerance ? "ok" : "moved";
      report.metrics.push_back(c);
    }
    for (const auto& [name, m] : now.items()) {
      if (base.contains(name)) continue;
      MetricCheck c;
      c.scenario = key;
      c.metric = name;
      c.status = "new";
      c.mean = number_or(m["mean"], std::nan(""));
      c.n = m["n"].is_number() ? m["n"].get<long long>() : 0;
      report.metrics.push_back(c);
    }
  }
  for (const auto& [key, _] : base_scenarios.items())
    if (!seen.count(key)) report.missing_scenarios.push_back(key);
  return report;
}

std::string format_check_report(const CheckReport& report) {
  std::string out;
  char line[512];
  int ok = 0, fresh = 0;
  for (const auto& c : report.metrics) {
    if (c.status == "ok") ++ok;
    if (c.status == "new") ++fresh;
    if (c.status == "moved") {
      std::snprintf(line, sizeof line, "FAIL %s %s: %.6g -> %.6g (%s by %.3g; allowed %.3g: base std %.3g n %lld, now std %.3g n %lld)\n",
                    c.scenario.c_str(), c.metric.c_str(), c.base_mean, c.mean, c.mean > c.base_mean ? "up" : "down",
                    std::abs(c.mean - c.base_mean), c.tolerance, c.base_std, c.base_n, c.std, c.n);
      out += line;
    } else if (c.status == "vanished") {
      std::snprintf(line, sizeof line, "FAIL %s %s: was %.6g (n %lld), now has no value\n", c.scenario.c_str(),
                    c.metric.c_str(), c.base_mean, c.base_n);
      out += line;
    }
  }
  for (const auto& c : report.metrics)
    if (c.status == "new") {
      std::snprintf(line, sizeof line, "new  %s %s = %.6g (not in the baseline)\n", c.scenario.c_str(), c.metric.c_str(), c.mean);
      out += line;
    }
  for (const auto& s : report.new_scenarios) out += "new  scenario " + s + " (not in the baseline)\n";
  for (const auto& s : report.missing_scenarios) out += "gone scenario " + s + " (in the baseline, not in these results)\n";
  std::snprintf(line, sizeof line, "check: %zu metrics compared, %d within their noise, %d failed, %d new, %zu new scenarios, %zu missing\n",
                report.metrics.size() - static_cast<std::size_t>(fresh), ok, report.failures(), fresh,
                report.new_scenarios.size(), report.missing_scenarios.size());
  out += line;
  return out;
}

}  // namespace oac::results
