#pragma once
// Typed parameters, in the manner of Drake's YAML archive: an experiment's
// parameters are one plain struct, and one visit method over its fields is
// the whole schema. From it come, all at once,
//   - the declarations (`declare_params<P>()`: name, kind, default, unit,
//     meaning, source, range, enum choices), which give the validation with
//     file:line:field (validate_against), `oacbench list EXPERIMENT` and the
//     tables of docs/scenarios.md;
//   - the typed values of a run (`read_params<P>(params)`), so that an
//     experiment reads `p.L_force`: a misspelt field is a compile error;
//   - the effective parameters written back (`params_of(p)`, summary.json).
//
// A params struct looks like
//
//   struct SettleParams {
//     double max_settle_s = 5.0;
//     Mode mode = Mode::reflex;
//     template <class Visitor> void visit(Visitor& v) {
//       v("max_settle_s", max_settle_s, {.unit = "s", .meaning = "...", .source = "ours", .min = 0.1, .max = 60});
//       v("mode", mode, {.meaning = "...", .source = "thesis §7"}, kModeChoices);
//     }
//   };
//
// The default of a field is its value in a default-constructed struct. Field
// types: double (Number), int and std::size_t (Integer; a size_t is a count of
// points or samples, as the libraries keep them), bool (Bool), std::string (String,
// with an optional list of allowed strings) and any enum with a choice table
// (String whose choices are the table's names); a table may also name the
// values of a small comparable struct, e.g. a pair of flags that a scenario
// writes as one word ("pl+col"). Groups shared by several
// experiments are structs of their own with a visit method; an experiment's
// visit calls theirs (`attempt.visit(v)`), so the names stay flat.
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "core/choices.hpp"
#include "harness/experiment.hpp"

namespace oac::harness {

// What a field means, besides its name, type and default (see ParamDecl).
struct FieldInfo {
  std::string unit{};
  std::string meaning{};
  std::string source{};
  std::optional<double> min{};
  std::optional<double> max{};
};

// Collects the declarations of a default-constructed params struct.
class DeclareVisitor {
 public:
  void operator()(const std::string& name, const double& field, FieldInfo info) {
    add(name, ParamKind::Number, field, std::move(info), {});
  }
  void operator()(const std::string& name, const int& field, FieldInfo info) {
    add(name, ParamKind::Integer, static_cast<double>(field), std::move(info), {});
  }
  void operator()(const std::string& name, const std::size_t& field, FieldInfo info) {
    add(name, ParamKind::Integer, static_cast<double>(field), std::move(info), {});
  }
  void operator()(const std::string& name, const bool& field, FieldInfo info) {
    add(name, ParamKind::Bool, field, std::move(info), {});
  }
  void operator()(const std::string& name, const std::string& field, FieldInfo info,
                  std::vector<std::string> choices = {}) {
    if (!choices.empty() && std::find(choices.begin(), choices.end(), field) == choices.end())
      throw std::logic_error("parameter '" + name + "': the default '" + field + "' is not one of its choices");
    add(name, ParamKind::String, field, std::move(info), std::move(choices));
  }
  template <class Value, std::size_t N>
    requires std::equality_comparable<Value>
  void operator()(const std::string& name, const Value& field, FieldInfo info,
                  const std::array<Choice<Value>, N>& choices) {
    add(name, ParamKind::String, std::string(choice_name(choices, field)), std::move(info), choice_names(choices));
  }

  std::vector<ParamDecl> decls;

 private:
  void add(const std::string& name, ParamKind kind, ParamValue value, FieldInfo info,
           std::vector<std::string> choices) {
    for (const auto& d : decls)
      if (d.name == name) throw std::logic_error("parameter '" + name + "' is declared twice");
    if (kind == ParamKind::Number || kind == ParamKind::Integer) {
      const double v = std::get<double>(value);
      if ((info.min && v < *info.min) || (info.max && v > *info.max))
        throw std::logic_error("parameter '" + name + "': the default lies outside its range");
    }
    decls.push_back(ParamDecl{name, kind, std::move(value), std::move(info.unit), std::move(info.meaning),
                              std::move(info.source), info.min, info.max, std::move(choices)});
  }
};

// Fills a params struct from the effective parameters of a run (validated:
// every declared name is present with its kind, so a mismatch is a bug and
// throws logic_error).
class ReadVisitor {
 public:
  explicit ReadVisitor(const Params& params) : params_(params) {}
  void operator()(const std::string& name, double& field, const FieldInfo&) { field = number(name); }
  void operator()(const std::string& name, int& field, const FieldInfo&) {
    const double d = number(name);
    if (d != std::floor(d) || std::abs(d) > 2147483647.0)
      throw std::logic_error("parameter '" + name + "' is not an int");
    field = static_cast<int>(d);
  }
  void operator()(const std::string& name, std::size_t& field, const FieldInfo&) {
    const double d = number(name);
    if (d != std::floor(d) || d < 0 || d > 9007199254740992.0)
      throw std::logic_error("parameter '" + name + "' is not a count");
    field = static_cast<std::size_t>(d);
  }
  void operator()(const std::string& name, bool& field, const FieldInfo&) { field = get<bool>(name, "a bool"); }
  void operator()(const std::string& name, std::string& field, const FieldInfo&,
                  const std::vector<std::string>& = {}) {
    field = get<std::string>(name, "a string");
  }
  template <class Value, std::size_t N>
    requires std::equality_comparable<Value>
  void operator()(const std::string& name, Value& field, const FieldInfo&, const std::array<Choice<Value>, N>& choices) {
    const auto& text = get<std::string>(name, "a string");
    const auto value = choice_value(choices, text);
    if (!value) throw std::logic_error("parameter '" + name + "': '" + text + "' is none of its choices");
    field = *value;
  }

