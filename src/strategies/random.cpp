#include "strategies/random.hpp"

#include "strategies/builtin.hpp"
#include "strategies/cycle_views.hpp"

namespace oac::strategies {

StrategyInfo RandomStrategy::info() const {
  // Version 2: the perceived contour points for the planner (version 1 gave
  // none, so under `scene_knowledge: perceived` it planned as if the scene
  // were empty).
  return StrategyInfo{.name = "random", .version = "2", .needs = {.images = true, .early_vision = true},
                      .picture_kind = ""};
}

// The trial's stream "random_grasps", as the random_grasp experiment drew
// its hypotheses before the strategy layer (the same numbers).
void RandomStrategy::begin_trial(const TrialStart& start) { rng_ = start.named_stream("random_grasps"); }

Proposal RandomStrategy::propose(const Observation& obs) {
  Proposal out;
  // The cycle plans against its first proposal's points (the reflex's region
  // of interest: outside it lie the robot's own arm and the background).
  if (obs.batch == 0 && obs.early_vision)
    out.perceived_points = perceived_contour_points(*obs.early_vision, grasp::RegionOfInterest{});
  out.grasps.reserve(static_cast<std::size_t>(p_.batch_size));
  // Not ranked: every score is 0, the cycle takes them as drawn.
  for (int k = 0; k < p_.batch_size; ++k) out.grasps.push_back(from_hypothesis(grasp::random_grasp(rng_, p_.random_grasps)));
  return out;
}

StrategyEntry random_strategy_entry() {
  return entry_with_params<RandomStrategyParams>(
      "random", "Random grasps in the thesis's box, orientation uniform on SO(3), mostly closing; the planner knows the scene as the pair's 3D contours.",
      "thesis [F] §7.2, Tables 7.17-7.21 (random column)",
      [](const RandomStrategyParams& p, const StrategySetup&) { return std::make_unique<RandomStrategy>(p); });
}

}  // namespace oac::strategies
