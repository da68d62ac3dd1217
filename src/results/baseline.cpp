#include "results/baseline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>
#include <set>

#include "core/paths.hpp"
#include "harness/scenario.hpp"
#include "results/database.hpp"

namespace oac::results {

namespace fs = std::filesystem;
using harness::InputError;
using nlohmann::json;

json read_json_file(const fs::path& file) {
  std::string text;
  try {
    text = read_text_file(file);
  } catch (const std::exception& e) {
    throw InputError(file.string(), 0, "file", e.what());
  }
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann says "[json.exception.parse_error.101] parse error at line 3,
    // column 5: syntax error ..."; the line goes where every FILE:LINE goes.
    static const std::regex message(R"(^\[json\.exception\.[a-z_]+\.[0-9]+\] (parse error at line ([0-9]+), (column [0-9]+): )?(.*)$)");
    std::smatch m;
    const std::string what = e.what();
    if (!std::regex_match(what, m, message)) throw InputError(file.string(), 0, "JSON syntax", what);
    const int line = m[2].matched ? std::stoi(m[2].str()) : 0;
    throw InputError(file.string(), line, "JSON syntax", m[3].matched ? m[3].str() + ": " + m[4].str() : m[4].str());
  }
}

std::vector<std::pair<std::string, fs::path>> find_run_folders(const fs::path& dir) {
  std::vector<std::pair<std::string, fs::path>> out;
  if (fs::exists(dir / "summary.json")) {
    const json s = read_json_file(dir / "summary.json");
    out.emplace_back(s.is_object() ? s.value("scenario", dir.filename().string()) : dir.filename().string(), dir);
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

// The trial counts of a summary.json the baseline holds as rates of its trials:
// a run with more or fewer trials than the baseline's still compares.
constexpr std::pair<const char*, const char*> kTrialRates[] = {{"trials_ok", "trials_ok_rate"},
                                                               {"trials_sim_error", "trials_sim_error_rate"}};

// A rate of `trials` trials, as a deterministic metric (std 0); no value without trials.
json rate_stats(double count, double trials) {
  return json{{"mean", trials > 0 ? json(count / trials) : json(nullptr)}, {"std", 0.0}, {"n", static_cast<long long>(trials)}};
}

// The metric statistics of one summary.json (`file`), as the baseline stores them.
json baseline_metrics(const json& summary, const fs::path& file) {
  if (!summary.is_object()) throw InputError(file.string(), 0, "summary", "not a JSON object: not an oacbench summary.json");
  if (!summary.contains("metrics") || !summary["metrics"].is_object())
    throw InputError(file.string(), 0, "metrics", "missing or not an object: not an oacbench summary.json");
  json metrics = json::object();
  for (const auto& [name, stats] : summary["metrics"].items()) {
    if (is_timing_metric(name)) continue;
    if (!stats.is_object()) throw InputError(file.string(), 0, "metrics." + name, "not an object of mean, std and n");
    metrics[name] = json{{"mean", stats.value("mean", json(nullptr))}, {"std", stats.value("std", json(nullptr))},
                         {"n", stats.value("n", json(0))}};
  }
  const json trials = summary.value("trials", json(nullptr));
  for (const auto& [count, rate] : kTrialRates) {
    if (!summary.contains(count)) continue;
    if (!summary[count].is_number() || !trials.is_number())
      throw InputError(file.string(), 0, summary[count].is_number() ? "trials" : count, "not a number");
    metrics[rate] = rate_stats(summary[count].get<double>(), trials.get<double>());
  }
  return metrics;
}

double number_or(const json& v, double fallback) { return v.is_number() ? v.get<double>() : fallback; }

// Format 1 stored trials_ok and trials_sim_error as counts (mean = the count, n 1);
// as rates of the scenario's trials they compare with format 2.
void upgrade_format_1(json& scenario, const std::string& where, const fs::path& file) {
  json& metrics = scenario["metrics"];
  for (const auto& [count, rate] : kTrialRates) {
    if (!metrics.contains(count)) continue;
    const json& trials = scenario.value("trials", json(nullptr));
    if (!trials.is_number()) throw InputError(file.string(), 0, where + ".trials", "not a number (format 1 needs it for the trial rates)");
    const json& c = metrics[count]["mean"];
    metrics[rate] = c.is_number() ? rate_stats(c.get<double>(), trials.get<double>()) : rate_stats(0, 0);
    metrics.erase(count);
  }
}

}  // namespace

json make_baseline(const fs::path& dir) {
  json scenarios = json::object();
  for (const auto& [key, folder] : find_run_folders(dir)) {
    const fs::path file = folder / "summary.json";
    const json s = read_json_file(file);
    const json metrics = baseline_metrics(s, file);
    scenarios[key] = json{{"experiment", s.value("experiment", "")}, {"trials", s.value("trials", 0)},
                          {"seed", s.value("seed", std::uint64_t{0})}, {"metrics", metrics}};
  }
  const Provenance made_at = current_provenance();
  return json{{"format", 2},
              {"rule", "fail when |mean - base_mean| > max(z * sqrt(base_std^2/base_n + std^2/n), "
                       "relative_floor * max(1, |base_mean|)), z = 3.29, relative_floor = 1e-6"},
              {"made_at", {{"git_revision", made_at.git_revision.empty() ? json(nullptr) : json(made_at.git_revision)},
                           {"git_dirty", made_at.git_dirty}}},
              {"versions", {{"oacbench", OACBENCH_VERSION}}},
              {"scenarios", scenarios}};
}

json load_baseline(const fs::path& file) {
  json b = read_json_file(file);
  const std::string name = file.string();
  auto fail = [&](const std::string& field, const std::string& reason) { throw InputError(name, 0, field, reason); };
  if (!b.is_object()) fail("baseline", "not a JSON object: not a baseline file (oacbench baseline save)");
  if (!b.contains("format") || !b["format"].is_number_integer())
    fail("format", "missing or not an integer: not a baseline file (oacbench baseline save)");
  const int format = b["format"].get<int>();
  if (format != 1 && format != 2) fail("format", std::to_string(format) + " is not a format this oacbench reads (1 or 2)");
  if (!b.contains("scenarios") || !b["scenarios"].is_object()) fail("scenarios", "missing or not an object");
  for (auto& [key, scenario] : b["scenarios"].items()) {
    const std::string where = "scenarios." + key;
    if (!scenario.is_object() || !scenario.contains("metrics") || !scenario["metrics"].is_object())
      fail(where + ".metrics", "missing or not an object");
    for (const auto& [metric, stats] : scenario["metrics"].items()) {
      const std::string at = where + ".metrics." + metric;
      if (!stats.is_object()) fail(at, "not an object of mean, std and n");
      if (!stats.contains("mean") || !(stats["mean"].is_number() || stats["mean"].is_null()))
        fail(at + ".mean", "missing, or neither a number nor null");
      if (stats.contains("std") && !(stats["std"].is_number() || stats["std"].is_null())) fail(at + ".std", "neither a number nor null");
      if (stats["mean"].is_number() && (!stats.contains("n") || !stats["n"].is_number()))
        fail(at + ".n", "missing or not a number");
    }
    if (format == 1) upgrade_format_1(scenario, where, file);
  }
  if (b.contains("made_at") && !b["made_at"].is_object()) fail("made_at", "not an object");
  b["format"] = 2;
  return b;
}

int CheckReport::compared() const {
  return static_cast<int>(std::count_if(metrics.begin(), metrics.end(), [](const MetricCheck& m) { return m.status != "new"; }));
}

int CheckReport::failures() const {
  return static_cast<int>(std::count_if(metrics.begin(), metrics.end(), [](const MetricCheck& m) {
    return m.status == "moved" || m.status == "missing";
  }));
}

bool CheckReport::passed() const {
  return failures() == 0 && (missing_scenarios.empty() || rule.allow_missing_scenarios) &&
         (compared() > 0 || rule.allow_nothing_compared);
}

CheckReport check_against(const fs::path& dir, const json& baseline, const CheckRule& rule) {
  CheckReport report;
  report.rule = rule;
  if (baseline.contains("made_at") && baseline["made_at"].is_object()) {
    const json& made_at = baseline["made_at"];
    if (made_at.contains("git_revision") && made_at["git_revision"].is_string())
      report.baseline_revision = made_at["git_revision"].get<std::string>();
    report.baseline_dirty = made_at.value("git_dirty", false);
  }
  const json& base_scenarios = baseline.at("scenarios");
  std::set<std::string> seen;
  for (const auto& [key, folder] : find_run_folders(dir)) {
    seen.insert(key);
    if (!base_scenarios.contains(key)) {
      report.new_scenarios.push_back(key);
      continue;
    }
    const fs::path file = folder / "summary.json";
    const json now = baseline_metrics(read_json_file(file), file);
    const json& base = base_scenarios[key]["metrics"];
    for (const auto& [name, b] : base.items()) {
      MetricCheck c;
      c.scenario = key;
      c.metric = name;
      if (!b["mean"].is_number()) continue;  // the baseline has no value to hold on to
      c.base_mean = b["mean"].get<double>();
      c.base_std = number_or(b.value("std", json(nullptr)), 0.0);
      c.base_n = b["n"].get<long long>();
      if (!now.contains(name) || !now[name]["mean"].is_number()) {
        c.status = "missing";
        report.metrics.push_back(c);
        continue;
      }
      const json& m = now[name];
      c.mean = m["mean"].get<double>();
      c.std = number_or(m["std"], 0.0);
      c.n = m["n"].is_number() ? m["n"].get<long long>() : 0;
      const double se = std::sqrt(c.base_std * c.base_std / static_cast<double>(std::max(1LL, c.base_n)) +
                                  c.std * c.std / static_cast<double>(std::max(1LL, c.n)));
      c.tolerance = std::max(rule.z * se, rule.relative_floor * std::max(1.0, std::abs(c.base_mean)));
      c.status = std::abs(c.mean - c.base_mean) <= c.tolerance ? "ok" : "moved";
      report.metrics.push_back(c);
    }
    for (const auto& [name, m] : now.items()) {
      // A declared metric this run did not measure (n 0, mean null) is
      // nothing new: there is no value for a later check to hold on to.
      if (base.contains(name) || !m["mean"].is_number()) continue;
      MetricCheck c;
      c.scenario = key;
      c.metric = name;
      c.status = "new";
      c.mean = m["mean"].get<double>();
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
    } else if (c.status == "missing") {
      std::snprintf(line, sizeof line, "FAIL %s %s: was %.6g (n %lld), now missing (no value)\n", c.scenario.c_str(),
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
  for (const auto& s : report.missing_scenarios)
    out += report.rule.allow_missing_scenarios
               ? "missing scenario " + s + " (in the baseline, not in these results; allowed by --allow-missing)\n"
               : "FAIL missing scenario " + s + " (in the baseline, not in these results; --allow-missing allows it)\n";
  if (report.compared() == 0)
    out += std::string(report.rule.allow_nothing_compared ? "nothing compared" : "FAIL nothing compared") +
           ": no metric of the baseline is in these results (" + std::to_string(report.missing_scenarios.size()) +
           " of its scenarios missing, " + std::to_string(report.new_scenarios.size()) + " scenarios not in it)" +
           (report.rule.allow_nothing_compared ? "; allowed by --allow-nothing-compared\n" : "; --allow-nothing-compared allows it\n");
  if (!report.baseline_revision.empty())
    out += "baseline made at git " + report.baseline_revision.substr(0, 12) +
           (report.baseline_dirty ? " with uncommitted changes" : "") + "\n";
  std::snprintf(line, sizeof line,
                "check: %s: %d metrics compared, %d within their noise, %d failed, %d new, %zu new scenarios, %zu missing scenarios\n",
                report.passed() ? "passed" : "FAILED", report.compared(), ok, report.failures(), fresh,
                report.new_scenarios.size(), report.missing_scenarios.size());
  out += line;
  return out;
}

}  // namespace oac::results
