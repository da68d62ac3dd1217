#pragma once
// Parameters shared by the grasping experiments (thesis §5.2, ch. 6, §7),
// declared once so every grasping scenario names them the same way: the
// attempt group (AttemptParams, for experiments that make single attempts)
// and the exploration group (ExplorationParams, the attempt group and the
// exploration cycle's counts), typed parameters (harness/typed_params.hpp).
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "skills/grasp_exploration.hpp"
#include "grasp/ega.hpp"
#include "harness/experiment.hpp"
#include "harness/typed_params.hpp"
#include "render/calibration.hpp"
#include "vision/primitives.hpp"

namespace oac::experiments {

// What the set-up around the grasp attempts takes, beside the attempt's own
// settings: the planner's floor and the F/T calibration (thesis §6.2, §7).
struct GraspingSetup {
  double floor_lowering = 0.01;      // m the collision model's floor lies below the true one
  int ft_calibration_samples = 200;  // F/T samples averaged per calibration orientation
};

// The attempt group's declarations, bound to where each value lives: one
// function, so that the single-attempt and the exploring experiments name
// them the same way and in the same order, while the values go straight into
// the library structs (AttemptSettings, and the exploration's knowledge).
template <class Visitor>
void visit_attempt_params(Visitor& v, skills::AttemptSettings& attempt, skills::SceneKnowledge& scene_knowledge,
                          GraspingSetup& setup) {
  v("L_force", attempt.detector.limit_force,
    {.unit = "N", .meaning = "total force collision limit of eq. 6.3", .source = "thesis §6.3", .min = 0.1,
     .max = 300.0});
  v("L_torque", attempt.detector.limit_torque,
    {.unit = "N m", .meaning = "total torque collision limit of eq. 6.3", .source = "thesis §6.3", .min = 0.001,
     .max = 15.0});
  v("approach_distance", attempt.approach_distance,
    {.unit = "m", .meaning = "approach pose back from the grasp along -Z_TCP", .source = "estimate", .min = 0.01,
     .max = 0.5});
  v("grip_force", attempt.grip_force,
    {.unit = "N", .meaning = "PG70 grip force limit (sum over both jaws)",
     .source = "Schunk PG70 data (docs/models.md)", .min = 1.0, .max = 400.0});
  v("free_speed_fraction", attempt.free_motion.speed_fraction,
    {.meaning = "fraction of nominal joint speed, home <-> approach", .source = "ours", .min = 0.01, .max = 1.0});
  v("free_acceleration", attempt.free_motion.max_acceleration,
    {.unit = "rad/s^2", .meaning = "joint acceleration, home <-> approach", .source = "ours", .min = 0.1,
     .max = 50.0});
  v("tool_speed_fraction", attempt.tool_motion.speed_fraction,
    {.meaning = "fraction of nominal joint speed, approach <-> grasp", .source = "ours", .min = 0.01, .max = 1.0});
  v("tool_acceleration", attempt.tool_motion.max_acceleration,
    {.unit = "rad/s^2", .meaning = "joint acceleration, approach <-> grasp", .source = "ours", .min = 0.1,
     .max = 50.0});
  v("pinch_delta_min", attempt.pinch_delta_min,
    {.unit = "m", .meaning = "Delta_min of [A] for the R_ft early failure",
     .source = "[A]; value ours ([A] names no value)", .min = 0.0, .max = 0.068});
  v("planner_iterations", attempt.planner_iterations,
    {.meaning = "RRT-Connect iterations per query (a count, so runs repeat)", .source = "ours", .min = 10.0,
     .max = 1000000.0});
  v("floor_lowering", setup.floor_lowering,
    {.unit = "m", .meaning = "the floor of the collision model is lowered by this", .source = "thesis §7",
     .min = 0.0, .max = 0.1});
  v("scene_knowledge", scene_knowledge,
    {.meaning = "what the planner knows of the objects: oracle (true geometry), none, or perceived (the 3D "
                "primitives a perceiving strategy saw, as small cubes)",
     .source = "thesis Fig. 5.7"},
    skills::kSceneKnowledgeNames);
  v("ft_calibration_samples", setup.ft_calibration_samples,
    {.meaning = "F/T samples averaged per calibration orientation", .source = "ours", .min = 1.0, .max = 100000.0});
  v("place_in_storage", attempt.place_in_storage,
    {.meaning = "put successfully grasped objects into the storage box", .source = "thesis ch. 5"});
}

// The attempt group, for experiments that make single attempts
// (scripted_grasp, ft_haptics, temporary_embodiment).
struct AttemptParams {
  skills::AttemptSettings attempt;
  skills::SceneKnowledge scene_knowledge = skills::SceneKnowledge::oracle;
  GraspingSetup setup;

