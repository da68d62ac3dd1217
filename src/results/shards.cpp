#include "results/shards.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>

#include "core/paths.hpp"
#include "harness/runner.hpp"

namespace oac::results {

namespace fs = std::filesystem;
using harness::InputError;
using nlohmann::json;

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    s.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("trailing text");
    const std::string count = text.substr(slash + 1);
    s.count = std::stoi(count, &used);
    if (used != count.size()) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw InputError("", 0, "--shard", "expected K/N (e.g. 0/4), got '" + text + "'");
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count)
    throw InputError("", 0, "--shard", "K/N needs 0 <= K < N, got '" + text + "'");
  return s;
}

std::vector<harness::TrialRecord> read_trial_records(const fs::path& file) {
  std::vector<harness::TrialRecord> out;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) out.push_back(harness::trial_record_from_json(json::parse(line)));
  return out;
}

namespace {

json read_json(const fs::path& file) {
  if (!fs::exists(file)) throw InputError(file.string(), 0, "merge", "missing (did this shard finish?)");
  return json::parse(read_text_file(file));
}

void copy_tree(const fs::path& from, const fs::path& to) {
  if (!fs::exists(from)) return;
  fs::create_directories(to);
  fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
}

}  // namespace

MergeOutcome merge_shards(const std::vector<fs::path>& shard_dirs, const fs::path& out, const harness::Registry& registry,
                          const std::string& command_line) {
  if (shard_dirs.empty()) throw InputError("", 0, "merge", "no shard folders given");
  std::vector<json> summaries;
  for (const auto& d : shard_dirs) {
    json s = read_json(d / "summary.json");
    if (!s.contains("shard")) throw InputError((d / "summary.json").string(), 0, "shard", "not the output of run --shard");
    summaries.push_back(std::move(s));
  }
  const json& first = summaries.front();
  const int count = first["shard"]["count"].get<int>();
  const int total = first["shard"]["trials_total"].get<int>();
  std::set<int> shard_indices;
  for (std::size_t k = 0; k < summaries.size(); ++k) {
    const json& s = summaries[k];
    const std::string where = (shard_dirs[k] / "summary.json").string();
    for (const char* key : {"scenario", "scenario_file", "experiment", "seed", "params"})
      if (s[key] != first[key])
        throw InputError(where, 0, key, "differs from " + (shard_dirs[0] / "summary.json").string() + ": not shards of one run");
    if (s["shard"]["count"].get<int>() != count || s["shard"]["trials_total"].get<int>() != total)
      throw InputError(where, 0, "shard", "shard count or trial count differs from the first shard's");
    if (!shard_indices.insert(s["shard"]["index"].get<int>()).second)
      throw InputError(where, 0, "shard", "shard " + std::to_string(s["shard"]["index"].get<int>()) + " given twice");
  }
  if (static_cast<int>(shard_indices.size()) != count)
    throw InputError("", 0, "merge", "got " + std::to_string(shard_indices.size()) + " of " + std::to_string(count) + " shards");

  std::map<int, harness::TrialRecord> by_trial;
  double wall = 0;
  for (std::size_t k = 0; k < shard_dirs.size(); ++k) {
    wall += summaries[k]["timing"].value("wall_seconds", 0.0);
    for (auto& r : read_trial_records(shard_dirs[k] / "trials.jsonl")) {
      const int i = r.index;
      if (!by_trial.emplace(i, std::move(r)).second)
        throw InputError((shard_dirs[k] / "trials.jsonl").string(), 0, "trial", "trial " + std::to_string(i) + " in two shards");
    }
  }
  for (int i = 0; i < total; ++i)
    if (!by_trial.count(i)) throw InputError("", 0, "merge", "trial " + std::to_string(i) + " is in no shard");

  // The summary is recomputed, not added up, so it is exactly what one run of
  // all trials would have written: the scenario gives expectations and names.
  const fs::path scenario_file = first["scenario_file"].get<std::string>();
  harness::Scenario scenario = harness::load_scenario(scenario_file);
  harness::check_experiment_known(scenario, registry);
  const harness::Experiment* e = registry.find(scenario.experiment);
  if (e->name != first["experiment"].get<std::string>())
    throw InputError(scenario_file.string(), scenario.experiment_line, "experiment", "changed since the shards ran");
  const harness::Params params = harness::validate_against(scenario, *e);
  if (params.to_json() != first["params"])
    throw InputError(scenario_file.string(), 0, "params", "changed since the shards ran");

  std::vector<json> all;
  for (const auto& [i, r] : by_trial) all.push_back(harness::to_json(r));
  fs::create_directories(out);
  std::string text;
  for (const auto& t : all) text += t.dump() + "\n";
  write_file_atomic(out / "trials.jsonl", text);
  for (const auto& d : shard_dirs) copy_tree(d / "images", out / "images");
  if (fs::exists(shard_dirs[0] / "workcell.xml"))
    fs::copy_file(shard_dirs[0] / "workcell.xml", out / "workcell.xml", fs::copy_options::overwrite_existing);
  // The files the model's assets read, beside it (sim::kAssetFolder).
  copy_tree(shard_dirs[0] / sim::kAssetFolder, out / sim::kAssetFolder);

  MergeOutcome outcome;
  outcome.summary = harness::summarise(scenario, *e, params, first["seed"].get<std::uint64_t>(), all, wall);
  // timing.wall_seconds: the sum of the shards' (machine time spent, not elapsed).
  outcome.summary["command"] = command_line;
  json from = json::array();
  for (const auto& d : shard_dirs) from.push_back(d.string());
  outcome.summary["merged_from"] = from;
  write_file_atomic(out / "summary.json", outcome.summary.dump(2) + "\n");
  outcome.exit_code = harness::run_exit_code(outcome.summary);
  return outcome;
}

}  // namespace oac::results
