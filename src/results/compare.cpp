#include "results/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <set>

#include "results/stats.hpp"

namespace oac::results {

using nlohmann::json;

namespace {

bool declares(const std::vector<harness::ParamDecl>& decls, const std::string& name) {
  return std::any_of(decls.begin(), decls.end(), [&](const harness::ParamDecl& d) { return d.name == name; });
}

void add_once(std::vector<std::string>& names, const std::string& name) {
  if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
}

}  // namespace

StrategyVariant strategy_variant(const harness::Scenario& s, const harness::Experiment& grasp,
                                 const harness::StrategySpec& strategy,
                                 const std::vector<harness::ParamDecl>& strategy_params,
                                 std::vector<harness::InputError>& errors) {
  StrategyVariant out;
  harness::Scenario& v = out.scenario;
  v = s;
  v.experiment = grasp.name;
  v.strategy = strategy;
  v.expect.clear();
  v.quick_expect.reset();

  // The file's values the strategy declares and its block does not set, with
  // where they were written, checked below before they are passed on.
  std::map<std::string, harness::ParamValue> to_strategy;
  std::map<std::string, int> to_strategy_lines;
  std::map<std::string, std::string> to_strategy_fields;
  auto sort_out = [&](std::map<std::string, harness::ParamValue>& params, const std::map<std::string, int>& lines,
                      const std::string& section, bool into_strategy) {
    for (auto it = params.begin(); it != params.end();) {
      const std::string& name = it->first;
      if (section != "strategy." && declares(grasp.params, name)) {
        ++it;
        continue;
      }
      if (declares(strategy_params, name)) {
        if (strategy.params.count(name)) {
          if (into_strategy) add_once(out.overridden, name);
        } else if (into_strategy) {
          to_strategy[name] = it->second;
          const auto line = lines.find(name);
          to_strategy_lines[name] = line == lines.end() ? 0 : line->second;
          to_strategy_fields[name] = section + name;
          add_once(out.to_strategy, name);
        }
      } else {
        add_once(out.dropped, section == "strategy." ? section + name : name);
      }
      it = params.erase(it);
    }
  };
  // The scenario's own `strategy:` first, so that its params: and, under
  // --quick, the quick_params merged into them win (they are the file's
  // values for the run; quick_params stay apart only for their error names).
  if (s.strategy) {
    std::map<std::string, harness::ParamValue> own = s.strategy->params;
    sort_out(own, s.strategy->param_lines, "strategy.", true);
  }
  auto field_section = [&](const std::string& name) {
    return s.is_quick_variant && s.quick_params.count(name) ? std::string("quick_params.") : std::string("params.");
  };
  for (auto it = v.params.begin(); it != v.params.end();) {
    // One at a time, so that the section of each error names where the value came from.
    std::map<std::string, harness::ParamValue> one{*it};
    const std::map<std::string, int>& lines =
        s.is_quick_variant && s.quick_params.count(it->first) ? s.quick_param_lines : s.param_lines;
    sort_out(one, lines, field_section(it->first), true);
    it = one.empty() ? v.params.erase(it) : std::next(it);
  }
  // quick_params are already in params when this is the quick variant; else they do not run.
  sort_out(v.quick_params, s.quick_param_lines, "quick_params.", false);

  // The values given to the strategy, checked as the strategy's (ranges, kinds)
  // where the scenario wrote them.
  std::vector<harness::InputError> problems;
  harness::validate_param_values(
      to_strategy, [&](const std::string& n) { return to_strategy_lines[n]; },
      [&](const std::string& n) { return to_strategy_fields[n]; }, "strategy '" + strategy.name + "'", strategy_params,
      nullptr, s.file.string(), problems);
  for (const auto& [name, value] : to_strategy) {
    const std::string field = to_strategy_fields[name];
    const bool at_fault = std::any_of(problems.begin(), problems.end(),
                                      [&](const harness::InputError& e) { return e.field == field; });
    if (at_fault) continue;
    v.strategy->params[name] = value;
    v.strategy->param_lines[name] = to_strategy_lines[name];
  }
  errors.insert(errors.end(), problems.begin(), problems.end());
  return out;
}

TrialSuccess trial_success_from(const std::string& name) {
  if (name == "any") return TrialSuccess::any;
  if (name == "first") return TrialSuccess::first;
  throw std::invalid_argument("unknown trial success rule '" + name + "' (any | first)");
}

namespace {

// A record's details[key] when it is of the given kind, else an empty one of
// that kind (records of experiments that do not write it).
const json& detail_of(const json& record, const char* key, json::value_t kind) {
  static const json no_array = json::array(), no_object = json::object();
  if (record.contains("details") && record["details"].is_object() && record["details"].contains(key) &&
      record["details"][key].type() == kind)
    return record["details"][key];
  return kind == json::value_t::array ? no_array : no_object;
}

const json& attempts_of(const json& record) { return detail_of(record, "attempts", json::value_t::array); }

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

const json& strategy_of(const json& record) { return detail_of(record, "strategy", json::value_t::object); }

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Who proposed the grasps of these records: the strategy's name and version
// as it reported them (several, joined, if the records disagree), whether it
// ran in an oracle mode (it saw ground truth, or the planner knew the true
// objects), its own time per cycle and the grasps it proposed that could not
// be tried at all.
void add_strategy_facts(json& j, const std::vector<const json*>& records) {
  std::vector<std::string> names, versions, oracle_modes;
  auto add = [](std::vector<std::string>& list, const std::string& value) {
    if (!value.empty() && std::find(list.begin(), list.end(), value) == list.end()) list.push_back(value);
  };
  std::vector<double> strategy_ms;
  double invalid = 0;
  bool any_invalid_metric = false;
  for (const json* r : records) {
    const json& s = strategy_of(*r);
    add(names, s.value("name", ""));
    add(versions, s.value("version", ""));
    if (s.value("observation", "") == "oracle") add(oracle_modes, "observation");
    if (s.value("scene_knowledge", "") == "oracle") add(oracle_modes, "scene_knowledge");
    if (r->contains("details") && (*r)["details"].is_object() && (*r)["details"].contains("cycles") &&
        (*r)["details"]["cycles"].is_array())
      for (const auto& c : (*r)["details"]["cycles"])
        if (c.contains("wall_strategy_ms") && c["wall_strategy_ms"].is_number())
          strategy_ms.push_back(c["wall_strategy_ms"].get<double>());
    const double n = metric_or(*r, "invalid_grasps", std::nan(""));
    if (std::isfinite(n)) {
      invalid += n;
      any_invalid_metric = true;
    }
  }
  auto joined = [](const std::vector<std::string>& list) -> json {
    if (list.empty()) return nullptr;
    std::string out;
    for (const auto& s : list) out += (out.empty() ? "" : ",") + s;
    return out;
  };
  j["strategy"] = joined(names);
  j["strategy_version"] = joined(versions);
  j["oracle"] = !oracle_modes.empty();
  j["oracle_modes"] = oracle_modes;
  j["strategy_cycles"] = strategy_ms.size();
  j["strategy_ms_per_cycle_median"] = strategy_ms.empty() ? json(nullptr) : json(median(strategy_ms));
  j["invalid_grasps"] = any_invalid_metric ? json(invalid) : json(nullptr);
}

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
  add_strategy_facts(j, records);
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
  const long long pairs = both + a_only + b_only + neither;
  const double p = mcnemar_exact_p(a_only, b_only);
  // The best case, every pair discordant and all one way: 2 * 0.5^pairs.
  const double smallest_p = mcnemar_exact_p(0, pairs);
  std::string verdict = "no difference shown (p >= 0.05)";
  if (p < 0.05) verdict = (a_only > b_only ? a : b) + " succeeds more often (p < 0.05)";
  if (smallest_p >= 0.05) {
    char text[160];
    std::snprintf(text, sizeof text, "no verdict possible: %lld paired trial%s, smallest possible p %.3g", pairs,
                  pairs == 1 ? "" : "s", smallest_p);
    verdict = text;
  }
  return json{{"a", a}, {"b", b}, {"pairs", pairs}, {"both", both}, {"a_only", a_only},
              {"b_only", b_only}, {"neither", neither}, {"p_value", p}, {"smallest_possible_p", smallest_p},
              {"verdict_possible", smallest_p < 0.05}, {"verdict", verdict}};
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

// "successes/total rate [low, high]": the form of every success column.
std::string rate_cell(const json& successes, const json& total, const json& rate, const json& interval) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%lld/%lld %.2f [%.2f, %.2f]", successes.get<long long>(), total.get<long long>(),
                rate.get<double>(), interval[0].get<double>(), interval[1].get<double>());
  return buf;
}

