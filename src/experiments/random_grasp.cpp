// `random_grasp` (thesis §7.2): the baseline without vision. Random TCP poses
// in the thesis's box, random orientation, mostly closing grasps, filtered by
// the same reachability and collision rules as the reflex, executed through
// the same exploration cycle until `attempts` grasps were tried.
#include "experiments/experiments.hpp"
#include "experiments/grasp_params.hpp"
#include "grasp/random_grasps.hpp"

namespace oac::experiments {

namespace {

using harness::ParamKind;

harness::TrialResult run_random_grasp(harness::TrialContext& ctx) {
  const auto& p = ctx.params;
  RobotSession robot(ctx.stepper, robot::kHome);
  Rng sensor_noise(ctx.seed, "ft_noise");
  ExplorationSettings settings = exploration_settings(p);
  settings.attempt.detector = prepare_grasping(ctx, robot, p, sensor_noise);

  grasp::RandomGraspParams rp;
  rp.closing_share = p.num("closing_share");
  const int batch_size = p.integer("batch_size");
  Rng hypotheses(ctx.seed, "random_grasps");
  Strategy strategy;
  strategy.name = "random";
  strategy.propose = [&](harness::TrialContext&, int, int) {
    std::vector<grasp::GraspHypothesis> out;
    for (int k = 0; k < batch_size; ++k) out.push_back(grasp::random_grasp(hypotheses, rp));
    return out;  // not ranked: every score is 0
  };
  const robot::CollisionWorld cell = cell_collision_world(ctx, p);
  const auto before = object_heights(ctx.workcell, ctx.data);
  const auto result = explore(ctx, robot, strategy, settings, cell, sensor_noise);

  return exploration_trial_result(ctx, robot, result, before);
}

}  // namespace

harness::Experiment random_grasp_experiment() {
  harness::Experiment e;
  e.name = "random_grasp";
  e.description = "Random grasps in the thesis's box, filtered by reachability and collision, through the exploration cycle.";
  e.source = "thesis [F] §7.2, Tables 7.17-7.21 (random column)";
  e.params = exploration_param_decls();
  e.params.push_back({"closing_share", ParamKind::Number, 0.8,
                      "", "share of closing grasps",
                      "thesis ch. 7: \"majority ... by closing fingers\"; value ours", 0.0, 1.0, {}});
  e.params.push_back({"batch_size", ParamKind::Integer, 200.0,
                      "", "random hypotheses drawn at a time",
                      "ours", 1.0, 100000.0, {}});
  e.metrics = exploration_metric_names();
  e.run_trial = run_random_grasp;
  e.default_camera = grasping_camera_rig();
  e.diagnose = diagnose_exploration_run;
  return e;
}

}  // namespace oac::experiments
