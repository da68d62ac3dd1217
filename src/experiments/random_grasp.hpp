#pragma once
// The parameters of `random_grasp` (thesis §7.2), in a header because the
// grasp attempt benchmark (bench/bench_grasp_attempt.cpp) runs the
// experiment's trial step by step and reads them as the experiment does.
#include "experiments/grasp_params.hpp"
#include "strategies/random.hpp"

namespace oac::experiments {

// The exploration group and the random strategy's parameters, flat, as the
// shipped random_grasp scenarios write them.
// The planner knows the objects as the reflex's does, from the pair
// (scene_knowledge: perceived; thesis §7.2: "the same reachability and
// collisionfree requirements as in the case of grasping reflex").
struct RandomGraspExperimentParams {
  ExplorationParams exploring = perceiving_exploration_params();
  strategies::RandomStrategyParams strategy;

  template <class Visitor>
  void visit(Visitor& v) {
    exploring.visit(v);
    strategy.visit(v);
  }
};

}  // namespace oac::experiments
