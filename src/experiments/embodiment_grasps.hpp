#pragma once
// The grasps of temporary_embodiment ([G] §4.1, process F): the reflex, [A]'s
// EGAs on the primitives of a new object, felt to hold or fail by the
// fingers (and the wrist's F/T sensor); and, for the tool only, the grasp
// the scenario gives from the tool's true pose (`tool_grasp: oracle`).
// docs/embodiment.md.
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/rng.hpp"
#include "embodiment/novelty.hpp"
#include "skills/grasp_attempt.hpp"
#include "skills/session.hpp"
#include "grasp/ega.hpp"
#include "harness/experiment.hpp"
#include "robot/collision.hpp"
#include "vision/primitives.hpp"

namespace oac::experiments {

// The reflex: [A]'s EGAs with grouping and the relations pl+col, near a new
// object.
struct ReflexSettings {
  grasp::EgaParams ega = [] {
    grasp::EgaParams e;
    e.definition = grasp::EgaDefinition::aarno2007;
    return e;
  }();
  // m: the EGAs' region of interest starts this far above the floor.
  double floor_clearance = 0.005;
  // m: EGAs whose TCP lies this close (in the table plane) to the new group's centre.
  double radius = 0.08;
  // m: the grasps stop with the finger ends this far above the floor (the
  // table plane the robot knows; negative: into it). The lowest corner of
  // either finger's end decides (lowest_finger_end); 1 mm keeps it off the
  // floor and a grip on a spoon's 8 mm handle with the closing axis tilted
  // 3.8 deg (3 mm left 1.2 mm of it, and the spoon slipped out in the push).
  // The thesis went deeper: it lowered its collision floor by 10 mm so that
  // the fingers pressed into the foam (docs/embodiment.md).
  double finger_floor_clearance = 0.001;
};

// The height (base frame z) of the lowest corner of the PG70's finger ends
// at the grasp pose, the fingers as wide as they stand there: a closing
// grasp's initial opening, an opening grasp's full opening.
double lowest_finger_end(const grasp::GraspHypothesis& g);

// A grasp goes no deeper than the table plane the robot knows: when its
// finger ends (every corner, lowest_finger_end) would lie less than
// `clearance` above the floor, the TCP backs off along its approach until
// they do. Returns how far (0: untouched, or an approach too flat to back
// off from the floor).
double stop_short_of_table(grasp::GraspHypothesis& g, double clearance);

// What the reflex makes of a new object: the hypotheses whose TCP lies
// within the reflex's radius of the novel group, best score first, and
// what became of the group's primitives on the way (the region of interest,
// [A] §8's large groups): the log says why a newcomer got no hypothesis.
struct ReflexChoice {
  std::vector<grasp::GraspHypothesis> near;
  nlohmann::json log = nlohmann::json::object();
};
ReflexChoice reflex_hypotheses(const vision::SceneRepresentation& scene, const Eigen::Vector3d& camera,
                               const embodiment::NovelGroup& novel, const ReflexSettings& reflex);

struct ReflexGrasp {
  bool grasped = false;  // an attempt succeeded (and, with keep_holding, is held)
  nlohmann::json log = nlohmann::json::object();  // "reflex", "planned", "attempts"
};

// The reflex on object `object` (its index), new in the last frame of
// `scene`: plans the chosen hypotheses one by one, the planner knowing the
// other objects as they are (oracle), not the new one, and executes up to
// `attempts_allowed` of them until one succeeds. Planner seeds are streams
// `seed_offset + k` of the trial seed, k the hypothesis's rank.
ReflexGrasp grasp_by_reflex(harness::TrialContext& ctx, skills::RobotSession& robot, const vision::SceneRepresentation& scene,
                            const embodiment::NovelGroup& novel, int object, const ReflexSettings& reflex,
                            const skills::AttemptSettings& settings, const robot::CollisionWorld& cell, Rng& sensor_noise,
                            int attempts_allowed, std::uint64_t seed_offset);

// Where the scenario's grasp takes the tool, in the tool's frame.
struct OracleToolGrasp {
  double along = 0.02;    // m along the tool's axis (the spoon's handle next to its bowl)
  double height = 0.021;  // m of TCP above the tool's frame (the finger ends 3 mm above the floor)
};

// The grasp given in the scenario: across the tool's axis, from the true
// pose of the tool (object index `tool`). Returns whether the fingers hold
// it; `log` gets the plan's status.
bool oracle_tool_grasp(harness::TrialContext& ctx, skills::RobotSession& robot, int tool, const OracleToolGrasp& grasp,
                       const skills::AttemptSettings& settings, const robot::CollisionWorld& cell, nlohmann::json& log);

}  // namespace oac::experiments
