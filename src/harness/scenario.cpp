// The scenario file schema (docs/scenarios.md). Every value is read through a
// small typed reader that knows its dotted field path and its line, so each
// problem is reported as FILE:LINE: field: reason and never silently ignored.
#include "harness/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

#include "core/text.hpp"
#include "sim/objects.hpp"
#include "sim/overlap.hpp"

namespace oac::harness {

namespace {

std::string format_input_error(const std::string& file, int line, const std::string& field,
                               const std::string& reason) {
  // A command-line option (--shard) has no file to name.
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  if (!out.empty()) out += ": ";
  if (!field.empty()) out += field + ": ";
  return out + reason;
}

}  // namespace

InputError::InputError(std::string file_, int line_, std::string field_, std::string reason_)
    : std::runtime_error(format_input_error(file_, line_, field_, reason_)),
      file(std::move(file_)),
      line(line_),
      field(std::move(field_)),
      reason(std::move(reason_)) {}

namespace {

const InputError& first_of(const std::vector<InputError>& found) {
  if (found.empty()) throw std::logic_error("InputErrors needs at least one problem");
  return found.front();
}

}  // namespace

InputErrors::InputErrors(std::vector<InputError> found) : InputError(first_of(found)) {
  std::stable_sort(found.begin(), found.end(),
                   [](const InputError& a, const InputError& b) { return a.line < b.line; });
  // Both variants of a file (its own and the `suite --quick` one) are checked,
  // and a problem shared by both is one problem.
  for (auto& e : found) {
    const bool seen = std::any_of(problems.begin(), problems.end(), [&](const InputError& p) {
      return p.file == e.file && p.line == e.line && p.field == e.field && p.reason == e.reason;
    });
    if (!seen) problems.push_back(std::move(e));
  }
  total = problems.size();
  if (problems.size() > kMaxReported) problems.erase(problems.begin() + kMaxReported, problems.end());
  static_cast<InputError&>(*this) = problems.front();
  for (const auto& p : problems) text_ += std::string(text_.empty() ? "" : "\n") + p.what();
  if (total > problems.size())
    text_ += "\n" + file + ": ... and " + std::to_string(total - problems.size()) + " more errors (the first " +
             std::to_string(kMaxReported) + " are listed)";
}

std::string InputWarning::text() const {
  return format_input_error(file, line, "warning", field.empty() ? reason : field + ": " + reason);
}

namespace {

// ---------------------------------------------------------------------------
// Text helpers

std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// " (did you mean 'x'?)" when a known name is one or two edits away.
std::string suggestion(const std::string& given, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_distance = 3;
  for (const auto& k : known) {
    const std::size_t d = edit_distance(given, k);
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  return best.empty() ? "" : " (did you mean " + in_quotes(best) + "?)";
}

}  // namespace

std::string did_you_mean(const std::string& given, const std::vector<std::string>& known) {
  return suggestion(given, known);
}

const std::vector<std::string>& scenario_top_level_keys() {
  static const std::vector<std::string> keys = {"experiment", "name", "description", "robot", "cameras",
                                                "scene", "scene_from", "strategy", "params", "trials", "quick_trials",
                                                "quick_params", "seed", "save_images", "expect", "quick_expect"};
  return keys;
}

namespace {

// Names end up in MJCF body names and output paths: keep them plain.
bool is_plain_name(const std::string& s) {
  if (s.empty()) return false;
  return std::all_of(s.begin(), s.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-' || c == '.';
  });
}

// ---------------------------------------------------------------------------
// YAML scalars. yaml-cpp gives plain scalars the tag "?" and quoted ones "!";
// a quoted value is always a string, so `mass: "0.3"` is a type error.

bool is_quoted(const YAML::Node& n) { return n.Tag() == "!"; }

// A YAML 1.2 core-schema number, including .inf/.nan (returned as such so the
// caller can say "must be finite" instead of "not a number").
std::optional<double> parse_number(const std::string& text) {
  static const std::set<std::string> kInf = {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"};
  static const std::set<std::string> kNegInf = {"-.inf", "-.Inf", "-.INF"};
  static const std::set<std::string> kNan = {".nan", ".NaN", ".NAN"};
  if (kInf.count(text)) return std::numeric_limits<double>::infinity();
  if (kNegInf.count(text)) return -std::numeric_limits<double>::infinity();
  if (kNan.count(text)) return std::numeric_limits<double>::quiet_NaN();
  std::string_view s = text;
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  if (r.ptr != s.data() + s.size()) return std::nullopt;
  if (r.ec == std::errc::result_out_of_range) {
    // Overflow (1e999) is as unusable as .inf; underflow (1e-999) is zero.
    const bool huge = std::abs(std::strtod(text.c_str(), nullptr)) > 1;
    return huge ? std::numeric_limits<double>::infinity() : 0.0;
  }
  if (r.ec != std::errc()) return std::nullopt;
  return v;
}

std::optional<bool> parse_bool(const std::string& text) {
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  return std::nullopt;
}

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Scalar:
      return is_quoted(n) ? "the string \"" + n.Scalar() + "\"" : in_quotes(n.Scalar());
    default: return "an undefined value";
  }
}

// ---------------------------------------------------------------------------
// Typed reading with locations

// One value of the document and where it is.
struct Item {
  YAML::Node node;
  std::string field;  // dotted path, e.g. scene.objects[2].mass
  int line = 0;       // 1-based
  int key_line = 0;   // line of the map key naming it (0 for list elements)
};

int line_of(const YAML::Node& n, int fallback) {
  const int l = n.Mark().line;
  return l >= 0 ? l + 1 : fallback;
}

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

class Reader;

// The keys of one YAML map, checked against the keys the schema allows.
class Fields {
 public:
  std::optional<Item> get(const std::string& key) const {
    for (const auto& [k, item] : entries_)
      if (k == key) return item;
    return std::nullopt;
  }
  bool has(const std::string& key) const { return get(key).has_value(); }
  Item require(const std::string& key) const;
  const std::vector<std::pair<std::string, Item>>& entries() const { return entries_; }
  const Item& self() const { return self_; }