// A plain-text table: headers of one or two lines, columns as wide as their
// widest entry, text left-aligned and numbers right-aligned.
struct TextTable {
  struct Column {
    std::string head, subhead;
    bool right = false;
  };
  std::vector<Column> columns;
  std::vector<std::vector<std::string>> rows;

  std::string str() const {
    std::vector<std::size_t> width(columns.size());
    for (std::size_t c = 0; c < columns.size(); ++c) {
      width[c] = std::max(columns[c].head.size(), columns[c].subhead.size());
      for (const auto& row : rows) width[c] = std::max(width[c], row[c].size());
    }
    auto line = [&](auto cell_of) {
      std::string out;
      for (std::size_t c = 0; c < columns.size(); ++c) {
        const std::string cell = cell_of(c);
        const std::string pad(width[c] - cell.size(), ' ');
        out += (c ? "  " : "") + (columns[c].right ? pad + cell : cell + pad);
      }
      out.erase(out.find_last_not_of(' ') + 1);
      return out + "\n";
    };
    std::string out = line([&](std::size_t c) { return columns[c].head; });
    if (std::any_of(columns.begin(), columns.end(), [](const Column& c) { return !c.subhead.empty(); }))
      out += line([&](std::size_t c) { return columns[c].subhead; });
    for (const auto& row : rows) out += line([&](std::size_t c) { return row[c]; });
    return out;
  }
};

