#pragma once
// The trials of one worker thread, made the way run_scenario makes them: one
// mjData for all of them, reset before each; each trial's engine seeded from
// (run seed, index); the images folder of the first trials of a scenario that
// saves images; and the worker's cache. The runner makes its trials here, and
// so does a test or a benchmark that drives a trial's parts itself, so no
// trial context is put together by hand.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>

#include "core/rng.hpp"
#include "harness/experiment.hpp"
#include "harness/scenario.hpp"
#include "sim/world.hpp"

namespace oac::harness {

class TrialWorker {
 public:
  // `run_dir`: the run's folder, where the images of a scenario with
  // save_images go (RUN_DIR/images; empty: no images are kept). The scenario,
  // the parameters and the workcell must outlive the worker.
  TrialWorker(const Scenario& scenario, const Params& params, const sim::Workcell& workcell, std::uint64_t run_seed,
              std::filesystem::path run_dir = {});
  TrialWorker(const TrialWorker&) = delete;
  TrialWorker& operator=(const TrialWorker&) = delete;

  // Trial `index`, ready to run: the data reset (the same initial state for
  // every trial, without reallocating MuJoCo's constraint arena each time),
  // the engine Rng(trial_seed(run_seed, index)), the images folder made when
  // the trial keeps images, no step observers. Valid until the next call.
  TrialContext& begin_trial(int index);

  mjData* data() const { return data_.get(); }

  // The trials of a scenario that save images when it asks for them (the
  // first ones: a run of many trials would otherwise fill the disk).
  static constexpr int kTrialsWithImages = 3;

 private:
  const Scenario& scenario_;
  const Params& params_;
  const sim::Workcell& workcell_;
  std::uint64_t run_seed_;
  std::filesystem::path run_dir_;
  sim::DataPtr data_;
  WorkerCache cache_;  // after data_: its renderer goes before the data it drew
  std::optional<Rng> rng_;
  std::unique_ptr<TrialContext> trial_;  // last: it refers to everything above
};

}  // namespace oac::harness
