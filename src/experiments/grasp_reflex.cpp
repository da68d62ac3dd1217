// `grasp_reflex` ([A]; thesis [F] ch. 4, 5, 7): the early grasping reflex
// (strategies/reflex.hpp) through the exploration cycle, its parameters
// written flat in the scenario as the shipped scenarios always have. The same
// as `experiment: grasp` with `strategy: reflex`.
#include "experiments/experiments.hpp"
#include "experiments/grasp_params.hpp"
#include "strategies/reflex.hpp"

namespace oac::experiments {

namespace {

// The exploration group (the planner knows what the robot perceived) and
// the reflex's own parameters.
struct GraspReflexParams {
  ExplorationParams exploring = perceiving_exploration_params();
  strategies::ReflexStrategyParams reflex;

  template <class Visitor>
  void visit(Visitor& v) {
    exploring.visit(v);
    reflex.visit(v);
  }
};

harness::TrialResult run_grasp_reflex(harness::TrialContext& ctx, const GraspReflexParams& p) {
  strategies::ReflexStrategy strategy(p.reflex);
  return explore_trial(ctx, p.exploring, strategy);
}

}  // namespace

harness::Experiment grasp_reflex_experiment() {
  harness::Experiment e;
  e.name = "grasp_reflex";
  e.description =
      "The early grasping reflex: EGA hypotheses from the stereo pair's 3D contours, tried through the exploration cycle.";
  e.source = "[A] Aarno et al. 2007; thesis [F] ch. 4-5, §7.1-7.2, Tables 7.1-7.22";
  harness::set_params<GraspReflexParams>(e);
  e.metrics = exploration_metric_names();
  for (const harness::MetricDecl& m : strategies::reflex_metric_decls()) e.metrics.push_back(m);
  e.run_trial = harness::with_params<GraspReflexParams>(run_grasp_reflex);
  e.default_camera = grasping_camera_rig();
  e.diagnose = diagnose_exploration_run;
  return e;
}

}  // namespace oac::experiments
