#pragma once
// Runs spread over machines (docs/cluster.md): `run --shard K/N` runs the
// trials i with i % N == K, each with its own seed trial_seed(seed, i);
// `merge` puts the shards' folders back together into the folder one run of
// all trials would have written.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "harness/experiment.hpp"
#include "harness/trial_record.hpp"

namespace oac::results {

struct Shard {
  int index = 0;
  int count = 1;
};

// Parses "K/N" (0 <= K < N). Throws harness::InputError (field --shard).
Shard parse_shard(const std::string& text);

struct MergeOutcome {
  int exit_code = 0;            // 0 all expectations hold, 1 one failed
  nlohmann::json summary;
};

// Merges the folders of the N shards of one run into `out`: trials.jsonl in
// trial order and summary.json recomputed by harness::summarise from the
// scenario file the shards ran (reloaded from their summary's scenario_file;
// its parameters must still equal the shards'), so both equal those of a
// single-machine run apart from the timing block and the command; also
// workcell.xml and the saved images. Throws harness::InputError when the
// folders are not exactly the N shards of one run (missing or duplicated
// shard or trial, different seed, scenario, parameters or trial count).
MergeOutcome merge_shards(const std::vector<std::filesystem::path>& shard_dirs, const std::filesystem::path& out,
                          const harness::Registry& registry, const std::string& command_line);

// Reads a trials.jsonl (complete lines only) through the one trial-line reader.
std::vector<harness::TrialRecord> read_trial_records(const std::filesystem::path& file);

}  // namespace oac::results
