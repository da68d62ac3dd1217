// The experiment-side checks of a scenario (declared parameters, known
// metrics), the effective Params and the experiment Registry.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "core/text.hpp"
#include "harness/experiment.hpp"

namespace oac::harness {

namespace {

const char* kind_name(ParamKind k) {
  switch (k) {
    case ParamKind::Number: return "a number";
    case ParamKind::Integer: return "an integer";
    case ParamKind::Bool: return "true or false";
    case ParamKind::String: return "a string";
  }
  return "?";
}

std::string value_text(const ParamValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return num_text(*d);
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  return "\"" + std::get<std::string>(v) + "\"";
}

// Why `v` is not acceptable for `decl`, or empty when it is.
std::string param_problem(const ParamDecl& decl, const ParamValue& v) {
  switch (decl.kind) {
    case ParamKind::Number:
    case ParamKind::Integer: {
      const auto* d = std::get_if<double>(&v);
      if (!d) return std::string("expected ") + kind_name(decl.kind) + ", got " + value_text(v);
      if (decl.kind == ParamKind::Integer && *d != std::floor(*d)) return "expected an integer, got " + num_text(*d);
      if ((decl.min && *d < *decl.min) || (decl.max && *d > *decl.max))
        return "must be within [" + (decl.min ? num_text(*decl.min) : std::string("-inf")) + ", " +
               (decl.max ? num_text(*decl.max) : std::string("inf")) + "], got " + num_text(*d);
      return "";
    }
    case ParamKind::Bool:
      if (!std::holds_alternative<bool>(v)) return "expected true or false, got " + value_text(v);
      return "";
    case ParamKind::String: {
      const auto* s = std::get_if<std::string>(&v);
      if (!s) return "expected a string, got " + value_text(v) + " (quote it to pass it as text)";
      if (!decl.choices.empty() && std::find(decl.choices.begin(), decl.choices.end(), *s) == decl.choices.end())
        return "must be one of " + join(decl.choices) + ", got \"" + *s + "\"";
      return "";
    }
  }
  return "";
}

}  // namespace

// ---------------------------------------------------------------------------
// Params

nlohmann::json Params::to_json() const {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, v] : values) {
    if (const auto* d = std::get_if<double>(&v)) {
      // Whole numbers read back as integers (trial counts, sample sizes).
      if (*d == std::floor(*d) && std::abs(*d) < 9007199254740992.0)
        out[name] = static_cast<std::int64_t>(*d);
      else
        out[name] = *d;
    } else if (const auto* b = std::get_if<bool>(&v)) {
      out[name] = *b;
    } else {
      out[name] = std::get<std::string>(v);
    }
  }
  return out;
}

// ---------------------------------------------------------------------------
// Registry

void Registry::add(Experiment e) {
  if (e.name.empty()) throw std::logic_error("an experiment needs a name");
  if (find(e.name)) throw std::logic_error("experiment '" + e.name + "' is registered twice");
  experiments_.push_back(std::move(e));
}

const Experiment* Registry::find(const std::string& name) const {
  for (const auto& e : experiments_)
    if (e.name == name) return &e;
  return nullptr;
}

// ---------------------------------------------------------------------------
// Checks

void check_experiment_known(const Scenario& s, const Registry& registry) {
  if (registry.find(s.experiment)) return;
  std::vector<std::string> known;
  for (const auto& e : registry.all()) known.push_back(e.name);
  throw InputError(s.file.string(), s.experiment_line, "experiment",
                   "unknown experiment '" + s.experiment + "'; known: " + (known.empty() ? "(none)" : join(known)));
}

Params validate_param_values(const std::map<std::string, ParamValue>& given,
                             const std::function<int(const std::string&)>& line_of,
                             const std::function<std::string(const std::string&)>& field_of, const std::string& owner,
                             const std::vector<ParamDecl>& decls,
                             const std::function<std::vector<ParamProblem>(const Params&)>& check, const std::string& file,
                             std::vector<InputError>& errors) {
  Params p;
  for (const auto& decl : decls) p.values[decl.name] = decl.default_value;
  for (const auto& [key, value] : given) {
    const auto decl = std::find_if(decls.begin(), decls.end(), [&](const ParamDecl& d) { return d.name == key; });
    if (decl == decls.end()) {
      std::vector<std::string> declared;
      for (const auto& d : decls) declared.push_back(d.name);
      errors.push_back(InputError(file, line_of(key), field_of(key),
                                  owner + " has no parameter '" + key + "'" + did_you_mean(key, declared) +
                                      "; declared: " + (declared.empty() ? "(none)" : join(declared))));
      continue;
    }
    if (const std::string problem = param_problem(*decl, value); !problem.empty()) {
      errors.push_back(InputError(file, line_of(key), field_of(key), problem));
      continue;
    }
    p.values[key] = value;
  }
  // What the params struct checks beyond kinds and ranges, on values that
  // passed those (a value at fault kept its default above).
  if (check)
    for (const auto& problem : check(p))
      errors.push_back(InputError(file, line_of(problem.name), field_of(problem.name),
                                  problem.message + ", got " + value_text(p.values.at(problem.name))));
  return p;
}

Params validate_against(const Scenario& s, const Experiment& e) {
  std::vector<InputError> errors;
  Params p = validate_against(s, e, errors);
  if (!errors.empty()) throw InputErrors(std::move(errors));
  return p;
}

Params validate_against(const Scenario& s, const Experiment& e, std::vector<InputError>& errors) {
  const std::string file = s.file.string();
  auto line_of = [&](const std::string& key) {
    const auto it = s.param_lines.find(key);
    return it == s.param_lines.end() ? 0 : it->second;
  };

  // A quick variant names its overrides where they were written.
  auto field_of = [&](const std::string& key) {
    return (s.is_quick_variant && s.quick_params.count(key) ? "quick_params." : "params.") + key;
  };
  Params p = validate_param_values(s.params, line_of, field_of, "experiment '" + e.name + "'", e.params,
                                   e.check_params, file, errors);

  if (s.strategy && !e.check_strategy)
    errors.push_back(InputError(file, s.strategy->line, "strategy",
                                "experiment '" + e.name + "' takes no strategy; the grasping experiment `grasp` does"));
  if (e.check_strategy) e.check_strategy(s, errors);

  // An empty robot is one the file names but load_scenario could not read (it
  // reported that).
  const auto& robots = e.robots.empty() ? kArmRobots : e.robots;
  if (!s.workcell.robot.empty() && std::find(robots.begin(), robots.end(), s.workcell.robot) == robots.end())
    errors.push_back(InputError(file, s.robot_line ? s.robot_line : s.experiment_line, "robot",
                                "experiment '" + e.name + "' runs on " + join(robots) + ", not '" + s.workcell.robot +
                                    "'" + (s.robot_line ? "" : " (the default; name the robot with `robot:`)")));

  std::vector<std::string> metric_names;
  for (const auto& m : e.metrics) metric_names.push_back(m.name);
  for (const auto& x : s.expect)
    if (std::find(metric_names.begin(), metric_names.end(), x.metric) == metric_names.end())
      errors.push_back(InputError(file, x.line,
                                  (s.is_quick_variant && s.quick_expect ? "quick_expect." : "expect.") + x.metric,
                                  "experiment '" + e.name + "' reports no metric '" + x.metric + "'" + did_you_mean(x.metric, metric_names) + "; its metrics: " +
                                      (metric_names.empty() ? "(none)" : join(metric_names))));
  return p;
}

}  // namespace oac::harness
