#include "strategies/random.hpp"

#include "strategies/builtin.hpp"

namespace oac::strategies {

StrategyInfo RandomStrategy::info() const {
  return StrategyInfo{.name = "random", .version = "1", .needs = {.images = false}, .picture_kind = ""};
}

// The trial's stream "random_grasps", as the random_grasp experiment drew
// its hypotheses before the strategy layer (the same numbers).
void RandomStrategy::begin_trial(const TrialStart& start) { rng_ = start.named_stream("random_grasps"); }

Proposal RandomStrategy::propose(const Observation&) {
  Proposal out;
  out.grasps.reserve(static_cast<std::size_t>(p_.batch_size));
  // Not ranked: every score is 0, the cycle takes them as drawn.
  for (int k = 0; k < p_.batch_size; ++k) out.grasps.push_back(from_hypothesis(grasp::random_grasp(rng_, p_.random_grasps)));
  return out;
}

StrategyEntry random_strategy_entry() {
  return entry_with_params<RandomStrategyParams>(
      "random", "Random grasps in the thesis's box, orientation uniform on SO(3), mostly closing; blind to the scene.",
      "thesis [F] §7.2, Tables 7.17-7.21 (random column)",
      [](const RandomStrategyParams& p, const StrategySetup&) { return std::make_unique<RandomStrategy>(p); });
}

}  // namespace oac::strategies
