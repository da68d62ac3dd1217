#include "harness/trial_worker.hpp"

#include <utility>

namespace oac::harness {

TrialWorker::TrialWorker(const Scenario& scenario, const Params& params, const sim::Workcell& workcell,
                         std::uint64_t run_seed, std::filesystem::path run_dir)
    : scenario_(scenario),
      params_(params),
      workcell_(workcell),
      run_seed_(run_seed),
      run_dir_(std::move(run_dir)),
      data_(sim::make_data(workcell.model.get())) {}

TrialContext& TrialWorker::begin_trial(int index) {
  trial_.reset();
  const std::uint64_t seed = trial_seed(run_seed_, static_cast<std::uint64_t>(index));
  rng_.emplace(seed);
  mj_resetData(workcell_.model.get(), data_.get());
  std::filesystem::path image_dir;
  if (scenario_.save_images && index < kTrialsWithImages && !run_dir_.empty()) image_dir = run_dir_ / "images";
  trial_.reset(new TrialContext(scenario_, params_, workcell_, data_.get(), index, seed, *rng_, image_dir, run_dir_,
                                cache_));
  if (!image_dir.empty()) std::filesystem::create_directories(image_dir);
  return *trial_;
}

}  // namespace oac::harness
