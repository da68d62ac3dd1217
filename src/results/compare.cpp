#include "results/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "results/stats.hpp"

namespace oac::results {

using nlohmann::json;

const std::vector<StrategyName>& known_strategies() {
  static const std::vector<StrategyName> names{
      {"reflex", "grasp_reflex"}, {"random", "random_grasp"}, {"circle_brim", "circle_grasp"}};
  return names;
}

std::string strategy_experiment(const std::string& name) {
  for (const auto& s : known_strategies())
    if (s.name == name || s.experiment == name) return s.experiment;
  return "";
}

harness::Scenario strategy_variant(const harness::Scenario& s, const harness::Experiment& e,
                                   std::vector<std::string>& dropped) {
  harness::Scenario v = s;
  v.experiment = e.name;
  auto declared = [&](const std::string& name) {
    for (const auto& d : e.params)
      if (d.name == name) return true;
    return false;
  };
  auto filter = [&](std::map<std::string, harness::ParamValue>& params) {
    for (auto it = params.begin(); it != params.end();) {
      if (declared(it->first)) {
        ++it;
      } else {
        if (std::find(dropped.begin(), dropped.end(), it->first) == dropped.end()) dropped.push_back(it->first);
        it = params.erase(it);
      }
    }
  };
  filter(v.params);
  filter(v.quick_params);
  v.expect.clear();
  v.quick_expect.reset();
  return v;
}

TrialSuccess trial_success_from(const std::string& name) {
  if (name == "any") return TrialSuccess::any;
  if (name == "first") return TrialSuccess::first;
  throw std::invalid_argument("unknown trial success rule '" + name + "' (any | first)");
}

namespace {

const json& attempts_of(const json& record) {
  static const json none = json::array();
  if (record.contains("details") && record["details"].is_object() && record["details"].contains("attempts") &&
      record["details"]["attempts"].is_array())
    return record["details"]["attempts"];
  return none;
}

double metric_or(const json& record, const char* name, double fallback) {
  if (record.contains("metrics") && record["metrics"].contains(name) && record["metrics"][name].is_number())
    return record["metrics"][name].get<double>();
  return fallback;
}

// 1-based index of the first successful attempt, 0 when none succeeded.
int first_success(const json& record) {
  const json& attempts = attempts_of(record);
  for (std::size_t k = 0; k < attempts.size(); ++k)
    if (attempts[k].value("outcome", "") == "success") return static_cast<int>(k) + 1;
  return 0;
}

json interval_json(Interval i) { return json::array({i.low, i.high}); }

// Statistics of one strategy over a list of trial records (one scene or all).
json strategy_stats(const std::vector<const json*>& records, TrialSuccess rule) {
  long long trials = 0, ok = 0, trial_successes = 0, attempts = 0, successes = 0;
  double sim_seconds = 0, wall_seconds = 0;
  std::vector<double> hypotheses, to_first;
  std::map<std::string, long long> outcomes;
  for (const json* r : records) {
    ++trials;
    if (r->value("status", "") == "ok") ++ok;
    if (trial_succeeded(*r, rule)) ++trial_successes;
    attempts += static_cast<long long>(metric_or(*r, "attempts", 0));
    successes += static_cast<long long>(metric_or(*r, "successful", 0));
    for (const auto& a : attempts_of(*r)) {
      ++outcomes[a.value("outcome", "unknown")];
      sim_seconds += a.value("sim_seconds", 0.0);
    }
    wall_seconds += r->value("wall_seconds", 0.0);
    const double h = metric_or(*r, "hypotheses_generated", std::nan(""));
    if (std::isfinite(h)) hypotheses.push_back(h);
    if (const int k = first_success(*r)) to_first.push_back(k);
  }
  const SampleStats h = sample_stats(hypotheses), f = sample_stats(to_first);
  json j{{"trials", trials},
         {"trials_ok", ok},
         {"trial_successes", trial_successes},
         {"trial_success_rate", trials ? static_cast<double>(trial_successes) / trials : 0.0},
         {"trial_success_ci95", interval_json(wilson_interval(trial_successes, trials))},
         {"attempts", attempts},
         {"successful", successes},
         {"attempt_success_rate", attempts ? static_cast<double>(successes) / attempts : 0.0},
         {"attempt_success_ci95", interval_json(wilson_interval(successes, attempts))},
         {"trials_with_a_success", f.n},
         {"attempts_to_first_success", f.n ? json(f.mean) : json(nullptr)},
         {"attempts_to_first_success_std", f.n ? json(f.std) : json(nullptr)},
         {"outcomes", outcomes},
         {"hypotheses_generated_mean", h.n ? json(h.mean) : json(nullptr)},
         {"hypotheses_generated_std", h.n ? json(h.std) : json(nullptr)},
         {"sim_seconds_per_attempt", attempts ? json(sim_seconds / static_cast<double>(attempts)) : json(nullptr)},
         {"wall_seconds_per_attempt", attempts ? json(wall_seconds / static_cast<double>(attempts)) : json(nullptr)}};
  return j;
}

// The exact McNemar test on trials paired by key (trial index, or scene and index).
json paired_test(const std::string& a, const std::string& b, const std::map<std::string, bool>& success_a,
                 const std::map<std::string, bool>& success_b) {
  long long both = 0, a_only = 0, b_only = 0, neither = 0;
  for (const auto& [key, sa] : success_a) {
    const auto it = success_b.find(key);
    if (it == success_b.end()) continue;
    const bool sb = it->second;
    if (sa && sb) ++both;
    else if (sa) ++a_only;
    else if (sb) ++b_only;
    else ++neither;
  }
  const double p = mcnemar_exact_p(a_only, b_only);
  std::string verdict = "no difference shown (p >= 0.05)";
  if (p < 0.05) verdict = (a_only > b_only ? a : b) + " succeeds more often (p < 0.05)";
  return json{{"a", a}, {"b", b}, {"pairs", both + a_only + b_only + neither}, {"both", both}, {"a_only", a_only},
              {"b_only", b_only}, {"neither", neither}, {"p_value", p}, {"verdict", verdict}};
}

}  // namespace

bool trial_succeeded(const json& record, TrialSuccess rule) {
  if (record.value("status", "") != "ok") return false;
  if (rule == TrialSuccess::first) return first_success(record) == 1;
  return metric_or(record, "successful", 0) > 0;
}

json compare_statistics(const std::vector<std::string>& strategies, const std::vector<SceneRecords>& scenes,
                        TrialSuccess rule) {
  json out{{"strategies", strategies},
           {"paired_success", rule == TrialSuccess::any ? "any" : "first"},
           {"scenes", json::array()}};
  std::vector<std::vector<const json*>> pooled(strategies.size());
  std::vector<std::map<std::string, bool>> pooled_success(strategies.size());
  for (const auto& scene : scenes) {
    json js{{"scene", scene.scene}, {"file", scene.file}, {"strategies", json::object()}, {"pairs", json::array()}};
    std::vector<std::map<std::string, bool>> success(strategies.size());
    for (std::size_t k = 0; k < strategies.size(); ++k) {
      std::vector<const json*> records;
      for (const auto& r : scene.by_strategy[k]) {
        records.push_back(&r);
        pooled[k].push_back(&r);
        const std::string index = std::to_string(r.value("trial", -1));
        const bool ok = trial_succeeded(r, rule);
        success[k][index] = ok;
        pooled_success[k][scene.scene + "#" + index] = ok;
      }
      js["strategies"][strategies[k]] = strategy_stats(records, rule);
    }
    for (std::size_t a = 0; a < strategies.size(); ++a)
      for (std::size_t b = a + 1; b < strategies.size(); ++b)
        js["pairs"].push_back(paired_test(strategies[a], strategies[b], success[a], success[b]));
    out["scenes"].push_back(js);
  }
  json overall{{"strategies", json::object()}, {"pairs", json::array()}};
  for (std::size_t k = 0; k < strategies.size(); ++k) overall["strategies"][strategies[k]] = strategy_stats(pooled[k], rule);
  for (std::size_t a = 0; a < strategies.size(); ++a)
    for (std::size_t b = a + 1; b < strategies.size(); ++b)
      overall["pairs"].push_back(paired_test(strategies[a], strategies[b], pooled_success[a], pooled_success[b]));
  out["overall"] = overall;
  return out;
}

namespace {

std::string fmt(const json& v, const char* f = "%.2f") {
  if (!v.is_number()) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, f, v.get<double>());
  return buf;
}

void strategy_rows(std::string& out, int width, const std::string& scene, const json& strategies) {
  char line[512];
  for (const auto& [name, s] : strategies.items()) {
    const json& o = s["outcomes"];
    auto count = [&](const char* k) { return o.contains(k) ? o[k].get<long long>() : 0LL; };
    std::snprintf(line, sizeof line,
                  "%-*s %-12s %4lld  %3lld %4.2f [%4.2f,%4.2f]  %5lld %4.2f [%4.2f,%4.2f]  %6s  %4lld/%4lld/%4lld/%4lld  %8s  %7s %7s\n",
                  width, scene.c_str(), name.c_str(), s["trials"].get<long long>(), s["trial_successes"].get<long long>(),
                  s["trial_success_rate"].get<double>(), s["trial_success_ci95"][0].get<double>(),
                  s["trial_success_ci95"][1].get<double>(), s["attempts"].get<long long>(),
                  s["attempt_success_rate"].get<double>(), s["attempt_success_ci95"][0].get<double>(),
                  s["attempt_success_ci95"][1].get<double>(), fmt(s["attempts_to_first_success"], "%.1f").c_str(),
                  count("success"), count("unsuccessful"), count("unstable"), count("collision"),
                  fmt(s["hypotheses_generated_mean"], "%.0f").c_str(), fmt(s["sim_seconds_per_attempt"], "%.1f").c_str(),
                  fmt(s["wall_seconds_per_attempt"], "%.2f").c_str());
    out += line;
  }
}

void pair_rows(std::string& out, int width, const std::string& scene, const json& pairs) {
  char line[512];
  for (const auto& p : pairs) {
    std::snprintf(line, sizeof line, "%-*s %-26s %5lld %6lld %6lld %7lld  %7.4f  %s\n", width, scene.c_str(),
                  (p["a"].get<std::string>() + " vs " + p["b"].get<std::string>()).c_str(), p["both"].get<long long>(),
                  p["a_only"].get<long long>(), p["b_only"].get<long long>(), p["neither"].get<long long>(),
                  p["p_value"].get<double>(), p["verdict"].get<std::string>().c_str());
    out += line;
  }
}

}  // namespace

