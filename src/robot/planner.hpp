#pragma once
// Motion planning for the RX60 (thesis [F] §5.2): home -> approach with
// RRT-Connect [KL00] in joint space (OMPL 1.5), validity from the
// CollisionWorld, then path simplification; approach -> grasp as a straight
// line of the tool. Both return joint waypoints; robot::make_trajectory
// (controller.hpp) times them.
//
// A plan is a pure function of its inputs and seed: every random draw of the
// planner, its sampler, its nearest-neighbour structure and the simplifier
// comes from engines seeded per call, and the planner stops after an
// iteration budget rather than a wall-clock time, so trials running in
// parallel threads get the same paths as when run alone.
#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "robot/collision.hpp"
#include "robot/kinematics.hpp"
#include "robot/rx60.hpp"

namespace oac::robot {

struct PlannerOptions {
  std::uint64_t seed = 1;
  double jaw_opening = PG70::max_opening;  // m between the finger faces, fixed during the plan
  // Longest joint-space step (Euclidean norm over the six joints, rad)
  // between two configurations checked along a motion. 0.01 rad moves the
  // TCP less than 9 mm even at full reach, under a perceived cube's edge.
  double motion_resolution = 0.01;
  // RRT-Connect's extension length (rad); 0 lets OMPL choose (a fifth of the
  // space's extent).
  double range = 0.0;
  // Planner iterations before the plan gives up as `timeout`. Counted, not
  // timed, so that the outcome does not depend on the machine's load.
  int max_iterations = 1000;
  // Wall-clock limit (s), 0 for none. A limit that fires makes the outcome
  // depend on timing; it is a safety net, off by default.
  double time_limit = 0.0;
  // Path simplification (OMPL PathSimplifier): rounds of vertex reduction and
  // shortcutting, then B-spline smoothing steps. make_trajectory stops at
  // every waypoint (rest-to-rest quintics), so smoothing, which multiplies the
  // waypoints, makes the motion slower; it is off by default.
  bool simplify = true;
  int shortcut_rounds = 3;
  int smoothing_steps = 0;
};

enum class PlanStatus { found, no_path };
enum class NoPathReason { none, invalid_request, start_invalid, goal_invalid, timeout };
const char* to_string(PlanStatus s);
const char* to_string(NoPathReason r);

struct PlanResult {
  PlanStatus status = PlanStatus::no_path;
  NoPathReason reason = NoPathReason::none;
  std::string detail;                  // human-readable reason, e.g. the colliding pair
  std::vector<Joints> waypoints;       // start ... goal, every motion between them collision-free
  // Statistics (the first two are deterministic, the time is not).
  int iterations = 0;
  long long collision_checks = 0;
  double seconds = 0;                  // wall-clock planning + simplification time
  bool found() const { return status == PlanStatus::found; }
};

// Plans a collision-free joint path from `start` to `goal` (each inside the
// joint limits). Never throws for a planning failure: a start or goal out of
// limits or in collision, or no path within the budget, is a `no_path` result.
PlanResult plan_rrt_connect(const CollisionWorld& world, const Joints& start, const Joints& goal,
                            const PlannerOptions& options = {});

// True when every configuration along the straight joint-space segments
// between the waypoints, sampled at `resolution` (rad, Euclidean), is inside
// the limits and collision-free.
bool path_is_valid(const CollisionWorld& world, const std::vector<Joints>& waypoints, double jaw_opening,
                   double resolution = 0.01);

// --- Approach -> grasp: a straight line of the tool --------------------------

struct StraightLineOptions {
  double max_step = 0.005;            // m of TCP travel between two IK solutions
  double max_rotation_step = deg(2);  // rad of TCP rotation between two IK solutions
  // Largest change of any joint between two steps (rad); more means the IK
  // branch jumped (a singularity or a limit on the way).
  double max_joint_step = deg(10);
  double jaw_opening = PG70::max_opening;
  Eigen::Isometry3d flange_to_tcp = default_tool();
  // The thesis checked only the two ends and assumed the line between them
  // free; here every step is checked unless this is false (the ends always are).
  bool check_every_step = true;
};

enum class StraightLineStatus { ok, unreachable, branch_jump, collision };
const char* to_string(StraightLineStatus s);

struct StraightLineResult {
  StraightLineStatus status = StraightLineStatus::unreachable;
  std::vector<Joints> waypoints;       // start, then one configuration per step, the last reaching the goal
  int failed_step = -1;                // the step that failed (0: the start)
  std::optional<CollisionPair> collision;
  bool ok() const { return status == StraightLineStatus::ok; }
};

// Moves the TCP from where `start` puts it to `tcp_goal` along a straight
// line (position linear, orientation by slerp) in steps of at most max_step
// and max_rotation_step, solving the IK at each step and keeping the solution
// closest to the previous one (same branch; J4/J6 turns included).
StraightLineResult straight_tool_line(const CollisionWorld& world, const Joints& start,
                                      const Eigen::Isometry3d& tcp_goal, const StraightLineOptions& options = {});

}  // namespace oac::robot
