// `box_grasp` ([C] §IV-B on the robot; issue 6 "On the robot"): the
// box-face strategy (strategies/box_faces.hpp) through the exploration cycle,
// grasp attempt and outcome classes of the reflex and random grasping, its
// parameters written flat in the scenario as the shipped scenarios always have
// (the same as `experiment: grasp` with `strategy: box_faces`). The first
// look's clusters are scored against the true objects beside the strategy
// (strategy_scoring.hpp).
#include "experiments/experiments.hpp"
#include "experiments/grasp_params.hpp"
#include "experiments/strategy_scoring.hpp"
#include "strategies/box_faces.hpp"

namespace oac::experiments {

namespace {

// The exploration group (the planner knows the clusters' points) and the
// strategy's parameters.
struct BoxGraspExperimentParams {
  ExplorationParams exploring = perceiving_exploration_params();
  strategies::BoxFacesStrategyParams box;

  template <class Visitor>
  void visit(Visitor& v) {
    exploring.visit(v);
    box.visit(v);
  }

  void check(std::vector<harness::ParamProblem>& problems) const { box.check(problems); }
};

harness::TrialResult run_box_grasp(harness::TrialContext& ctx, const BoxGraspExperimentParams& p) {
  strategies::BoxFacesStrategy strategy(p.box);
  return explore_trial(ctx, p.exploring, strategy);
}

}  // namespace

harness::Experiment box_grasp_experiment() {
  harness::Experiment e;
  e.name = "box_grasp";
  e.description =
      "Box-face grasps with the PG70 on the box decomposition of dense-stereo clusters, tried through the exploration cycle.";
  e.source = "[C] Huebner et al. 2008, §III, §IV-B (box grasps), Fig. 5(j) (stereo input); adapted to the PG70 on the RX60 (docs/boxes.md)";
  harness::set_params<BoxGraspExperimentParams>(e);
  e.metrics = exploration_metric_names();
  e.metrics.push_back({"success_rate", "", "share of the executed attempts that were successful (0 without attempts)"});
  for (const harness::MetricDecl& m : strategies::box_faces_metric_decls()) e.metrics.push_back(m);
  for (const harness::MetricDecl& m : box_scoring_metric_decls()) e.metrics.push_back(m);
  e.run_trial = harness::with_params<BoxGraspExperimentParams>(run_box_grasp);
  e.default_camera = grasping_camera_rig();
  e.diagnose = diagnose_exploration_run;
  return e;
}

}  // namespace oac::experiments