// The strategies in the order the user gave them (the JSON objects are keyed by name).
std::vector<std::string> strategy_order(const json& compare) {
  std::vector<std::string> out;
  for (const auto& s : compare["strategies"]) out.push_back(s.get<std::string>());
  return out;
}

// "reflex 1.0": the strategy as its records name it, "-" when they do not.
std::string name_and_version(const json& s) {
  const json name = s.value("strategy", json()), version = s.value("strategy_version", json());
  if (!name.is_string()) return "-";
  return name.get<std::string>() + (version.is_string() ? " " + version.get<std::string>() : "");
}

// "no", or "ORACLE: observation" (the strategy saw ground truth) and / or
// "scene_knowledge" (the planner knew the true objects): such a row is no
// vision result, and says so in capitals.
std::string oracle_cell(const json& s) {
  if (!s.value("oracle", false)) return "no";
  std::string modes;
  for (const auto& m : s["oracle_modes"]) modes += (modes.empty() ? "" : "+") + m.get<std::string>();
  return "ORACLE: " + modes;
}

void strategy_rows(TextTable& table, const std::string& scene, const std::vector<std::string>& order, const json& strategies) {
  for (const auto& name : order) {
    if (!strategies.contains(name)) continue;
    const json& s = strategies[name];
    const json& o = s["outcomes"];
    auto count = [&](const char* k) { return std::to_string(o.contains(k) ? o[k].get<long long>() : 0LL); };
    table.rows.push_back({scene, name, name_and_version(s), oracle_cell(s),
                          rate_cell(s["trial_successes"], s["trials"], s["trial_success_rate"], s["trial_success_ci95"]),
                          rate_cell(s["successful"], s["attempts"], s["attempt_success_rate"], s["attempt_success_ci95"]),
                          fmt(s["attempts_to_first_success"], "%.1f"), count("success"), count("unsuccessful"),
                          count("unstable"), count("collision"), fmt(s["hypotheses_generated_mean"], "%.0f"),
                          fmt(s.value("invalid_grasps", json()), "%.0f"),
                          fmt(s.value("strategy_ms_per_cycle_median", json()), "%.2f"),
                          fmt(s["sim_seconds_per_attempt"], "%.1f"), fmt(s["wall_seconds_per_attempt"], "%.2f")});
  }
}