  template <class Visitor>
  void visit(Visitor& v) {
    visit_attempt_params(v, attempt, scene_knowledge, setup);
  }
};

// The exploration group: the attempt group, then the counts of the
// exploration cycle (thesis §3.3, §7), for the exploring experiments.
// The approach until touch of a grasp that asks for it (the brim grasp of
// [B], grasp::GraspHypothesis::approach_until_touch), under the names
// circle_grasp gave them.
template <class Visitor>
void visit_touch_params(Visitor& v, skills::AttemptSettings& attempt) {
  v("brim_touch_force", attempt.touch_force,
    {.unit = "N", .meaning = "|F_d| on the straight approach that counts as a touch", .source = "ours: 1/5 of L_force",
     .min = 0.5, .max = 15.0});
  v("brim_touch_torque", attempt.touch_torque,
    {.unit = "N m", .meaning = "|T_d| that counts as a touch", .source = "ours: 1/5 of L_torque", .min = 0.02,
     .max = 0.5});
  v("brim_touch_backoff", attempt.touch_backoff,
    {.unit = "m", .meaning = "the fingers back off this far from where the touch stopped them", .source = "ours",
     .min = 0.0, .max = 0.01});
}

struct ExplorationParams {
  skills::ExplorationSettings exploration;
  GraspingSetup setup;

  template <class Visitor>
  void visit(Visitor& v) {
    visit_attempt_params(v, exploration.attempt, exploration.knowledge, setup);
    v("attempts", exploration.max_attempts,
      {.meaning = "grasp attempts per scene", .source = "thesis §7.2: 30", .min = 1.0, .max = 1000.0});
    v("per_cycle", exploration.per_cycle,
      {.meaning = "executable grasps per exploration cycle", .source = "thesis §7: 5", .min = 1.0, .max = 100.0});
    v("reset_scene_after_attempt", exploration.reset_scene_after_attempt,
      {.meaning = "put the objects back after every attempt and do not end the cycle on a success",
       .source = "[A] §9 tested every hypothesis on the same scene"});
  }
};

// The exploration group of a strategy that perceives the scene (the reflex,
// circles, boxes): by default the planner knows the objects only as the
// strategy perceived them (thesis Fig. 5.7).
inline ExplorationParams perceiving_exploration_params() {
  ExplorationParams p;
  p.exploration.knowledge = skills::SceneKnowledge::perceived;
  return p;
}

// Metric names of a scene (exploration) run.
std::vector<harness::MetricDecl> exploration_metric_names();

// The camera rig of the grasping experiments when a scenario gives no
// `cameras:`: the Bumblebee2 with the 43 deg lens about 1 m from the objects,
// as every shipped grasping scene places it (the thesis gives no pose).
sim::StereoCameraSpec grasping_camera_rig();

// What a run of an exploration experiment did (Experiment::diagnose): the
// totals of `attempts` and `successful`, and a warning naming the cause when
// trials made no grasp attempt, from their cycle counts (CycleCounts).
harness::RunDiagnosis diagnose_exploration_run(const std::vector<nlohmann::json>& trials);

// The same for scripted_grasp, whose trial makes one attempt when its grasp
// plans (details.plan_status "ok").
harness::RunDiagnosis diagnose_scripted_run(const std::vector<nlohmann::json>& trials);

// The robot and the static cell as the planner models them (floor lowered by
// `floor_lowering`), without object knowledge.
robot::CollisionWorld cell_collision_world(const harness::TrialContext& ctx, const GraspingSetup& setup);

// The trial's set-up common to grasping with its robot: settle the scene,
// calibrate the F/T dead load (thesis §6.2) into the detector the attempts arm.
void prepare_grasping(harness::TrialContext& ctx, skills::RobotSession& robot, const GraspingSetup& setup,
                      skills::FtCollisionDetector& detector, Rng& sensor_noise);


// The record every exploration experiment starts from: the exploration's
// metrics and details, the objects in storage and lifted (scoring only), the
// F/T events, and the trial's images (`cycle_images` first, then the after
// pictures).
// A grasping trial with `strategy`: the scene settled and the F/T sensor
// calibrated (prepare_grasping), the exploration cycle, its trial result,
// and the scoring beside the strategy (strategy_scoring.hpp).
harness::TrialResult explore_trial(harness::TrialContext& ctx, const ExplorationParams& exploring,
                                   strategies::Strategy& strategy);

harness::TrialResult exploration_trial_result(harness::TrialContext& ctx, const skills::RobotSession& robot,
                                              const skills::ExplorationResult& result, const std::vector<double>& heights_before,
                                              const std::vector<std::string>& cycle_images = {});

}  // namespace oac::experiments
