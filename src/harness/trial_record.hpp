#pragma once
// One line of trials.jsonl as a type: what a finished trial leaves behind.
// to_json and trial_record_from_json are the only places that know the line's
// keys, so a writer and its readers cannot drift apart.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace oac::harness {

// How a trial ended. The JSON text of each is its enumerator's name.
enum class TrialStatus {
  ok,         // ran to the end; its metrics count in the summary
  sim_error,  // the simulation diverged (sim::SimDivergence)
  failed,     // the experiment says the trial could not do its work
  skipped,    // the experiment chose not to run it
  error,      // a runtime error other than divergence
  // The grasp strategy misbehaved (crashed, hung, broke its protocol, answered
  // what is not a grasp list; strategies::StrategyError): the message names
  // the strategy and what it did. The run goes on.
  strategy_error,
};

std::string_view to_string(TrialStatus status);
// A trial that errored: it diverged, threw, or its strategy misbehaved. Such
// a trial keeps its record but makes the run exit 1 (its results are not
// whole); `failed` and `skipped` are the experiment's own verdicts.
bool trial_errored(TrialStatus status);
bool trial_errored(std::string_view status_text);
// nullopt for a text that names no status.
std::optional<TrialStatus> trial_status_from_string(std::string_view text);

struct TrialRecord {
  int index = -1;                           // "trial"
  std::uint64_t seed = 0;                   // trial_seed(run seed, index)
  TrialStatus status = TrialStatus::ok;
  std::string message;                      // written only when not empty
  std::map<std::string, double> metrics;    // NaN is written as null and read back as NaN
  nlohmann::json details = nlohmann::json::object();
  std::vector<nlohmann::json> events;
  std::vector<std::string> images;          // relative to the run folder
  double sim_seconds = 0;
  double wall_seconds = 0;
};

nlohmann::json to_json(const TrialRecord& record);
// Throws std::runtime_error naming the key when a line is not a trial record.
TrialRecord trial_record_from_json(const nlohmann::json& line);

}  // namespace oac::harness
