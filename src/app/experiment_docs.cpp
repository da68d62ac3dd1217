#include "app/experiment_docs.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/text.hpp"

namespace oac::app {

namespace {

// Shortest round-trip text of a number, as the validation messages print it
// (num_text), but whole numbers in full (100000, not 1e+05: as one would write
// them in a scenario).
std::string num_text_whole_in_full(double v) {
  if (!(v == std::floor(v) && std::abs(v) < 1e15)) return num_text(v);
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed);
  return std::string(buf.data(), r.ptr);
}

const char* kind_word(harness::ParamKind k) {
  switch (k) {
    case harness::ParamKind::Number: return "number";
    case harness::ParamKind::Integer: return "integer";
    case harness::ParamKind::Bool: return "bool";
    case harness::ParamKind::String: return "string";
  }
  return "?";
}

// As it would be written in a scenario file.
std::string default_text(const harness::ParamValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return num_text_whole_in_full(*d);
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  const auto& s = std::get<std::string>(v);
  return s.empty() ? "\"\"" : s;
}

// "[0.1, 300]", "one of a, b, c", or "" when anything of the kind goes.
std::string allowed_text(const harness::ParamDecl& p) {
  if (!p.choices.empty()) {
    std::vector<std::string> shown;
    for (const auto& c : p.choices) shown.push_back(c.empty() ? "\"\"" : c);
    return std::string("one of ").append(join(shown));
  }
  if (!p.min && !p.max) return "";
  const std::string low = p.min ? num_text_whole_in_full(*p.min) : "-inf";
  const std::string high = p.max ? num_text_whole_in_full(*p.max) : "inf";
  return std::string("[").append(low).append(", ").append(high).append("]");
}

const std::vector<std::string>& robots_of(const harness::Experiment& e) {
  return e.robots.empty() ? harness::kArmRobots : e.robots;
}

// A markdown table cell: a '|' would end the cell, a line break the row.
std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

std::string code(const std::string& s) { return s.empty() ? "" : "`" + s + "`"; }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const auto nl = text.find('\n', pos);
    lines.push_back(text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos));
    if (nl == std::string::npos) break;
    pos = nl + 1;
  }
  return lines;
}

}  // namespace

