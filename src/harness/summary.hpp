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

// The run's exit code from its summary: 0 when every expectation passes and
// no trial errored (trial_errored: a divergence, an exception, a strategy
// that misbehaved), else 1. The errored trials' records are kept all the same.
int run_exit_code(const nlohmann::json& summary);

}  // namespace oac::harness
