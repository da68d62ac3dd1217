#pragma once
// A run's summary.json from its trial records: per-metric statistics over the
// trials that ended ok, each expectation with its bound, value and pass, the
// experiment's totals and the warnings naming why work did not happen.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <vector>

#include "harness/experiment.hpp"
#include "harness/scenario.hpp"

namespace oac::harness {

// Aggregates trial records (trials.jsonl lines) into a summary (exposed for
// merge and tests), with the experiment's totals and the run's warnings
// (RunDiagnosis).
nlohmann::json summarise(const Scenario& s, const Experiment& e, const Params& params, std::uint64_t seed,
                         const std::vector<nlohmann::json>& trials, double wall_seconds);

}  // namespace oac::harness
