#pragma once
// The exploration cycle of thesis §3.3 and §5.2: perceive, generate
// hypotheses, rank them, take from the top until `per_cycle` executable ones
// are found (reachable, collision-free, with a path), execute them in turn; a
// success or an unstable grasp changes the scene, so it ends the cycle and the
// scene is perceived again.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "core/choices.hpp"
#include "experiments/grasp_attempt.hpp"

namespace oac::experiments {

// A source of grasp hypotheses for one cycle. `propose` is called again with
// the next batch number when the list runs out before enough executable ones
// were found (a strategy that has no more returns an empty list).
struct Strategy {
  std::string name;
  // Optional: looks at the scene at the start of every cycle, before `propose`,
  // and returns the 3D points it perceived (robot base frame), which are the
  // robot's object knowledge under SceneKnowledge::perceived.
  std::function<std::vector<Eigen::Vector3d>(harness::TrialContext& ctx, int cycle)> perceive;
  // Optional, under SceneKnowledge::perceived: the points of the last
  // `perceive` split per object (their union is what it returned). A
  // hypothesis with a target_object is then checked against the other
  // objects' points only, as scripted_grasp leaves the grasped object out of
  // its oracle world: the fingers are meant to touch it.
  std::function<std::vector<std::vector<Eigen::Vector3d>>()> perceived_objects;
  std::function<std::vector<grasp::GraspHypothesis>(harness::TrialContext& ctx, int cycle, int batch)> propose;
  // Optional: told which hypotheses of the cycle were accepted for execution
  // (e.g. to draw them into the cycle's picture).
  std::function<void(harness::TrialContext& ctx, int cycle, const std::vector<grasp::GraspHypothesis>& accepted)>
      accepted;
};

// The robot's knowledge of the objects for collision checking and planning:
// the true geometry (oracle), nothing, or what the strategy perceived (the
// thesis: 3D primitives as small cubes, Fig. 5.7).
enum class SceneKnowledge { oracle, none, perceived };
inline constexpr std::array<Choice<SceneKnowledge>, 3> kSceneKnowledgeNames{
    {{"oracle", SceneKnowledge::oracle}, {"none", SceneKnowledge::none}, {"perceived", SceneKnowledge::perceived}}};

// Thesis Table 7.1, per cycle.
struct CycleCounts {
  int generated = 0, processed = 0, accepted = 0, unreachable = 0, in_collision = 0, no_path = 0;
  nlohmann::json to_json() const;
};

struct ExplorationSettings {
  int max_attempts = 30;          // thesis §7.2
  int per_cycle = 5;              // thesis §7: "The maximal number of grasping attempts ... in one exploration cycle is 5"
  int max_processed_per_cycle = 3000;
  int max_cycles = 100;
  SceneKnowledge knowledge = SceneKnowledge::oracle;
  // [A] §9 tested every hypothesis on the scene as it was: after each attempt
  // the objects go back to their poses at the start (a lab resetting the
  // scene), and a success does not end the cycle.
  bool reset_scene_after_attempt = false;
  AttemptSettings attempt;
};

struct ExplorationResult {
  std::vector<AttemptResult> attempts;
  double limit_force = 15.0;      // the detector's L_force and L_torque in this run,
  double limit_torque = 0.5;      // against which the margins are reported
  std::vector<CycleCounts> cycles;
  // Per-scene metrics named as issue 3 asks (attempts, successful, ...).
  std::map<std::string, double> metrics() const;
  nlohmann::json to_json() const;
};

// The exploration cycle of the trial `ctx` with its robot (which drives
// ctx.stepper); the strategy's callbacks get the trial.
ExplorationResult explore(harness::TrialContext& ctx, RobotSession& robot, const Strategy& strategy,
                          const ExplorationSettings& s, const robot::CollisionWorld& cell, Rng& sensor_noise);

// Drops the trial's randomised objects and lets physics settle them, the arm
// at home under the robot's control.
void settle_scene(harness::TrialContext& ctx, RobotSession& robot, double max_seconds = 4.0);

// Objects lying inside the storage box at the end (scoring only).
int objects_in_storage(const sim::Workcell& wc, const mjData* d);

}  // namespace oac::experiments
