#pragma once
// Parameters shared by the grasping experiments (thesis §5.2, ch. 6, §7),
// declared once so every grasping scenario names them the same way.
#include <vector>

#include "experiments/exploration.hpp"
#include "harness/experiment.hpp"

namespace oac::experiments {

std::vector<harness::ParamDecl> attempt_param_decls();
std::vector<harness::ParamDecl> exploration_param_decls();   // includes the attempt ones
AttemptSettings attempt_settings(const harness::Params& p);
ExplorationSettings exploration_settings(const harness::Params& p);

// Metric names of a scene (exploration) run.
std::vector<std::string> exploration_metric_names();

// The robot and the static cell as the planner models them (floor lowered by
// the `floor_lowering` parameter), without object knowledge.
robot::CollisionWorld cell_collision_world(const harness::TrialContext& ctx, const harness::Params& p);

// The trial's set-up common to grasping: settle the scene, calibrate the F/T
// dead load (thesis §6.2); returns the detector to arm.
CollisionDetector prepare_grasping(RobotSession& robot, const harness::Params& p, Rng& sensor_noise);

}  // namespace oac::experiments