std::string format_compare_table(const json& compare) {
  std::string out;
  char line[512];
  int width = 12;
  for (const auto& scene : compare["scenes"]) width = std::max(width, static_cast<int>(scene["scene"].get<std::string>().size()));
  std::snprintf(line, sizeof line, "%-*s %-12s %4s  %-21s  %-23s  %6s  %-19s  %8s  %7s %7s\n", width, "scene", "strategy",
                "n", "trial success (95% CI)", "attempt success (95% CI)", "first@", "succ/unsu/unst/coll", "hyp.gen",
                "sim s/a", "wall s/a");
  out += line;
  for (const auto& scene : compare["scenes"])
    strategy_rows(out, width, scene["scene"].get<std::string>(), scene["strategies"]);
  if (compare["scenes"].size() > 1) strategy_rows(out, width, "(all scenes)", compare["overall"]["strategies"]);
  std::snprintf(line, sizeof line, "\npaired per-trial success (%s), exact McNemar:\n%-*s %-26s %5s %6s %6s %7s  %7s  %s\n",
                compare["paired_success"].get<std::string>() == "any" ? "a trial succeeds when it grasped an object"
                                                                      : "a trial succeeds when its first attempt did",
                width, "scene", "pair", "both", "a only", "b only", "neither", "p", "verdict");
  out += line;
  for (const auto& scene : compare["scenes"]) pair_rows(out, width, scene["scene"].get<std::string>(), scene["pairs"]);
  if (compare["scenes"].size() > 1) pair_rows(out, width, "(all scenes)", compare["overall"]["pairs"]);
  return out;
}

}  // namespace oac::results