void pair_rows(TextTable& table, const std::string& scene, const json& pairs) {
  for (const auto& p : pairs)
    table.rows.push_back({scene, p["a"].get<std::string>(), p["b"].get<std::string>(), std::to_string(p["pairs"].get<long long>()),
                          std::to_string(p["both"].get<long long>()), std::to_string(p["a_only"].get<long long>()),
                          std::to_string(p["b_only"].get<long long>()), std::to_string(p["neither"].get<long long>()),
                          fmt(p["p_value"], "%.4f"), p["verdict"].get<std::string>()});
}

// The fewest paired trials with which the exact McNemar test can reach p < 0.05.
long long pairs_needed_for_a_verdict() {
  long long n = 1;
  while (mcnemar_exact_p(0, n) >= 0.05) ++n;
  return n;
}

}  // namespace

std::string format_compare_table(const json& compare) {
  const std::vector<std::string> order = strategy_order(compare);
  const bool pooled = compare["scenes"].size() > 1;
  TextTable stats;
  stats.columns = {{"scene", ""},
                   {"strategy", ""},
                   {"name", "version"},
                   {"oracle", "mode"},
                   {"successful trials", "successes/trials rate [95% CI]"},
                   {"attempt successes", "successes/attempts rate [95% CI]"},
                   {"attempts to", "first success", true},
                   {"outcome", "success", true},
                   {"outcome", "unsuccessful", true},
                   {"outcome", "unstable", true},
                   {"outcome", "collision", true},
                   {"hypotheses", "generated", true},
                   {"invalid", "grasps", true},
                   {"strategy ms per", "cycle (median)", true},
                   {"sim s per", "attempt", true},
                   {"wall s per", "attempt", true}};
  for (const auto& scene : compare["scenes"]) strategy_rows(stats, scene["scene"].get<std::string>(), order, scene["strategies"]);
  if (pooled) strategy_rows(stats, "(all scenes)", order, compare["overall"]["strategies"]);

  TextTable pairs;
  pairs.columns = {{"scene", ""},
                   {"strategy A", ""},
                   {"strategy B", ""},
                   {"paired", "trials", true},
                   {"both", "succeeded", true},
                   {"only A", "succeeded", true},
                   {"only B", "succeeded", true},
                   {"neither", "succeeded", true},
                   {"p", "", true},
                   {"verdict", ""}};
  bool any_without_verdict = false;
  auto pairs_of = [&](const std::string& scene, const json& list) {
    pair_rows(pairs, scene, list);
    for (const auto& p : list) any_without_verdict = any_without_verdict || !p.value("verdict_possible", true);
  };
  for (const auto& scene : compare["scenes"]) pairs_of(scene["scene"].get<std::string>(), scene["pairs"]);
  if (pooled) pairs_of("(all scenes)", compare["overall"]["pairs"]);

  std::string out = stats.str();
  out += std::string("\npaired per-trial success (") +
         (compare["paired_success"].get<std::string>() == "any" ? "a trial succeeds when it grasped an object"
                                                                : "a trial succeeds when its first attempt did") +
         "), exact McNemar test:\n";
  out += pairs.str();
  if (any_without_verdict) {
    char note[400];
    std::snprintf(note, sizeof note,
                  "note: with n discordant pairs the smallest two-sided p is 2 * 0.5^n, so p < 0.05 needs at least %lld "
                  "paired trials (e.g. --trials %lld); with one trial p is always 1.0. Rows marked \"no verdict possible\" "
                  "have fewer.\n",
                  pairs_needed_for_a_verdict(), pairs_needed_for_a_verdict());
    out += note;
  }
  return out;
}

}  // namespace oac::results