 private:
  double number(const std::string& name) const { return get<double>(name, "a number"); }
  template <class T>
  const T& get(const std::string& name, const char* what) const {
    const auto it = params_.values.find(name);
    if (it == params_.values.end()) throw std::logic_error("parameter '" + name + "' is not in the run's parameters");
    const T* v = std::get_if<T>(&it->second);
    if (!v) throw std::logic_error(std::string("parameter '") + name + "' is not " + what);
    return *v;
  }
  const Params& params_;
};

// Writes a params struct's values back as effective parameters.
class WriteVisitor {
 public:
  void operator()(const std::string& name, const double& field, const FieldInfo&) { out.values[name] = field; }
  void operator()(const std::string& name, const int& field, const FieldInfo&) {
    out.values[name] = static_cast<double>(field);
  }
  void operator()(const std::string& name, const std::size_t& field, const FieldInfo&) {
    out.values[name] = static_cast<double>(field);
  }
  void operator()(const std::string& name, const bool& field, const FieldInfo&) { out.values[name] = field; }
  void operator()(const std::string& name, const std::string& field, const FieldInfo&,
                  const std::vector<std::string>& = {}) {
    out.values[name] = field;
  }
  template <class Value, std::size_t N>
    requires std::equality_comparable<Value>
  void operator()(const std::string& name, const Value& field, const FieldInfo&,
                  const std::array<Choice<Value>, N>& choices) {
    out.values[name] = std::string(choice_name(choices, field));
  }
  Params out;
};

template <class P>
std::vector<ParamDecl> declare_params() {
  P p{};
  DeclareVisitor v;
  p.visit(v);
  return v.decls;
}

template <class P>
P read_params(const Params& params) {
  P p{};
  ReadVisitor v(params);
  p.visit(v);
  return p;
}

template <class P>
Params params_of(P p) {
  WriteVisitor v;
  p.visit(v);
  return v.out;
}

// A params struct may check what a field's range cannot say (an odd window,
// one value below another) with
//   void check(std::vector<ParamProblem>& problems) const;
// adding the parameter's name and the reason; validate_against reports each
// at the parameter's line in the file, as bad input.
template <class P>
concept ChecksItsValues = requires(const P& p, std::vector<ParamProblem>& problems) { p.check(problems); };

// Declares an experiment's parameters from its params struct P: the
// declarations, and the round trip (read the effective parameters into P and
// write them back) that summary.json's effective parameters go through, so
// that a field read under a wrong type or name shows at the first run.
template <class P>
void set_params(Experiment& e) {
  e.params = declare_params<P>();
  e.typed_params = [](const Params& params) { return params_of(read_params<P>(params)); };
  if constexpr (ChecksItsValues<P>)
    e.check_params = [](const Params& params) {
      std::vector<ParamProblem> problems;
      read_params<P>(params).check(problems);
      return problems;
    };
}

// Wraps a trial function of the typed parameters as Experiment::run_trial.
template <class P, class F>
std::function<TrialResult(TrialContext&)> with_params(F run) {
  return [run](TrialContext& ctx) { return run(ctx, read_params<P>(ctx.params)); };
}

// Wraps a workcell preparation of the typed parameters as Experiment::prepare_workcell.
template <class P, class F>
std::function<void(sim::WorkcellSpec&, const Params&)> prepare_with_params(F prepare) {
  return [prepare](sim::WorkcellSpec& spec, const Params& params) { prepare(spec, read_params<P>(params)); };
}

}  // namespace oac::harness