namespace {

// The parameter and metric lists of a listing; `where` says where the
// parameters are written in a scenario file.
std::string lists_text(const std::vector<harness::ParamDecl>& params, const std::vector<harness::MetricDecl>& metrics,
                       const std::string& where) {
  std::string out;
  out += "\nParameters (" + where + "; the defaults are the source's values where it gives them):\n";
  if (params.empty()) out += "  (none)\n";
  std::size_t width = 0;
  for (const auto& p : params) width = std::max(width, p.name.size());
  for (const auto& p : params) {
    std::string head = "  " + p.name + std::string(width - p.name.size(), ' ') + "  " + kind_word(p.kind) +
                       ", default " + default_text(p.default_value) + (p.unit.empty() ? "" : " " + p.unit);
    if (const std::string allowed = allowed_text(p); !allowed.empty())
      head += ", " + allowed + (p.unit.empty() || !p.choices.empty() ? "" : " " + p.unit);
    head += "; source: " + p.source;
    out += head + "\n" + std::string(width + 4, ' ') + p.meaning + "\n";
  }

  out += "\nMetrics (trials.jsonl, summary.json; the names `expect:` bounds):\n";
  if (metrics.empty()) out += "  (none)\n";
  width = 0;
  for (const auto& m : metrics) width = std::max(width, m.name.size());
  for (const auto& m : metrics) {
    std::string line = "  " + m.name;
    if (!m.unit.empty() || !m.meaning.empty()) {
      line += std::string(width - m.name.size(), ' ') + "  " + (m.unit.empty() ? std::string("-") : m.unit);
      if (!m.meaning.empty()) line += "  " + m.meaning;
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace

std::string experiment_listing(const harness::Experiment& e) {
  std::string out = e.name + ": " + e.description + "\n";
  out += "Source: " + e.source + "\n";
  out += "Robots: " + join(robots_of(e)) + "\n";
  return out + lists_text(e.params, e.metrics, "`params:` of a scenario file");
}

std::string strategy_listing(const strategies::StrategyEntry& e) {
  std::string out = "strategy " + e.name + ": " + e.description + "\n";
  out += "Source: " + e.source + "\n";
  return out + lists_text(e.params, e.metrics, "under `strategy:` of a `grasp` scenario, docs/strategies.md");
}

namespace {

// The parameter and metric tables of a section (an experiment's or a strategy's).
std::string tables_markdown(const std::vector<harness::ParamDecl>& params, const std::vector<harness::MetricDecl>& metrics) {
  std::string out;
  if (params.empty()) {
    out += "No parameters.\n\n";
  } else {
    out += "| parameter | type | default | range or choices | unit | meaning | source |\n";
    out += "|---|---|---|---|---|---|---|\n";
    for (const auto& p : params)
      out += "| " + code(p.name) + " | " + kind_word(p.kind) + " | " + cell(code(default_text(p.default_value))) + " | " +
             cell(allowed_text(p)) + " | " + cell(p.unit) + " | " + cell(p.meaning) + " | " + cell(p.source) + " |\n";
    out += "\n";
  }

  if (metrics.empty()) {
    out += "No metrics.\n";
  } else {
    out += "| metric | unit | meaning |\n";
    out += "|---|---|---|\n";
    for (const auto& m : metrics) out += "| " + code(m.name) + " | " + cell(m.unit) + " | " + cell(m.meaning) + " |\n";
  }
  return out;
}

}  // namespace

std::string experiment_markdown(const harness::Experiment& e) {
  std::string out = "### `" + e.name + "`\n\n";
  out += e.description + "\n\n";
  out += "Source: " + e.source + ". Robots: " + join(robots_of(e)) + ".\n\n";
  return out + tables_markdown(e.params, e.metrics);
}

std::string experiments_markdown(const harness::Registry& registry) {
  std::string out;
  for (const auto& e : registry.all()) {
    if (!out.empty()) out += "\n";
    out += experiment_markdown(e);
  }
  return out;
}

std::string strategy_markdown(const strategies::StrategyEntry& e) {
  std::string out = "### strategy `" + e.name + "`\n\n";
  out += e.description + "\n\n";
  out += "Source: " + e.source + ". Its parameters go under `strategy:` (docs/strategies.md); its metrics are the "
         "`grasp` experiment's.\n\n";
  return out + tables_markdown(e.params, e.metrics);
}

std::string generated_scenarios_part(const harness::Registry& experiments, const strategies::StrategyRegistry& strategies) {
  std::string out = experiments_markdown(experiments);
  for (const auto& e : strategies.all()) {
    out += "\n";
    out += strategy_markdown(e);
  }
  return out;
}

std::string with_generated_part(const std::string& text, const std::string& generated, const std::string& file) {
  const std::vector<std::string> lines = lines_of(text);
  int begin = 0, end = 0;  // 1-based lines of the markers
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line = static_cast<int>(i) + 1;
    if (lines[i] == kGeneratedBegin) {
      if (begin) throw harness::InputError(file, line, "", "a second begin marker (the first is at line " +
                                                               std::to_string(begin) + ")");
      begin = line;
    } else if (lines[i] == kGeneratedEnd) {
      if (!begin) throw harness::InputError(file, line, "", "end marker before the begin marker");
      if (end) throw harness::InputError(file, line, "", "a second end marker");
      end = line;
    }
  }
  if (!begin) throw harness::InputError(file, 0, "", std::string("no begin marker line: ") + kGeneratedBegin);
  if (!end) throw harness::InputError(file, begin, "", std::string("no end marker line after it: ") + kGeneratedEnd);

  std::string out;
  for (int i = 0; i < begin; ++i) out += lines[static_cast<std::size_t>(i)] + "\n";
  out += "\n" + generated + "\n";
  for (std::size_t i = static_cast<std::size_t>(end) - 1; i < lines.size(); ++i) out += lines[i] + "\n";
  return out;
}

int first_difference(const std::string& a, const std::string& b) {
  if (a == b) return 0;
  const auto la = lines_of(a), lb = lines_of(b);
  const std::size_t n = std::min(la.size(), lb.size());
  for (std::size_t i = 0; i < n; ++i)
    if (la[i] != lb[i]) return static_cast<int>(i) + 1;
  return static_cast<int>(n) + 1;
}

}  // namespace oac::app
