// `random_grasp` (thesis §7.2): the baseline whose grasps do not look. Random
// TCP poses in the thesis's box, random orientation, mostly closing grasps,
// filtered by the same reachability and collision rules as the reflex (the
// planner against the pair's perceived 3D contours), executed through the
// same exploration cycle until `attempts` grasps were tried.
#include "experiments/random_grasp.hpp"

#include "experiments/experiments.hpp"

namespace oac::experiments {

namespace {

harness::TrialResult run_random_grasp(harness::TrialContext& ctx, const RandomGraspExperimentParams& p) {
  strategies::RandomStrategy strategy(p.strategy);
  return explore_trial(ctx, p.exploring, strategy);
}

}  // namespace

harness::Experiment random_grasp_experiment() {
  harness::Experiment e;
  e.name = "random_grasp";
  e.description = "Random grasps in the thesis's box, filtered by reachability and collision, through the exploration cycle.";
  e.source = "thesis [F] §7.2, Tables 7.17-7.21 (random column)";
  harness::set_params<RandomGraspExperimentParams>(e);
  e.metrics = exploration_metric_names();
  e.run_trial = harness::with_params<RandomGraspExperimentParams>(run_random_grasp);
  e.default_camera = grasping_camera_rig();
  e.diagnose = diagnose_exploration_run;
  return e;
}

}  // namespace oac::experiments