 private:
  friend class Reader;
  const Reader* reader_ = nullptr;
  Item self_;
  std::vector<std::pair<std::string, Item>> entries_;
};

// Thrown when a value's problems are already recorded, to leave the reading
// of what holds it (an object whose mass is wrong is not added to the scene).
struct Reported {};

// Every read goes through fail(), which throws at the value at fault; collect()
// records that problem and lets the reading go on with the next value, so one
// pass finds every problem of a file. A check that needs two values (look_at
// against position) is made only when both were read.
class Reader {
 public:
  Reader(std::string file, std::vector<InputError>& errors) : file_(std::move(file)), errors_(&errors) {}

  [[noreturn]] void fail(int line, const std::string& field, const std::string& reason) const {
    throw InputError(file_, line, field, reason);
  }
  [[noreturn]] void fail(const Item& item, const std::string& reason) const { fail(item.line, item.field, reason); }

  // Records a problem and goes on.
  void note(int line, const std::string& field, const std::string& reason) const {
    errors_->push_back(InputError(file_, line, field, reason));
  }

  // Runs `read`; false when it found a problem (recorded).
  template <typename Read>
  bool collect(Read&& read) const {
    try {
      read();
      return true;
    } catch (const InputError& e) {
      errors_->push_back(e);
    } catch (const Reported&) {
    }
    return false;
  }

  // A map whose keys must be among `allowed` (empty: any key, e.g. params).
  // `what` names the map in the unknown-key message ("an object", "a mug's size").
  Fields map(const Item& item, const std::vector<std::string>& allowed, const std::string& what = "") const {
    if (!item.node.IsMap()) fail(item, "expected a map, got " + describe(item.node));
    Fields f;
    f.reader_ = this;
    f.self_ = item;
    std::set<std::string> seen;
    // A key that is not allowed is reported and left out; the others are read.
    // yaml-cpp's iterator yields key/value pairs by value: keep copies, never
    // references into it->first (a temporary).
    for (const auto& pair : item.node) {
      const YAML::Node key_node = pair.first;
      const int key_line = line_of(key_node, item.line);
      if (!key_node.IsScalar()) {
        note(key_line, item.field, "keys must be plain names, got " + describe(key_node));
        continue;
      }
      const std::string key = key_node.Scalar();
      const std::string field = child_path(item.field, key);
      if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string where = what.empty() ? (item.field.empty() ? "the top level" : item.field) : what;
        note(key_line, field,
             "unknown key " + in_quotes(key) + suggestion(key, allowed) + "; allowed in " + where + ": " + join(allowed));
        continue;
      }
      if (!seen.insert(key).second) {
        note(key_line, field, "duplicate key " + in_quotes(key));
        continue;
      }
      // A key with no value has no mark of its own (yaml-cpp points at the next token).
      const YAML::Node value = pair.second;
      const int value_line = value.IsNull() ? key_line : line_of(value, key_line);
      f.entries_.push_back({key, Item{value, field, value_line, key_line}});
    }
    return f;
  }

  std::vector<Item> list(const Item& item, std::optional<std::size_t> exact_size = std::nullopt) const {
    if (!item.node.IsSequence()) fail(item, "expected a list, got " + describe(item.node));
    std::vector<Item> out;
    std::size_t i = 0;
    for (const auto& n : item.node) {
      out.push_back(Item{n, item.field + "[" + std::to_string(i) + "]", line_of(n, item.line)});
      ++i;
    }
    if (exact_size && out.size() != *exact_size)
      fail(item, "expected a list of " + std::to_string(*exact_size) + " values, got " + std::to_string(out.size()));
    return out;
  }

  double number(const Item& item) const {
    const YAML::Node& n = item.node;
    if (n.IsNull()) fail(item, "no value given (expected a number)");
    if (!n.IsScalar() || is_quoted(n)) fail(item, "expected a number, got " + describe(n));
    const auto v = parse_number(n.Scalar());
    if (!v) fail(item, "expected a number, got " + describe(n));
    if (!std::isfinite(*v)) fail(item, "must be a finite number, got " + n.Scalar());
    return *v;
  }

  double number_in(const Item& item, double lo, double hi, const char* unit = "") const {
    const double v = number(item);
    if (v < lo || v > hi)
      fail(item, "must be within [" + num_text(lo) + ", " + num_text(hi) + "]" + unit + ", got " + num_text(v));
    return v;
  }

  double positive(const Item& item, const char* unit = "") const {
    const double v = number(item);
    if (!(v > 0)) fail(item, std::string("must be > 0") + unit + ", got " + num_text(v));
    return v;
  }

