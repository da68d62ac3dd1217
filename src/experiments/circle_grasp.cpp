// `circle_grasp` ([B], Başeski et al.; deliverable §3.1): the brim grasp
// strategy (strategies/circle_brim.hpp) through the exploration cycle, its
// parameters written flat in the scenario as the shipped scenarios always
// have (the same as `experiment: grasp` with `strategy: circle_brim`). The
// first look's circles are scored against the scene's true circles beside
// the strategy (strategy_scoring.hpp; it never sees them).

#include "experiments/experiments.hpp"
#include "experiments/grasp_params.hpp"
#include "experiments/strategy_scoring.hpp"
#include "strategies/circle_brim.hpp"

namespace oac::experiments {

namespace {

// The exploration group (the planner knows what the robot perceived), the
// strategy's parameters, and the approach until touch of the brim grasp.
struct CircleGraspParams {
  ExplorationParams exploring = perceiving_exploration_params();
  strategies::CircleBrimStrategyParams circle;

  template <class Visitor>
  void visit(Visitor& v) {
    exploring.visit(v);
    circle.visit(v);
    visit_touch_params(v, exploring.exploration.attempt);
  }
};

harness::TrialResult run_circle_grasp(harness::TrialContext& ctx, const CircleGraspParams& p) {
  strategies::CircleBrimStrategy strategy(p.circle);
  return explore_trial(ctx, p.exploring, strategy);
}

}  // namespace

harness::Experiment circle_grasp_experiment() {
  harness::Experiment e;
  e.name = "circle_grasp";
  e.description = "3D circles from the stereo pair ([B]) and brim grasps on them, tried through the exploration cycle.";
  e.source = "[B] Başeski et al. 2008, §2-3; deliverable §3.1";
  harness::set_params<CircleGraspParams>(e);
  e.metrics = exploration_metric_names();
  for (const harness::MetricDecl& m : strategies::circle_brim_metric_decls()) e.metrics.push_back(m);
  for (const harness::MetricDecl& m : circle_scoring_metric_decls()) e.metrics.push_back(m);
  e.run_trial = harness::with_params<CircleGraspParams>(run_circle_grasp);
  e.default_camera = grasping_camera_rig();
  e.diagnose = diagnose_exploration_run;
  return e;
}

}  // namespace oac::experiments
