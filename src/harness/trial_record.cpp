#include "harness/trial_record.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace oac::harness {

using nlohmann::json;

namespace {

constexpr std::array<std::pair<TrialStatus, std::string_view>, 6> kStatusNames{{
    {TrialStatus::ok, "ok"},
    {TrialStatus::sim_error, "sim_error"},
    {TrialStatus::failed, "failed"},
    {TrialStatus::skipped, "skipped"},
    {TrialStatus::error, "error"},
    {TrialStatus::strategy_error, "strategy_error"},
}};

const json& required(const json& line, const char* key) {
  if (!line.is_object() || !line.contains(key)) throw std::runtime_error(std::string("trial record without \"") + key + "\"");
  return line[key];
}

}  // namespace

std::string_view to_string(TrialStatus status) {
  for (const auto& [s, name] : kStatusNames)
    if (s == status) return name;
  throw std::logic_error("TrialStatus without a name");
}

bool trial_errored(TrialStatus status) {
  return status == TrialStatus::sim_error || status == TrialStatus::error || status == TrialStatus::strategy_error;
}

bool trial_errored(std::string_view status_text) {
  const auto status = trial_status_from_string(status_text);
  return status && trial_errored(*status);
}

std::optional<TrialStatus> trial_status_from_string(std::string_view text) {
  for (const auto& [s, name] : kStatusNames)
    if (name == text) return s;
  return std::nullopt;
}

json to_json(const TrialRecord& r) {
  // nlohmann's object keeps its keys sorted, so the text does not depend on
  // the order they are set in here.
  json line{{"trial", r.index},       {"seed", r.seed},       {"status", std::string(to_string(r.status))},
            {"metrics", r.metrics},   {"details", r.details}, {"events", r.events},
            {"images", r.images},     {"sim_seconds", r.sim_seconds}, {"wall_seconds", r.wall_seconds}};
  if (!r.message.empty()) line["message"] = r.message;
  return line;
}

TrialRecord trial_record_from_json(const json& line) {
  TrialRecord r;
  r.index = required(line, "trial").get<int>();
  r.seed = required(line, "seed").get<std::uint64_t>();
  const std::string status = required(line, "status").get<std::string>();
  const auto parsed = trial_status_from_string(status);
  if (!parsed) throw std::runtime_error("trial record with unknown status \"" + status + "\"");
  r.status = *parsed;
  if (line.contains("message")) r.message = line["message"].get<std::string>();
  if (line.contains("metrics"))
    for (const auto& [name, v] : line["metrics"].items())
      // A NaN metric was written as null (JSON has no NaN).
      r.metrics[name] = v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
  if (line.contains("details")) r.details = line["details"];
  if (line.contains("events")) r.events = line["events"].get<std::vector<json>>();
  if (line.contains("images")) r.images = line["images"].get<std::vector<std::string>>();
  r.sim_seconds = line.value("sim_seconds", 0.0);
  r.wall_seconds = line.value("wall_seconds", 0.0);
  return r;
}

}  // namespace oac::harness