  // A whole number in [lo, hi]; 3.0 and 1e3 are whole, 2.5 is not.
  long long integer(const Item& item, long long lo, long long hi) const {
    const double v = number(item);
    if (v != std::floor(v)) fail(item, "must be an integer, got " + item.node.Scalar());
    if (v < static_cast<double>(lo) || v > static_cast<double>(hi))
      fail(item, "must be within [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + num_text(v));
    return static_cast<long long>(v);
  }

  // A seed: every 64-bit unsigned value, exactly (doubles would round above 2^53).
  std::uint64_t seed(const Item& item) const {
    if (item.node.IsScalar() && !is_quoted(item.node)) {
      const std::string& s = item.node.Scalar();
      std::uint64_t v = 0;
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
      if (r.ec == std::errc() && r.ptr == s.data() + s.size()) return v;
    }
    const double v = number(item);
    if (v != std::floor(v)) fail(item, "must be an integer, got " + item.node.Scalar());
    if (v < 0) fail(item, "must be >= 0, got " + num_text(v));
    if (v >= 18446744073709551616.0) fail(item, "must be below 2^64, got " + item.node.Scalar());
    return static_cast<std::uint64_t>(v);
  }

  bool boolean(const Item& item) const {
    const YAML::Node& n = item.node;
    if (n.IsScalar() && !is_quoted(n))
      if (const auto b = parse_bool(n.Scalar())) return *b;
    fail(item, "expected true or false, got " + describe(n));
  }

  std::string text(const Item& item) const {
    const YAML::Node& n = item.node;
    if (!n.IsScalar()) fail(item, "expected a string, got " + describe(n));
    return n.Scalar();
  }

  std::string choice(const Item& item, const std::vector<std::string>& choices) const {
    const std::string s = text(item);
    if (std::find(choices.begin(), choices.end(), s) == choices.end())
      fail(item, "must be one of " + join(choices) + ", got " + in_quotes(s) + suggestion(s, choices));
    return s;
  }

  template <std::size_t N>
  std::array<double, N> vec(const Item& item) const {
    const auto items = list(item, N);
    std::array<double, N> out{};
    bool ok = true;
    for (std::size_t i = 0; i < N; ++i) ok &= collect([&] { out[i] = number(items[i]); });
    if (!ok) throw Reported{};
    return out;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<InputError>* errors_;
};

Item Fields::require(const std::string& key) const {
  if (auto item = get(key)) return *item;
  reader_->fail(self_.line, child_path(self_.field, key), "required key " + in_quotes(key) + " is missing");
}

// ---------------------------------------------------------------------------
// Sections

// The named colours a scenario may use instead of an RGB(A) list.
const std::vector<std::pair<std::string, std::array<double, 4>>>& named_colours() {
  static const std::vector<std::pair<std::string, std::array<double, 4>>> colours = {
      {"red", {0.80, 0.10, 0.10, 1}},    {"green", {0.10, 0.65, 0.15, 1}},  {"blue", {0.10, 0.25, 0.80, 1}},
      {"yellow", {0.90, 0.80, 0.10, 1}}, {"orange", {0.95, 0.50, 0.05, 1}}, {"purple", {0.50, 0.15, 0.65, 1}},
      {"cyan", {0.10, 0.75, 0.80, 1}},   {"magenta", {0.80, 0.10, 0.70, 1}}, {"pink", {0.95, 0.55, 0.70, 1}},
      {"brown", {0.45, 0.28, 0.12, 1}},  {"white", {0.92, 0.92, 0.92, 1}},  {"grey", {0.50, 0.50, 0.50, 1}},
      {"gray", {0.50, 0.50, 0.50, 1}},   {"black", {0.06, 0.06, 0.06, 1}},
  };
  return colours;
}

std::array<double, 4> read_colour(const Reader& r, const Item& item) {
  if (item.node.IsSequence()) {
    const auto items = r.list(item);
    if (items.size() != 3 && items.size() != 4)
      r.fail(item, "expected [r, g, b] or [r, g, b, a], got a list of " + std::to_string(items.size()) + " values");
    std::array<double, 4> rgba{0, 0, 0, 1};
    bool ok = true;
    for (std::size_t i = 0; i < items.size(); ++i) ok &= r.collect([&] { rgba[i] = r.number_in(items[i], 0.0, 1.0); });
    if (!ok) throw Reported{};
    return rgba;
  }
  if (item.node.IsScalar() && (is_quoted(item.node) || !parse_number(item.node.Scalar()))) {
    const std::string name = item.node.Scalar();
    std::vector<std::string> names;
    for (const auto& [n, rgba] : named_colours()) {
      if (n == name) return rgba;
      names.push_back(n);
    }
    r.fail(item, "unknown colour " + in_quotes(name) + suggestion(name, names) + "; known: " + join(names) +
                     ", or [r, g, b(, a)] in [0, 1]");
  }
  r.fail(item, "expected a colour name or [r, g, b(, a)], got " + describe(item.node));
}

// Roll about X, pitch about Y, yaw about Z, applied in that order to the body
// (R = Rz(yaw) Ry(pitch) Rx(roll)), as a w-x-y-z quaternion.
std::array<double, 4> quat_from_rpy_deg(const std::array<double, 3>& rpy_deg) {
  const double k = std::numbers::pi / 360.0;  // half angle in radians
  const double cr = std::cos(rpy_deg[0] * k), sr = std::sin(rpy_deg[0] * k);
  const double cp = std::cos(rpy_deg[1] * k), sp = std::sin(rpy_deg[1] * k);
  const double cy = std::cos(rpy_deg[2] * k), sy = std::sin(rpy_deg[2] * k);
  return {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
          cr * cp * sy - sr * sp * cy};
}

// Position inside the CellLayout workspace; z may dip 1 cm below the floor
// (objects resting on the foam, rounding in hand-written poses).
void check_in_workspace(const Reader& r, const std::vector<Item>& coords, const std::array<double, 3>& p) {
  using L = sim::CellLayout;
  static const char* axis[3] = {"x", "y", "z"};
  bool ok = true;
  for (int i = 0; i < 2; ++i)
    ok &= r.collect([&] {
      if (p[i] < L::workspace_min[i] || p[i] > L::workspace_max[i])
        r.fail(coords[i], std::string(axis[i]) + " = " + num_text(p[i]) + " m is outside the workspace [" +
                              num_text(L::workspace_min[i]) + ", " + num_text(L::workspace_max[i]) + "] m");
    });
  ok &= r.collect([&] {
    const double z_min = std::min(L::workspace_min[2], L::floor_z - 0.01);
    if (p[2] < z_min)
      r.fail(coords[2], "z = " + num_text(p[2]) + " m is below the floor (floor_z = " + num_text(L::floor_z) +
                            " m, tolerance 0.01 m)");
    if (p[2] > L::workspace_max[2])
      r.fail(coords[2], "z = " + num_text(p[2]) + " m is above the workspace (max " + num_text(L::workspace_max[2]) +
                            " m)");
  });
  if (!ok) throw Reported{};
}

sim::Pose read_pose(const Reader& r, const Item& item) {
  const Fields f = r.map(item, {"position", "rpy_deg", "quat"}, "a pose");
  sim::Pose pose;
  bool ok = r.collect([&] {
    const Item pos_item = f.require("position");
    pose.pos = r.vec<3>(pos_item);
    check_in_workspace(r, r.list(pos_item, 3), pose.pos);
  });
  ok &= r.collect([&] {
    const auto rpy = f.get("rpy_deg");
    const auto quat = f.get("quat");
    if (rpy && quat) r.fail(*quat, "give either rpy_deg or quat, not both");
    if (rpy) pose.quat = quat_from_rpy_deg(r.vec<3>(*rpy));
    if (quat) {
      auto q = r.vec<4>(*quat);
      const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      if (n < 1e-9) r.fail(*quat, "quaternion must be nonzero");
      for (auto& c : q) c /= n;
      pose.quat = q;
    }
  });
  if (!ok) throw Reported{};
  return pose;
}

std::vector<std::string> object_type_names() {
  std::vector<std::string> names;
  for (const auto& t : sim::object_types()) names.push_back(t.name);
  return names;
}

const sim::ObjectType& read_object_type(const Reader& r, const Item& item) {
  const std::string name = r.text(item);
  const sim::ObjectType* type = sim::find_object_type(name);
  if (!type) {
    const auto known = object_type_names();
    r.fail(item, "unknown object type " + in_quotes(name) + suggestion(name, known) + "; known: " + join(known));
  }
  return *type;
}

// Objects of a randomiser are named rand<i>_<type> (sim::randomiser_objects).
bool is_reserved_object_name(const std::string& name) {
  if (name.rfind("rand", 0) != 0) return false;
  std::size_t i = 4;
  while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
  return i > 4 && i < name.size() && name[i] == '_';
}

struct ReadObject {
  sim::ObjectInstance instance;
  Item name_at;  // the `name:` value, or the object itself when the name is the default
};

ReadObject read_object(const Reader& r, const Item& item, std::size_t index) {
  const Fields f =
      r.map(item, {"type", "name", "size", "color", "mass", "friction", "fixed", "pose"}, "an object");
  const sim::ObjectType* type = nullptr;
  // Without a type there are no sizes to check, but every other key is.
  bool ok = r.collect([&] { type = &read_object_type(r, f.require("type")); });

  std::string name = (type ? type->name : std::string("object")) + std::to_string(index);
  Item name_at = item;
  if (const auto n = f.get("name"))
    ok &= r.collect([&] {
      name_at = *n;
      name = r.text(*n);
      if (!is_plain_name(name))
        r.fail(*n, "object names may use only letters, digits, '_', '-' and '.', got " + in_quotes(name));
      if (is_reserved_object_name(name)) r.fail(*n, "names rand<N>_... are reserved for randomiser objects");
    });
  sim::ObjectInstance inst = type ? sim::make_instance(*type, name) : sim::ObjectInstance{};

  if (const auto s = f.get("size"); s && type)
    ok &= r.collect([&] {
      std::vector<std::string> param_names;
      for (const auto& p : type->params) param_names.push_back(p.name);
      const Fields size = r.map(*s, param_names, "the size of a " + type->name);
      bool sizes_ok = true;
      for (const auto& [key, value] : size.entries())
        sizes_ok &= r.collect([&] {
          const auto& param = *std::find_if(type->params.begin(), type->params.end(),
                                            [&](const sim::ObjectParam& p) { return p.name == key; });
          const double v = r.positive(value, " m");
          if (v < param.min_value || v > param.max_value)
            r.fail(value, "must be within [" + num_text(param.min_value) + ", " + num_text(param.max_value) +
                              "] m for a " + type->name + ", got " + num_text(v));
          inst.size[key] = v;
        });
      if (!sizes_ok) throw Reported{};
    });
  if (const auto c = f.get("color")) ok &= r.collect([&] { inst.rgba = read_colour(r, *c); });
  if (const auto m = f.get("mass")) ok &= r.collect([&] { inst.mass = r.positive(*m, " kg"); });
  if (const auto fr = f.get("friction"))
    ok &= r.collect([&] {
      inst.friction = r.positive(*fr);
      if (inst.friction > 5) r.fail(*fr, "must be <= 5, got " + num_text(inst.friction));
    });
  if (const auto fx = f.get("fixed")) ok &= r.collect([&] { inst.fixed = r.boolean(*fx); });
  ok &= r.collect([&] { inst.pose = read_pose(r, f.require("pose")); });
  if (!ok) throw Reported{};
  return {std::move(inst), name_at};
}

std::array<double, 2> read_region_corner(const Reader& r, const Item& item) {
  using L = sim::CellLayout;
  const auto coords = r.list(item, 2);
  std::array<double, 2> p{};
  static const char* axis[2] = {"x", "y"};
  bool ok = true;
  for (int i = 0; i < 2; ++i)
    ok &= r.collect([&] {
      p[i] = r.number(coords[i]);
      if (p[i] < L::workspace_min[i] || p[i] > L::workspace_max[i])
        r.fail(coords[i], std::string(axis[i]) + " = " + num_text(p[i]) + " m is outside the workspace [" +
                              num_text(L::workspace_min[i]) + ", " + num_text(L::workspace_max[i]) + "] m");
    });
  if (!ok) throw Reported{};
  return p;
}

sim::RandomiserSpec read_randomiser(const Reader& r, const Item& item) {
  const Fields f = r.map(item, {"count", "pool", "region", "drop_height", "upright_probability", "seed"});
  sim::RandomiserSpec spec;
  bool ok = r.collect([&] { spec.count = static_cast<int>(r.integer(f.require("count"), 1, 30)); });
  ok &= r.collect([&] {
    const Item pool = f.require("pool");
    const auto types = r.list(pool);
    if (types.empty()) r.fail(pool, "must name at least one object type");
    bool types_ok = true;
    for (const auto& t : types) types_ok &= r.collect([&] { spec.pool.push_back(read_object_type(r, t).name); });
    if (!types_ok) throw Reported{};
  });
  if (const auto region = f.get("region"))
    ok &= r.collect([&] {
      const Fields rf = r.map(*region, {"min", "max"});
      std::optional<Item> max_item;
      bool corners_ok = r.collect([&] { spec.region_min = read_region_corner(r, rf.require("min")); });
      corners_ok &= r.collect([&] {
        max_item = rf.require("max");
        spec.region_max = read_region_corner(r, *max_item);
      });
      if (!corners_ok) throw Reported{};
      const auto max_coords = r.list(*max_item, 2);
      for (int i = 0; i < 2; ++i)
        if (!(spec.region_min[i] < spec.region_max[i]))
          r.fail(max_coords[i], "max must be greater than min (" + num_text(spec.region_max[i]) +
                                    " <= " + num_text(spec.region_min[i]) + ")");
    });
  if (const auto h = f.get("drop_height"))
    ok &= r.collect([&] {
      spec.drop_height = r.positive(*h, " m");
      if (spec.drop_height > 0.5) r.fail(*h, "must be <= 0.5 m, got " + num_text(spec.drop_height));
    });
  if (const auto u = f.get("upright_probability"))
    ok &= r.collect([&] { spec.upright_probability = r.number_in(*u, 0.0, 1.0); });
  if (const auto s = f.get("seed")) ok &= r.collect([&] { spec.seed = r.seed(*s); });
  if (!ok) throw Reported{};
  return spec;
}

// Objects that interpenetrate by less than this at their start poses are
// taken as touching (hand-written poses are rounded to millimetres); deeper
// ones get a warning.
constexpr double kOverlapTolerance = 0.001;  // m

// A warning for each pair of objects that overlap where the file puts them:
// the run goes on, but physics pushes free objects apart in its first steps,
// so the scene does not start as written.
void warn_about_overlaps(const Reader& r, const sim::SceneSpec& scene, const std::vector<Item>& items,
                         std::vector<InputWarning>& warnings) {
  auto overlaps = sim::overlapping_objects(scene.objects, kOverlapTolerance);
  // In file order of the line each is reported at (the later object's).
  std::stable_sort(overlaps.begin(), overlaps.end(),
                   [](const sim::ObjectOverlap& a, const sim::ObjectOverlap& b) { return a.second < b.second; });
  for (const auto& o : overlaps) {
    const auto& a = scene.objects[o.first];
    const auto& b = scene.objects[o.second];
    char depth[32];
    std::snprintf(depth, sizeof depth, "%.1f", o.depth * 1000);
    warnings.push_back({r.file(), items[o.second].line, items[o.second].field,
                        "objects " + in_quotes(a.name) + " (line " + std::to_string(items[o.first].line) + ") and " +
                            in_quotes(b.name) + " (line " + std::to_string(items[o.second].line) + ") overlap by " +
                            depth + " mm at their start poses, so the scene does not start as written"});
  }
}

sim::SceneSpec read_scene(const Reader& r, const Item& item, std::vector<InputWarning>& warnings) {
  const Fields f = r.map(item, {"floor", "storage_box", "objects", "randomiser"});
  sim::SceneSpec scene;
  bool ok = true;
  if (const auto fl = f.get("floor")) ok &= r.collect([&] { scene.floor = r.choice(*fl, {"foam", "hard"}); });
  if (const auto sb = f.get("storage_box")) ok &= r.collect([&] { scene.storage_box = r.boolean(*sb); });
  if (const auto objs = f.get("objects"))
    ok &= r.collect([&] {
      std::map<std::string, std::string> first_use;  // name -> field of the object that took it
      const auto items = r.list(*objs);
      bool objects_ok = true;
      for (std::size_t i = 0; i < items.size(); ++i)
        objects_ok &= r.collect([&] {
          ReadObject obj = read_object(r, items[i], i);
          const auto [it, fresh] = first_use.emplace(obj.instance.name, items[i].field);
          if (!fresh)
            r.fail(obj.name_at,
                   "duplicate object name " + in_quotes(obj.instance.name) + " (already used by " + it->second + ")");
          scene.objects.push_back(std::move(obj.instance));
        });
      if (!objects_ok) throw Reported{};
      warn_about_overlaps(r, scene, items, warnings);
    });
  if (const auto rnd = f.get("randomiser")) ok &= r.collect([&] { scene.randomiser = read_randomiser(r, *rnd); });
  if (!ok) throw Reported{};
  return scene;
}

const std::vector<std::string> kStereoKeys = {"model", "lens", "resolution", "baseline", "position", "look_at", "znear", "zfar"};

// `given` receives the keys the file sets, for an experiment's own rig to fill the rest.
sim::StereoCameraSpec read_stereo(const Reader& r, const Item& item, std::vector<std::string>& given) {
  const Fields f = r.map(item, kStereoKeys, "cameras.stereo");
  for (const auto& key : kStereoKeys)
    if (f.has(key)) given.push_back(key);
  sim::StereoCameraSpec cam;
  bool ok = true;
  if (const auto m = f.get("model")) ok &= r.collect([&] { cam.name = r.choice(*m, {"bumblebee2"}); });
  if (const auto l = f.get("lens")) ok &= r.collect([&] { cam.lens = r.choice(*l, {"65deg", "43deg"}); });
  if (const auto res = f.get("resolution"))
    ok &= r.collect([&] {
      const auto wh = r.list(*res, 2);
      const bool width_ok = r.collect([&] { cam.width = static_cast<int>(r.integer(wh[0], 1, 4096)); });
      const bool height_ok = r.collect([&] { cam.height = static_cast<int>(r.integer(wh[1], 1, 4096)); });
      if (!width_ok || !height_ok) throw Reported{};
    });
  if (const auto b = f.get("baseline"))
    ok &= r.collect([&] {
      cam.baseline = r.positive(*b, " m");
      if (!(cam.baseline < 1)) r.fail(*b, "must be < 1 m, got " + num_text(cam.baseline));
    });
  bool view_ok = true;
  if (const auto p = f.get("position")) view_ok &= r.collect([&] { cam.position = r.vec<3>(*p); });
  if (const auto la = f.get("look_at")) view_ok &= r.collect([&] { cam.look_at = r.vec<3>(*la); });
  if (view_ok)
    ok &= r.collect([&] {
      const Item at = f.has("look_at") ? f.require("look_at") : f.has("position") ? f.require("position") : item;
      const double dx = cam.look_at[0] - cam.position[0], dy = cam.look_at[1] - cam.position[1],
                   dz = cam.look_at[2] - cam.position[2];
      if (std::sqrt(dx * dx + dy * dy + dz * dz) < 1e-6) r.fail(at, "look_at must differ from position");
      // The rig keeps its image X axis horizontal, which a vertical view leaves undefined.
      if (std::hypot(dx, dy) < 1e-3 * std::abs(dz)) r.fail(at, "the viewing direction must not be vertical");
    });
  bool depth_ok = true;
  if (const auto zn = f.get("znear")) depth_ok &= r.collect([&] { cam.znear = r.positive(*zn, " m"); });
  if (const auto zf = f.get("zfar"))
    depth_ok &= r.collect([&] {
      cam.zfar = r.positive(*zf, " m");
      if (cam.zfar > 100) r.fail(*zf, "must be <= 100 m, got " + num_text(cam.zfar));
    });
  if (depth_ok)
    ok &= r.collect([&] {
      if (!(cam.znear < cam.zfar)) {
        const Item z = f.has("zfar") ? f.require("zfar") : f.require("znear");
        r.fail(z, "znear (" + num_text(cam.znear) + " m) must be below zfar (" + num_text(cam.zfar) + " m)");
      }
    });
  if (!ok || !view_ok || !depth_ok) throw Reported{};
  return cam;
}

std::string read_robot(const Reader& r, const Item& item) {
  const std::string name = r.text(item);
  if (!sim::find_robot_bundle(name)) {
    std::vector<std::string> known;
    for (const auto& b : sim::robot_bundles()) known.push_back(b.name);
    r.fail(item, "unknown robot bundle " + in_quotes(name) + suggestion(name, known) + "; known: " + join(known));
  }
  return name;
}

// A parameter value as written: quoted scalars are strings, plain ones are
// numbers or booleans when they read as such. validate_against checks the kind.
ParamValue read_param_value(const Reader& r, const Item& item) {
  const YAML::Node& n = item.node;
  if (n.IsNull()) r.fail(item, "no value given");
  if (!n.IsScalar()) r.fail(item, "expected a number, true/false or a string, got " + describe(n));
  if (is_quoted(n)) return n.Scalar();
  if (const auto v = parse_number(n.Scalar())) {
    if (!std::isfinite(*v)) r.fail(item, "must be a finite number, got " + n.Scalar() + " (quote it for a string)");
    return *v;
  }
  if (const auto b = parse_bool(n.Scalar())) return *b;
  return n.Scalar();
}

Expectation read_expectation(const Reader& r, const std::string& metric, const Item& item) {
  const Fields f = r.map(item, {"min", "max", "stat"}, "an expectation");
  Expectation e;
  e.metric = metric;
  e.line = item.key_line;
  if (const auto s = f.get("stat")) e.stat = r.choice(*s, {"mean", "min", "max", "std", "n"});
  if (const auto mn = f.get("min")) e.min = r.number(*mn);
  if (const auto mx = f.get("max")) e.max = r.number(*mx);
  if (!e.min && !e.max) r.fail(e.line, item.field, "an expectation needs min, max or both");
  if (e.min && e.max && *e.min > *e.max)
    r.fail(f.require("max"), "max (" + num_text(*e.max) + ") is below min (" + num_text(*e.min) + ")");
  return e;
}

// A `strategy:` value: a registered name, {name: N, params...}, {external:
// [argv...], params...} or {grasps_file: F, params...}. `compare`'s strategies
// file reads its blocks with this too, so both have one syntax.
StrategySpec read_strategy(const Reader& r, const Item& st) {
  StrategySpec spec;
  spec.line = st.line;
  if (st.node.IsScalar()) {
    spec.name = r.text(st);
    if (spec.name.empty()) r.fail(st, "must name a strategy");
    return spec;
  }
  const Fields fields = r.map(st, {});
  for (const auto& [key, value] : fields.entries())
    r.collect([&] {
      if (key == "name") {
        spec.name = r.text(value);
      } else if (key == "external") {
        for (const auto& arg : r.list(value)) spec.command.push_back(r.text(arg));
        if (spec.command.empty()) r.fail(value, "must give the program to start, e.g. [python3, my_strategy.py]");
      } else {
        spec.params[key] = read_param_value(r, value);
        spec.param_lines[key] = value.key_line;
      }
    });
  const bool external = !spec.command.empty(), from_file = spec.params.count("grasps_file") > 0;
  if (external + from_file + !spec.name.empty() > 1) r.fail(st, "give one of `name`, `external` and `grasps_file`");
  if (external) spec.name = "external";
  if (from_file) spec.name = "grasps_file";
  if (spec.name.empty()) r.fail(st, "must give `name`, `external` or `grasps_file`");
  return spec;
}

std::string read_file_text(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw InputError(file.string(), 0, "", "no such file");
  if (std::filesystem::is_directory(file, ec)) throw InputError(file.string(), 0, "", "is a directory, not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "", "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A line without its comment ('#' at its start or after a blank, outside quotes).
std::string without_comment(const std::string& line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
      return line.substr(0, i);
    }
  }
  return line;
}

// The dotted path (with list indices) of the key on `line` (1-based) or, when
// that line has none, of the last key above it, read from the text by its
// indentation: at a syntax error yaml-cpp gives a line but no nodes to name.
// Empty when no key comes before.
std::string key_path_at(const std::string& text, int line) {
  struct Level {
    std::size_t column;
    bool item;        // a "- " list element, else a key
    std::string key;
    int index = 0;    // the element's index in its list
  };
  std::vector<Level> levels;
  // Column of a `key: |` whose text lines follow (npos: none).
  std::size_t block_scalar_key = std::string::npos;
  // Follows one line's "- " items and key into `levels`; false when it has no key.
  auto follow = [&](const std::string& content, std::size_t col) {
    while (col < content.size() && content[col] == '-' && (col + 1 == content.size() || content[col + 1] == ' ')) {
      while (!levels.empty() && levels.back().column > col) levels.pop_back();
      if (!levels.empty() && levels.back().item && levels.back().column == col)
        ++levels.back().index;
      else
        levels.push_back({col, true, "", 0});
      col = content.find_first_not_of(' ', col + 1);
    }
    if (col == std::string::npos || std::string_view("{[\"'&*!|>%@`").find(content[col]) != std::string_view::npos)
      return false;
    // A plain key: the text up to the first ": " (or a ':' ending the line).
    std::size_t colon = col;
    while ((colon = content.find(':', colon)) != std::string::npos && colon + 1 < content.size() &&
           content[colon + 1] != ' ')
      ++colon;
    if (colon == std::string::npos) return false;
    std::string key = content.substr(col, colon - col);
    while (!key.empty() && key.back() == ' ') key.pop_back();
    if (key.empty()) return false;
    while (!levels.empty() && levels.back().column >= col) levels.pop_back();
    levels.push_back({col, false, key, 0});
    const std::size_t value = content.find_first_not_of(' ', colon + 1);
    if (value != std::string::npos && (content[value] == '|' || content[value] == '>')) block_scalar_key = col;
    return true;
  };
  std::istringstream in(text);
  std::string raw;
  for (int n = 1; n <= line && std::getline(in, raw); ++n) {
    const std::string content = without_comment(raw);
    const std::size_t col = content.find_first_not_of(' ');
    if (col == std::string::npos) continue;
    if (block_scalar_key != std::string::npos && col > block_scalar_key) continue;
    block_scalar_key = std::string::npos;
    const auto before = levels;
    if (!follow(content, col) && n == line) {
      // No key on the error line: the last key above it.
      levels = before;
      while (!levels.empty() && levels.back().item) levels.pop_back();
    }
  }
  std::string path;
  for (const auto& l : levels) path = l.item ? path + "[" + std::to_string(l.index) + "]" : child_path(path, l.key);
  return path;
}

// A YAML file's documents; what leaves nothing to read (no file, a syntax
// error) is added to `errors` and gives nullopt.
std::optional<std::vector<YAML::Node>> read_yaml_documents(const std::filesystem::path& file,
                                                            std::vector<InputError>& errors) {
  std::string text;
  try {
    text = read_file_text(file);
  } catch (const InputError& e) {
    errors.push_back(e);
    return std::nullopt;
  }
  try {
    return YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    const int line = e.mark.line >= 0 ? e.mark.line + 1 : 0;
    errors.push_back(InputError(file.string(), line, line > 0 ? key_path_at(text, line) : "", "YAML syntax error: " + e.msg));
    return std::nullopt;
  }
}

Scenario read_scenario_at_depth(const std::filesystem::path& file, int depth, std::vector<InputError>& errors);

}  // namespace

Scenario read_scenario(const std::filesystem::path& file, std::vector<InputError>& errors) {
  return read_scenario_at_depth(file, 0, errors);
}

Scenario load_scenario(const std::filesystem::path& file) {
  std::vector<InputError> errors;
  Scenario s = read_scenario(file, errors);
  if (!errors.empty()) throw InputErrors(std::move(errors));
  return s;
}

namespace {

Scenario read_scenario_at_depth(const std::filesystem::path& file, int depth, std::vector<InputError>& errors) {
  const std::string file_name = file.string();
  Scenario s;
  s.file = file;
  s.name = file.stem().string();

  // Problems that leave nothing to read end the reading here.
  const auto read = read_yaml_documents(file, errors);
  if (!read) return s;
  const std::vector<YAML::Node>& documents = *read;
  if (documents.empty() || documents[0].IsNull()) {
    errors.push_back(InputError(file_name, 0, "", "empty file: a scenario needs at least an `experiment:` key"));
    return s;
  }
  if (documents.size() > 1) {
    errors.push_back(InputError(file_name, line_of(documents[1], 0), "",
                                "a scenario file holds one YAML document, found " + std::to_string(documents.size())));
    return s;
  }

  const Reader r(file_name, errors);
  const Item root{documents[0], "", line_of(documents[0], 1)};
  if (!root.node.IsMap()) {
    r.note(root.line, root.field, "the top level must be a map of keys, got " + describe(root.node));
    return s;
  }
  const Fields top = r.map(root, scenario_top_level_keys());

  // Each key is read on its own: a problem in one is recorded and the next is read.
  r.collect([&] {
    const Item experiment = top.require("experiment");
    s.experiment_line = experiment.line;
    const std::string name = r.text(experiment);
    if (name.empty()) r.fail(experiment, "must not be empty");
    s.experiment = name;
  });

  if (const auto n = top.get("name"))
    r.collect([&] {
      const std::string name = r.text(*n);
      if (!is_plain_name(name)) r.fail(*n, "may use only letters, digits, '_', '-' and '.', got " + in_quotes(name));
      s.name = name;
    });
  if (const auto d = top.get("description")) r.collect([&] { s.description = r.text(*d); });
  if (const auto rb = top.get("robot")) {
    s.robot_line = rb->line;
    // Empty when unreadable, so that the experiment's robot check stays quiet about it.
    if (!r.collect([&] { s.workcell.robot = read_robot(r, *rb); })) s.workcell.robot.clear();
  }
  if (const auto c = top.get("cameras")) {
    s.cameras_line = c->key_line > 0 ? c->key_line : c->line;
    r.collect([&] {
      const Fields cams = r.map(*c, {"stereo"});
      if (const auto st = cams.get("stereo")) s.workcell.camera = read_stereo(r, *st, s.camera_keys);
    });
  }
  if (const auto sc = top.get("scene")) r.collect([&] { s.workcell.scene = read_scene(r, *sc, s.warnings); });
  if (const auto from = top.get("scene_from"))
    r.collect([&] {
      // Another scenario's scene, so that several experiments (random grasping,
      // the reflex) run on one scene definition.
      if (top.has("scene")) r.fail(*from, "give either `scene` or `scene_from`, not both");
      const std::string ref = r.text(*from);
      if (ref.empty()) r.fail(*from, "must name a scenario file");
      const std::filesystem::path other = (file.parent_path() / ref).lexically_normal();
      std::error_code ec;
      if (!std::filesystem::is_regular_file(other, ec))
        r.fail(*from, "no scenario file " + in_quotes(other.string()));
      if (depth >= 4) r.fail(*from, "scene_from chains deeper than 4 files (a cycle?)");
      std::vector<InputError> inner;
      const Scenario other_scenario = read_scenario_at_depth(other, depth + 1, inner);
      if (!inner.empty()) {
        // Name this file's line first (where the user looks), then each problem in the other.
        std::stable_sort(inner.begin(), inner.end(),
                         [](const InputError& a, const InputError& b) { return a.line < b.line; });
        for (const auto& e : inner) r.note(from->line, from->field, std::string("in ") + e.what());
        throw Reported{};
      }
      s.workcell.scene = other_scenario.workcell.scene;
      s.warnings.insert(s.warnings.end(), other_scenario.warnings.begin(), other_scenario.warnings.end());
      s.scene_from = other;
    });

  if (const auto p = top.get("params"))
    r.collect([&] {
      const Fields params = r.map(*p, {});
      for (const auto& [key, value] : params.entries())
        r.collect([&] {
          s.params[key] = read_param_value(r, value);
          s.param_lines[key] = value.key_line;
        });
    });

  if (const auto st = top.get("strategy")) r.collect([&] { s.strategy = read_strategy(r, *st); });

  if (const auto p = top.get("quick_params"))
    r.collect([&] {
      const Fields params = r.map(*p, {});
      for (const auto& [key, value] : params.entries())
        r.collect([&] {
          s.quick_params[key] = read_param_value(r, value);
          s.quick_param_lines[key] = value.key_line;
        });
    });

  bool trials_ok = true;
  if (const auto t = top.get("trials"))
    trials_ok = r.collect([&] { s.trials = static_cast<int>(r.integer(*t, 1, 100000)); });
  // quick_trials is bounded by trials only when trials could be read.
  if (const auto q = top.get("quick_trials"))
    r.collect([&] { s.quick_trials = static_cast<int>(r.integer(*q, 1, trials_ok ? s.trials : 100000)); });
  if (const auto sd = top.get("seed")) r.collect([&] { s.seed = r.seed(*sd); });
  if (const auto si = top.get("save_images")) r.collect([&] { s.save_images = r.boolean(*si); });

  if (const auto e = top.get("expect"))
    r.collect([&] {
      const Fields expect = r.map(*e, {});
      for (const auto& [metric, value] : expect.entries())
        r.collect([&] { s.expect.push_back(read_expectation(r, metric, value)); });
    });
  if (const auto e = top.get("quick_expect"))
    r.collect([&] {
      const Fields expect = r.map(*e, {});
      s.quick_expect.emplace();
      for (const auto& [metric, value] : expect.entries())
        r.collect([&] { s.quick_expect->push_back(read_expectation(r, metric, value)); });
    });
  return s;
}

}  // namespace

Scenario quick_variant(const Scenario& s) {
  Scenario q = s;
  for (const auto& [key, value] : s.quick_params) {
    q.params[key] = value;
    q.param_lines[key] = s.quick_param_lines.at(key);
  }
  if (s.quick_expect) q.expect = *s.quick_expect;
  q.trials = s.quick_trials ? *s.quick_trials : std::min(s.trials, 2);
  q.quick_trials.reset();
  q.is_quick_variant = true;
  return q;
}

}  // namespace oac::harness

