// `circle_grasp` ([B], Başeski et al.; deliverable §3.1): the brim grasp
// strategy (strategies/circle_brim.hpp) through the exploration cycle, its
// parameters written flat in the scenario as the shipped scenarios always
// have (the same as `experiment: grasp` with `strategy: circle_brim`). The
// first look's circles are scored here against the scene's true circles
// (scoring only: the strategy never sees them).
#include <algorithm>

#include "core/numeric.hpp"
#include "experiments/experiments.hpp"
#include "experiments/grasp_params.hpp"
#include "experiments/strategy_scoring.hpp"
#include "scoring/circle_scoring.hpp"
#include "scoring/object_truth.hpp"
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
  skills::RobotSession robot(ctx.stepper, robot::kHome);
  Rng sensor_noise(ctx.seed, "ft_noise");
  skills::ExplorationSettings settings = p.exploring.exploration;
  prepare_grasping(ctx, robot, p.exploring.setup, settings.attempt.detector, sensor_noise);

  strategies::CircleBrimStrategy strategy(p.circle);
  CircleFirstLookScorer scorer;
  const robot::CollisionWorld cell = cell_collision_world(ctx, p.exploring.setup);
  const auto before = scoring::object_heights(ctx.workcell, ctx.data);
  const auto result = skills::explore(ctx, robot, strategy, settings, cell, sensor_noise, scorer.scorer());
  harness::TrialResult r = exploration_trial_result(ctx, robot, result, before);
  scorer.score(strategy, result, r);
  return r;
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
