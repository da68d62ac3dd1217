#pragma once
// The exploration cycle of thesis §3.3 and §5.2: observe, ask the strategy
// for a ranked list of grasps, take from the top until `per_cycle` executable
// ones are found (valid, reachable, collision-free, with a path), execute them
// in turn; a success or an unstable grasp changes the scene, so it ends the
// cycle and the scene is observed again. The strategy (strategies/strategy.hpp)
// sees only its observations and the outcomes the robot sensed.
#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/choices.hpp"
#include "render/stereo_renderer.hpp"
#include "skills/grasp_attempt.hpp"
#include "strategies/strategy.hpp"

namespace oac::skills {

// The robot's knowledge of the objects for collision checking and planning:
// the true geometry (oracle), nothing, or what the strategy perceived (the
// thesis: 3D primitives as small cubes, Fig. 5.7; Proposal::perceived_points).
enum class SceneKnowledge { oracle, none, perceived };
inline constexpr std::array<Choice<SceneKnowledge>, 3> kSceneKnowledgeNames{
    {{"oracle", SceneKnowledge::oracle}, {"none", SceneKnowledge::none}, {"perceived", SceneKnowledge::perceived}}};

// Thesis Table 7.1, per cycle, and what the strategy cost.
struct CycleCounts {
  int generated = 0, processed = 0, accepted = 0, unreachable = 0, in_collision = 0, no_path = 0;
  int invalid = 0;                      // proposed grasps that cannot be a grasp (strategies::invalid_grasp_reason)
  std::vector<std::string> invalid_reasons;  // the first few, with their rank
  double strategy_wall_ms = 0;          // the strategy's own time (propose and accepted), apart from planning and physics
  nlohmann::json to_json() const;
};

struct ExplorationSettings {
  int max_attempts = 30;          // thesis §7.2
  int per_cycle = 5;              // thesis §7: "The maximal number of grasping attempts ... in one exploration cycle is 5"
  int max_processed_per_cycle = 3000;
  int max_cycles = 100;
  // More grasps than this in one answer is a strategy error (ours: the
  // random baseline draws 200 at a time, the reflex a few hundred per cycle).
  int max_proposal_size = 100000;
  SceneKnowledge knowledge = SceneKnowledge::oracle;
  // [A] §9 tested every hypothesis on the scene as it was: after each attempt
  // the objects go back to their poses at the start (a lab resetting the
  // scene), and a success does not end the cycle.
  bool reset_scene_after_attempt = false;
  AttemptSettings attempt;
};

struct ExplorationResult {
  strategies::StrategyInfo strategy;
  std::vector<AttemptResult> attempts;
  double limit_force = 15.0;      // the detector's L_force and L_torque in this run,
  double limit_torque = 0.5;      // against which the margins are reported
  std::vector<CycleCounts> cycles;
  std::vector<std::string> images;         // the strategy's cycle pictures, relative to the run folder
  strategies::StrategyReport report;       // the strategy's own metrics and details (end_trial)
  // Non-empty when the strategy misbehaved (strategies::StrategyError): what
  // it did. The attempts before it are kept.
  std::string strategy_error;
  // Per-scene metrics named as issue 3 asks (attempts, successful, ...).
  std::map<std::string, double> metrics() const;
  nlohmann::json to_json() const;
};

// Scoring beside the strategy (never seen by it): called at each cycle's
// start with the trial, the cycle and the pair as rendered, depth included,
// before the strategy proposes (e.g. the true circles of the first look).
using CycleScorer = std::function<void(harness::TrialContext& ctx, int cycle, const render::StereoFrame& frame,
                                       const render::StereoCalibration& calib)>;

// The exploration cycle of the trial `ctx` with its robot (which drives
// ctx.stepper) and a strategy: begin_trial, the cycles, end_trial.
ExplorationResult explore(harness::TrialContext& ctx, RobotSession& robot, strategies::Strategy& strategy,
                          const ExplorationSettings& s, const robot::CollisionWorld& cell, Rng& sensor_noise,
                          const CycleScorer& scorer = {});

// Drops the trial's randomised objects and lets physics settle them, the arm
// at home under the robot's control.
void settle_scene(harness::TrialContext& ctx, RobotSession& robot, double max_seconds = 4.0);

}  // namespace oac::skills