namespace oac::harness {

std::string default_strategy_label(const StrategySpec& spec) {
  // A process or a file is better known by its script's or file's name than by its kind.
  if (spec.name == "external" && !spec.command.empty()) return std::filesystem::path(spec.command.back()).stem().string();
  if (spec.name == "grasps_file") {
    const auto it = spec.params.find("grasps_file");
    if (it != spec.params.end())
      if (const auto* path = std::get_if<std::string>(&it->second)) return std::filesystem::path(*path).stem().string();
  }
  return spec.name;
}

bool is_strategy_label(const std::string& label) { return is_plain_name(label); }

std::vector<LabelledStrategy> read_strategies_file(const std::filesystem::path& file, std::vector<InputError>& errors) {
  const std::string file_name = file.string();
  std::vector<LabelledStrategy> out;
  const auto read = read_yaml_documents(file, errors);
  if (!read) return out;
  const std::vector<YAML::Node>& documents = *read;
  if (documents.size() != 1 || documents[0].IsNull()) {
    errors.push_back(InputError(file_name, documents.size() > 1 ? line_of(documents[1], 0) : 0, "",
                                "a strategies file holds one YAML document with a `strategies:` list"));
    return out;
  }
  const Reader r(file_name, errors);
  const Item root{documents[0], "", line_of(documents[0], 1)};
  r.collect([&] {
    const Fields top = r.map(root, {"strategies"});
    const Item list = top.require("strategies");
    const std::vector<Item> items = r.list(list);
    if (items.empty()) r.fail(list, "must list at least one strategy");
    std::map<std::string, int> label_lines;
    for (const Item& item : items)
      r.collect([&] {
        const Fields block = r.map(item, {"label", "strategy"}, "a strategy block");
        LabelledStrategy ls;
        ls.line = item.line;
        ls.spec = read_strategy(r, block.require("strategy"));
        ls.spec.file = file;
        ls.label = default_strategy_label(ls.spec);
        int label_line = item.line;
        std::string label_field = item.field + ".label";
        if (const auto l = block.get("label")) {
          ls.label = r.text(*l);
          label_line = l->line;
        }
        if (!is_plain_name(ls.label))
          r.fail(label_line, label_field,
                 "a label may use only letters, digits, '_', '-' and '.' (it names the run folders), got " +
                     in_quotes(ls.label));
        const auto [first, inserted] = label_lines.emplace(ls.label, label_line);
        if (!inserted)
          r.fail(label_line, label_field,
                 "duplicate label " + in_quotes(ls.label) + " (first at line " + std::to_string(first->second) +
                     "); give each block a `label:` of its own");
        out.push_back(std::move(ls));
      });
  });
  return out;
}

}  // namespace oac::harness
