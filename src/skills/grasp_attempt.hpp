#pragma once
// One grasp attempt as the SDU system performed it (thesis §5.2, Fig. 5.8):
// plan (IK of approach and grasp, collision checks, RRT-Connect home ->
// approach, a straight tool line approach -> grasp), then execute in physics
// with the F/T collision detector armed, close or open the fingers, unapproach
// and go home (the lift test), and on success put the object into the storage
// box. The outcome comes from the finger distance and the F/T sensor only.
#include <nlohmann/json.hpp>

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "skills/session.hpp"
#include "grasp/hypothesis.hpp"
#include "robot/collision.hpp"
#include "robot/kinematics.hpp"

namespace oac::skills {

struct AttemptSettings {
  double approach_distance = 0.10;                 // m back from the grasp along -Z_TCP (estimate)
  robot::TrajectoryLimits free_motion{0.35, 4.0};  // home <-> approach (estimate: the thesis's attempts took ~30 s)
  robot::TrajectoryLimits tool_motion{0.10, 2.0};  // approach <-> grasp
  // m/s: TCP speed along the tool line (estimate: a guarded approach speed,
  // the peak the earlier 5 mm stop-and-go steps reached), travelled as one
  // motion that stops only at its ends.
  double tool_line_speed = 0.05;
  double finger_settle_s = 1.5;                    // s allowed for the fingers to close or open
  double empty_margin = 0.001;                     // m: "distance bigger than zero" read with this tolerance
  double pinch_delta_min = 0.030;                  // m: Delta_min of [A] for R_ft (pinch grasps)
  double grip_force = 200.0;                       // N, the PG70's limit (sum over both jaws)
  int planner_iterations = 1000;                   // RRT-Connect budget: a count, not a time, so runs repeat
  double path_resolution = 0.02;                   // rad between collision-checked states on a path
  double tool_line_step = 0.005;                   // m between IK solutions on the tool line
  bool place_in_storage = true;
  // A success is kept in the hand at home instead (the fingers stay closed):
  // temporary_embodiment's reflex grasp of the tool it goes on to hold.
  bool keep_holding = false;
  FtCollisionDetector detector;                      // armed on home -> approach -> grasp (thesis §5.2)
  // For hypotheses that approach until touch (grasp::GraspHypothesis):
  double touch_force = 3.0;     // N of |F_d| on the tool line that counts as a touch (ours: 1/5 of L_force)
  double touch_torque = 0.1;    // N m of |T_d|, the same (1/5 of L_torque): a touch off the axis shows as torque first
  double touch_backoff = 0.0015;  // m back along -Z_TCP from where the touch stopped the arm (ours)
  // The tool line's last `touch_zone` m run at `touch_speed`: a finger
  // meeting a rigid lid stops the position-controlled arm within one 1 ms
  // step, with 40-47 N at 5 cm/s and 8 N, 0.6 N m at 1 cm/s (measured on the
  // closed can), past L_force or L_torque before a touch could be felt.
  double touch_zone = 0.03;     // m (ours: h = 2 cm and 1 cm for the perceived brim's error)
  double touch_speed = 0.005;   // m/s (ours)
};

// Why a hypothesis cannot be executed (thesis Table 7.1 rows).
enum class GraspPlanStatus { ok, unreachable, in_collision, no_path };
const char* to_string(GraspPlanStatus s);

struct GraspPlan {
  robot::Joints approach{}, grasp{};
  std::vector<robot::Joints> home_to_approach;     // from home (first) to approach (last)
  std::vector<robot::Joints> approach_to_grasp;    // from approach (first) to grasp (last)
  double planning_seconds = 0;                     // wall time of IK + checks + planning
};

// Plans a hypothesis from `home` with the robot's knowledge in `world`.
GraspPlanStatus plan_grasp(const grasp::GraspHypothesis& g, const robot::CollisionWorld& world, const robot::Joints& home,
                      const AttemptSettings& s, std::uint64_t planner_seed, GraspPlan& plan);

struct AttemptResult {
  std::string outcome;             // success | unsuccessful | unstable | collision | unreachable | no_path
  std::string early_failure;       // R_fe | R_fl | R_ft | R_fh | R_fc | none ([A] §5)
  std::string label;               // the strategy's label of the grasp (EGA type, "random", "brim", ...)
  // Who proposed it (set by the exploration cycle): the strategy's name and
  // version, the cycle, the grasp's 0-based rank in its proposal, its score.
  std::string strategy, strategy_version;
  int cycle = -1, rank = -1;
  double score = 0;
  double strategy_wall_ms = 0;     // the strategy's own wall time in this attempt's cycle (machine-dependent)
  std::string grasp_type;          // closing | opening
  double finger_after_grasp = -1;  // m
  double finger_home = -1;         // m
  double detector_max_force = 0;   // N: max |F_d| while the detector was armed
  double detector_max_torque = 0;  // N m
  // [A] §5 R_fc, measured only for grasps that expect it on a robot with side
  // tactile arrays: whether an element there read a force after opening, and
  // the arrays' summed force f_m (N).
  std::optional<bool> side_contact;
  double side_force = 0;
  // An approach-until-touch hypothesis whose tool line was stopped by a touch:
  // how far short of the planned grasp (along Z_TCP) the grasp was made.
  std::string collision_phase;  // for a collision: to_approach or tool_line
  bool stopped_at_touch = false;
  double touch_short_of_grasp = 0;  // m
  std::vector<std::string> lifted_truth;  // objects that truly left the floor (scoring only)
  // Where the grasp was meant to be: the hypothesis's TCP and closing axis
  // (base frame), and the object whose origin was nearest the TCP when the
  // attempt began, with the TCP's offset from that origin (truth, scoring only:
  // for an upright round object, the offset from its axis).
  std::array<double, 3> tcp{0, 0, 0}, closing_axis{0, 0, 0};
  std::string nearest_object_truth;
  std::array<double, 3> tcp_from_nearest_object{0, 0, 0};
  double sim_seconds = 0;
  double planning_seconds = 0;
  // Measurements of the simulation itself, not of the robot, so not in the
  // trial record (they would make records differ between runs):
  double execute_wall_seconds = 0;  // wall time of execute_grasp
  // Simulated seconds per phase of the attempt, in order (bench_grasp_attempt).
  std::vector<std::pair<std::string, double>> phase_sim_seconds;
  nlohmann::json to_json() const;
};

// The tactile arrays on the fingers' sides ([A] §5: "a tactile sensor is
// required on the side of the fingers"): the five-sided finger's outer face,
// which an opening grasp presses against the object, and its flanks, whose
// outer edges meet a round wall first (a 30 mm wide finger in a mug).
inline const std::vector<std::string> kSideTactileArrays = {"fpos_outer",    "fneg_outer",    "fpos_flank_yp",
                                                            "fpos_flank_yn", "fneg_flank_yp", "fneg_flank_yn"};

// Executes a planned grasp in the trial `ctx` with its robot (which drives
// ctx.stepper); the robot must be at home.
AttemptResult execute_grasp(harness::TrialContext& ctx, RobotSession& robot, const GraspPlan& plan,
                            const grasp::GraspHypothesis& g, const AttemptSettings& s, Rng& sensor_noise);

// The dead-load calibration of thesis §6.2 with the session's robot (three
// orientations, averaged samples), ending at home.
robot::DeadLoad calibrate_ft(RobotSession& robot, int samples, Rng& noise, const robot::FtNoise& noise_model = {});

}  // namespace oac::skills
