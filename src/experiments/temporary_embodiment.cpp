// `temporary_embodiment` ([G] §4.1, Fig. 4; deliverable §4.2, Fig. 7): the
// RX60 learns its body image from the rendered stereo pair while it moves
// (processes D, B, C); an entering spoon is found by novelty (G) and grasped
// by the reflex's EGAs on its primitives (F); moving it around, the spoon's
// primitives join the body image step by step (C); it pushes a newcomer with
// the held spoon rather than grasping it (F, E); bored by moves the body
// image predicts (F, embodiment/boredom.hpp), it puts the spoon down and the
// spoon leaves the body image. Every label comes from the 3D primitives and
// the robot's own joint sensors (embodiment/); what each primitive truly
// lies on only scores (body_label_scoring.hpp). docs/embodiment.md.
//
// This file holds the parameters and the trial's stages; the frames
// (perceive, body image, novelty, scoring) are embodiment_run.*, the grasps
// embodiment_grasps.*, the pushes embodiment_push.*.
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/choices.hpp"
#include "embodiment/body_image.hpp"
#include "embodiment/boredom.hpp"
#include "embodiment/novelty.hpp"
#include "experiments/embodiment_grasps.hpp"
#include "experiments/embodiment_push.hpp"
#include "experiments/embodiment_run.hpp"
#include "experiments/experiments.hpp"
#include "skills/grasp_exploration.hpp"
#include "experiments/grasp_params.hpp"
#include "harness/typed_params.hpp"
#include "robot/kinematics.hpp"
#include "sim/world.hpp"

namespace oac::experiments {

namespace {

// How the tool is grasped.
enum class ToolGrasp {
  reflex,  // [A]'s EGAs on its primitives, once novelty found it
  oracle,  // the scenario's grasp from its true pose (tool_grasp_x/z)
};
constexpr std::array<Choice<ToolGrasp>, 2> kToolGraspChoices{{{"reflex", ToolGrasp::reflex},
                                                             {"oracle", ToolGrasp::oracle}}};

// The grasp attempt's group of grasp_params, with the light grip (10 N) that
// holds the spoon gently.
AttemptParams light_grip_attempt_params() {
  AttemptParams a;
  a.attempt.grip_force = 10.0;
  return a;
}

// The parameters of a temporary_embodiment run; the attempt group comes first.
struct TemporaryEmbodimentParams {
  AttemptParams grasping = light_grip_attempt_params();
  int learn_frames = 10;
  bool learn_by_moving = true;
  int max_holding_moves = 30;
  int newcomer_after_moves = 4;
  embodiment::BoredomParams boredom;
  int after_frames = 8;
  std::string tool = "spoon";
  std::string newcomer;
  std::string first_newcomer;
  double first_newcomer_x = 0.45;
  double first_newcomer_y = -0.15;
  int first_grasp_attempts = 3;
  PushSettings push;
  std::string drifting_object;
  double newcomer_x = 0.50;
  double newcomer_y = -0.10;
  ToolGrasp tool_grasp = ToolGrasp::reflex;
  bool tool_enters = true;
  double tool_x = 0.42;
  double tool_y = 0.10;
  int tool_grasp_attempts = 3;
  ReflexSettings reflex;
  double table_plane_margin = 0.005;
  OracleToolGrasp oracle_grasp;
  double holding_speed_fraction = 0.15;
  embodiment::NoveltyParams novelty;
  embodiment::BodyImageParams body_image;
  double gripper_reach = 0.06;

  template <class Visitor>
  void visit(Visitor& v) {
    grasping.visit(v);
    v("learn_frames", learn_frames,
      {.meaning = "frames while the arm learns its body (process D, C)", .source = "ours", .min = 1, .max = 200});
    v("learn_by_moving", learn_by_moving,
      {.meaning = "move between the learning frames (false: hold still, and no body can be learned)",
       .source = "ours"});
    v("max_holding_moves", max_holding_moves,
      {.meaning = "moves with the tool held at most: a robot that never gets bored keeps it this long",
       .source = "ours", .min = 0, .max = 500});
    v("newcomer_after_moves", newcomer_after_moves,
      {.meaning = "moves with the tool held before the newcomer enters", .source = "ours", .min = 0, .max = 500});
    v("success_threshold", boredom.success_threshold,
      {.meaning = "Phi_S: a move whose unpredicted share of moving primitives near the body is below this was "
                  "predicted",
       .source = "[G] §5; value ours", .min = 0.0, .max = 1.0});
    v("boredom_threshold", boredom.boredom_threshold,
      {.meaning = "Phi_B on B: predicted moves in a row after which the robot is bored and lets go",
       .source = "[G] §4.1 F, §5 box line 4; value ours", .min = 1, .max = 500});
    v("after_frames", after_frames,
      {.meaning = "frames moving after the tool is put down", .source = "ours", .min = 0, .max = 200});
    v("tool", tool, {.meaning = "the object taken as the tool", .source = "ours"});
    v("newcomer", newcomer,
      {.meaning = "the object that enters later and is pushed with the tool (empty: none)", .source = "ours"});
    v("first_newcomer", first_newcomer,
      {.meaning = "an object that enters before the tool is taken: grasped by the reflex, or pushed when that fails "
                  "(empty: none)",
       .source = "ours"});
    v("first_newcomer_x", first_newcomer_x,
      {.unit = "m", .meaning = "where the first newcomer enters", .source = "ours", .min = 0.2, .max = 0.8});
    v("first_newcomer_y", first_newcomer_y,
      {.unit = "m", .meaning = "where the first newcomer enters", .source = "ours", .min = -0.5, .max = 0.5});
    v("first_grasp_attempts", first_grasp_attempts,
      {.meaning = "reflex grasps tried on the first newcomer before pushing it", .source = "ours", .min = 0,
       .max = 30});
    v("first_push_start", push.finger_start,
      {.unit = "m", .meaning = "distance before the first newcomer's centre where the push with the fingers starts",
       .source = "ours", .min = 0.0, .max = 0.3});
    v("drifting_object", drifting_object,
      {.meaning = "an object that moves on its own beside the gripper between frames (empty: none; a test device)",
       .source = "ours"});
    v("newcomer_x", newcomer_x,
      {.unit = "m", .meaning = "where the newcomer enters", .source = "ours", .min = 0.2, .max = 0.8});
    v("newcomer_y", newcomer_y,
      {.unit = "m", .meaning = "where the newcomer enters", .source = "ours", .min = -0.5, .max = 0.5});
    v("tool_grasp", tool_grasp,
      {.meaning = "how the tool is grasped: reflex ([A]'s EGAs on its primitives) or oracle (tool_grasp_x/z from its "
                  "true pose)",
       .source = "ours"},
      kToolGraspChoices);
    v("tool_enters", tool_enters,
      {.meaning = "the tool enters the scene at (tool_x, tool_y) after the first newcomer, and novelty finds it "
                  "(false: it lies where the scene put it, is not new, and only the oracle grasp takes it)",
       .source = "ours"});
    v("tool_x", tool_x, {.unit = "m", .meaning = "where the tool enters", .source = "ours", .min = 0.2, .max = 0.8});
    v("tool_y", tool_y, {.unit = "m", .meaning = "where the tool enters", .source = "ours", .min = -0.5, .max = 0.5});
    v("tool_grasp_attempts", tool_grasp_attempts,
      {.meaning = "reflex grasps tried on the tool", .source = "ours", .min = 0, .max = 30});
    v("reflex_radius", reflex.radius,
      {.unit = "m",
       .meaning = "the reflex takes EGAs whose TCP lies this close (in the table plane) to the novel group's centre",
       .source = "ours", .min = 0.01, .max = 0.5});
    v("aarno_min_group_size", reflex.ega.aarno.grouping.min_large_group_size,
      {.meaning = "primitives a large group needs ('sufficiently large')", .source = "[A] §8; value ours", .min = 1,
       .max = 1000});
    v("reflex_floor_clearance", reflex.floor_clearance,
      {.unit = "m",
       .meaning = "the reflex's region of interest starts this far above the floor (grasp_reflex: 10 mm; here 5 mm, "
                  "above the floor's edges, measured within 4 mm, and below the 8 mm handle's, docs/embodiment.md)",
       .source = "ours", .min = -0.05, .max = 0.1});
    v("finger_floor_clearance", reflex.finger_floor_clearance,
      {.unit = "m",
       .meaning = "the reflex's grasps stop with the finger ends this far above the floor (the table plane the robot "
                  "knows; negative: into it)",
       .source = "ours", .min = -0.05, .max = 0.05});
    v("table_plane_margin", table_plane_margin,
      {.unit = "m",
       .meaning = "primitives lower than this above the floor lie on the table plane, which the robot knows (not "
                  "body, not novel)",
       .source = "ours", .min = 0.0, .max = 0.05});
    // Oracle mode only. Across the spoon's flat handle next to the bowl: flat
    // faces hold it against turning about the grasp axis, which a point
    // contact on the round bowl does not (the spoon swung down and fell).
    v("tool_grasp_x", oracle_grasp.along,
      {.unit = "m", .meaning = "the grasp along the tool's axis (the spoon's handle next to its bowl)",
       .source = "ours", .min = -0.2, .max = 0.2});
    v("tool_grasp_z", oracle_grasp.height,
      {.unit = "m", .meaning = "TCP height above the tool's frame (the finger ends 3 mm above the floor)",
       .source = "ours", .min = -0.1, .max = 0.2});
    v("push_height", push.height,
      {.unit = "m", .meaning = "height above the floor at which the tool's end pushes", .source = "ours", .min = 0.0,
       .max = 0.2});
    v("push_start", push.start,
      {.unit = "m", .meaning = "distance before the newcomer's centre where the push starts", .source = "ours",
       .min = 0.0, .max = 0.3});
    v("push_length", push.length,
      {.unit = "m", .meaning = "push length past that start", .source = "ours", .min = 0.0, .max = 0.3});
    v("holding_speed_fraction", holding_speed_fraction,
      {.meaning = "fraction of the joint speeds while the tool is held", .source = "ours", .min = 0.01, .max = 1.0});
    v("novelty_max_height", novelty.max_height,
      {.unit = "m",
       .meaning = "height above the floor up to which new primitives are looked for as new objects on the table (the "
                  "arm rises above)",
       .source = "ours", .min = 0.01, .max = 1.0});
    v("novel_min_primitives", novelty.min_group_size,
      {.meaning = "primitives a new group needs to count as a new object (process G)", .source = "ours", .min = 1,
       .max = 1000});
    v("body_threshold", body_image.threshold,
      {.meaning = "confidence from which a body-image point is body", .source = "ours", .min = 0.05, .max = 1.0});
    v("gripper_reach", gripper_reach,
      {.unit = "m",
       .meaning = "distance from the TCP's axis beyond which a new body point at finger height is the tool's, not "
                  "the gripper's",
       .source = "ours", .min = 0.0, .max = 0.5});
  }
};

int object_named(const sim::Workcell& wc, const std::string& name) {
  for (std::size_t i = 0; i < wc.objects.size(); ++i)
    if (wc.objects[i].name == name) return static_cast<int>(i);
  return -1;
}

// An object enters the scene: it is put at (x, y) on the table at once.
void enter_scene(harness::TrialContext& ctx, int body, double x, double y) {
  double* q = ctx.data->qpos + ctx.model()->jnt_qposadr[ctx.model()->body_jntadr[body]];
  q[0] = x;
  q[1] = y;
  mj_forward(ctx.model(), ctx.data);
}

// Holding, the arm moves gently: the light grip that keeps the spoon's round
// bowl from popping out does not hold it through hard accelerations.
robot::TrajectoryLimits holding_motion(const TemporaryEmbodimentParams& p) { return {p.holding_speed_fraction, 1.0}; }

// The scene's objects by their roles (object indices; -1: none).
struct Roles {
  int tool = -1, newcomer = -1, first_newcomer = -1, drifting = -1;
};

Roles find_roles(const sim::Workcell& wc, const TemporaryEmbodimentParams& p) {
  Roles roles;
  roles.drifting = p.drifting_object.empty() ? -1 : object_named(wc, p.drifting_object);
  roles.tool = object_named(wc, p.tool);
  roles.newcomer = object_named(wc, p.newcomer);
  roles.first_newcomer = p.first_newcomer.empty() ? -1 : object_named(wc, p.first_newcomer);
  if (roles.tool < 0) throw std::runtime_error("temporary_embodiment: no object named '" + p.tool + "'");
  return roles;
}

// What the stages of a trial share.
struct Trial {
  harness::TrialContext& ctx;
  const TemporaryEmbodimentParams& p;
  skills::RobotSession& robot;
  EmbodimentRun& run;
  Roles roles;
  harness::TrialResult& r;
};

// The grasping the reflex and the oracle grasp share, armed once the body is learned.
struct Grasping {
  Rng sensor_noise;
  skills::AttemptSettings settings;
  robot::CollisionWorld cell;
};

// Home, then the F/T dead load calibrated and the collision detector armed
// (thesis §6.2); nothing is put into storage here.
Grasping arm_grasping(Trial& t) {
  Rng sensor_noise(t.ctx.seed, "ft_noise");
  t.robot.move({robot::kHome}, {0.5, 4.0});
  skills::AttemptSettings settings = t.p.grasping.attempt;
  prepare_grasping(t.ctx, t.robot, t.p.grasping.setup, settings.detector, sensor_noise);
  settings.place_in_storage = false;
  return {sensor_noise, settings, cell_collision_world(t.ctx, t.p.grasping.setup)};
}

// 1. Processes D and C: the arm moves around (or, to show that motion is
// what teaches, stays where it is) and learns its body.
FrameRecord learn_body(Trial& t) {
  t.run.wander("learn_body");
  for (int k = 1; k < t.p.learn_frames; ++k)
    t.p.learn_by_moving ? (void)t.run.wander("learn_body") : t.run.hold_still("learn_body");
  return t.run.frames.back();
}

struct MeetResult {
  bool grasped = false;  // the reflex's grasp succeeded (and, with keep_holding, is held)
  bool pushed = false;   // it failed, and the push moved the object more than 1 cm
  nlohmann::json log = nlohmann::json::object();
};

// Processes G, F and E on an object that has just entered ([G] §4.1):
// novelty finds it, the reflex tries to grasp it, and if the fingers (or the
// wrist's F/T sensor) say that failed, the robot pushes it with its closed
// fingers, from the robot's side through its centre.
MeetResult meet_newcomer(Trial& t, Grasping& g, int object, const skills::AttemptSettings& settings, int attempts_allowed,
                         std::uint64_t seed_offset) {
  MeetResult out;
  const embodiment::NovelGroup novel = t.run.largest_new_group();
  out.log["novel_primitives"] = novel.size();
  if (!t.run.is_new_object(novel)) return out;
  const Eigen::Vector3d& centre = novel.centre;
  out.log["novel_centre"] = {centre.x(), centre.y(), centre.z()};
  const ReflexGrasp grasp = grasp_by_reflex(t.ctx, t.robot, t.run.last_scene(), novel, object, t.p.reflex, settings,
                                            g.cell, g.sensor_noise, attempts_allowed, seed_offset);
  out.log.update(grasp.log);
  out.grasped = grasp.grasped;
  if (out.grasped) return out;
  // The fingers felt no object (or the arm was stopped): push it instead.
  const double moved = push_with_fingers(t.ctx, t.robot, centre, t.ctx.workcell.object_body[object], t.p.push,
                                         settings.tool_motion);
  out.log["pushed_m"] = moved;
  out.pushed = moved > 0.01;
  return out;
}

struct FirstNewcomer {
  double grasped = 0, pushed_after_failure = 0;
};

// 2. Processes G, F, E on an object that enters first ([G] Fig. 4B: the
// upside-down cup): novelty, a reflex grasp, felt to fail, then a push.
FirstNewcomer meet_first_newcomer(Trial& t, Grasping& g) {
  FirstNewcomer out;
  const int first = t.roles.first_newcomer;
  if (first < 0) return out;
  enter_scene(t.ctx, t.ctx.workcell.object_body[first], t.p.first_newcomer_x, t.p.first_newcomer_y);
  t.robot.hold(1.0);
  t.run.wander("novelty");
  t.robot.move({robot::kHome}, {0.5, 4.0});
  const MeetResult met = meet_newcomer(t, g, first, g.settings, t.p.first_grasp_attempts, 100);
  out.grasped = met.grasped ? 1.0 : 0.0;
  out.pushed_after_failure = met.pushed ? 1.0 : 0.0;
  t.r.details["first_newcomer"] = met.log;
  // It looks again: what it moved is known where it now lies.
  t.run.hold_still("looked_again");
  return out;
}

struct ToolTaken {
  bool held = false;
  double grasped_at = 0;  // simulated time the grasp ended
};

// The reflex grasps the tool and keeps it; the attempt ends at home, from
// where the arm goes, gently, to the level hand above the table the moves
// start from.
bool take_tool_by_reflex(Trial& t, Grasping& g, nlohmann::json& log) {
  skills::AttemptSettings keep = g.settings;
  keep.keep_holding = true;
  const MeetResult met = meet_newcomer(t, g, t.roles.tool, keep, t.p.tool_grasp_attempts, 200);
  log["reflex"] = met.log;
  const double empty = g.settings.empty_margin;
  bool held = met.grasped && robot::finger_distance(t.ctx.data, t.robot.ids()) > empty;
  if (held) {
    const auto start = robot::choose_closest(
        robot::ik_tcp(Eigen::Translation3d(0.45, 0.0, sim::CellLayout::floor_z + 0.20) *
                      Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())),
        robot::arm_qpos(t.ctx.data, t.robot.ids()));
    if (start) t.robot.move({*start}, holding_motion(t.p));
    held = robot::finger_distance(t.ctx.data, t.robot.ids()) > empty;
  }
  return held;
}

// 3. Process F: the tool. It enters the scene (if it is not there yet) and
// the reflex grasps it from its primitives, felt by the fingers; or
// (`oracle`) the grasp given in the scenario takes it.
ToolTaken take_tool(Trial& t, Grasping& g) {
  const bool oracle = t.p.tool_grasp == ToolGrasp::oracle;
  nlohmann::json log = nlohmann::json::object();
  log["mode"] = choice_name(kToolGraspChoices, t.p.tool_grasp);
  if (t.p.tool_enters) {
    enter_scene(t.ctx, t.ctx.workcell.object_body[t.roles.tool], t.p.tool_x, t.p.tool_y);
    t.robot.hold(1.0);
    t.run.wander("tool_enters");
    t.robot.move({robot::kHome}, {0.5, 4.0});
  } else if (!oracle) {
    // A tool that lay there all along is not new: the reflex has no trigger.
    t.run.hold_still("tool_seen");
  }
  ToolTaken out;
  out.held = oracle ? oracle_tool_grasp(t.ctx, t.robot, t.roles.tool, t.p.oracle_grasp, g.settings, g.cell, log)
                    : take_tool_by_reflex(t, g, log);
  out.grasped_at = t.ctx.data->time;
  log["held"] = out.held;
  t.r.details["tool_grasp"] = log;
  return out;
}

// What holding the tool did.
struct Holding {
  int tool_born = 0;              // the body image's update count at the grasp
  double integration_time = -1;   // s from the grasp until half the tool's primitives were body
  double push_success = 0;
  int pushes = 0, moves = 0, bored_after = -1, push_move = -1;
  nlohmann::json push = nlohmann::json::object();
  nlohmann::json boredom_log = nlohmann::json::object();
};

// The frame of a holding move, after novelty (G): the first new object
// met in a scenario with a newcomer is pushed with the held tool (F, E:
// holding, another grasp is inhibited); anything new is another OAC than
// the holding move, so B starts again (box lines 17-18). Returns whether
// something new was seen.
bool react_to_novelty(Trial& t, const Grasping& g, FrameRecord& f, embodiment::Boredom& boredom, Holding& h) {
  const embodiment::NovelGroup novel = t.run.largest_new_group();
  f.novel = novel.size();
  if (!t.run.is_new_object(novel)) return false;
  if (t.roles.newcomer >= 0 && h.pushes == 0) {
    const HeldTool tool{t.roles.tool, h.tool_born, t.p.gripper_reach};
    const ToolPushResult pushed = push_with_tool(t.ctx, t.robot, t.run.body(), tool, novel, t.roles.newcomer, t.p.push,
                                                 g.settings.tool_motion, holding_motion(t.p));
    h.push = pushed.log;
    h.push["novel_primitives"] = novel.size();
    h.push["at_move"] = h.moves;
    h.push_success = pushed.success ? 1.0 : 0.0;
    ++h.pushes;
    h.push_move = h.moves;
    boredom.other_oac();
    f.boredom_b = boredom.b();
    f.boredom_reason = "novelty: push";
    return true;
  }
  // Something new that is not pushed (the pushed newcomer, seen at its new
  // place): the holding is not boring, B starts again.
  boredom.other_oac();
  f.boredom_b = boredom.b();
  f.boredom_reason = "novelty";
  return true;
}

// 4. Process D with the tool, and C: it joins the body image step by step.
// Every move is a performance of the OAC "move with it held"; boredom grows
// with each move the body image predicted (F). A newcomer enters after
// `newcomer_after_moves`; novelty (G) makes the robot push it with the held
// tool, reluctant to let go (F, E). Bored, it lets the tool go.
Holding hold_tool(Trial& t, const Grasping& g, const ToolTaken& taken) {
  Holding h;
  h.tool_born = t.run.body().frames();
  embodiment::Boredom boredom(t.p.boredom);
  bool newcomer_entered = false;
  if (taken.held) {
    t.run.tool = t.roles.tool;
    while (h.moves < t.p.max_holding_moves) {
      const bool enters = t.roles.newcomer >= 0 && !newcomer_entered && h.moves == t.p.newcomer_after_moves;
      if (enters) {
        enter_scene(t.ctx, t.ctx.workcell.object_body[t.roles.newcomer], t.p.newcomer_x, t.p.newcomer_y);
        t.robot.hold(1.0);
        newcomer_entered = true;
      }
      ++h.moves;
      if (!t.run.wander(enters ? "newcomer" : "holding", holding_motion(t.p))) continue;  // no pose reachable: no frame
      FrameRecord& f = t.run.frames.back();
      if (h.integration_time < 0 && f.truth.tool > 0 && static_cast<double>(f.truth.tool_body) / f.truth.tool >= 0.5)
        h.integration_time = f.time - taken.grasped_at;
      if (react_to_novelty(t, g, f, boredom, h)) continue;
      const auto step = boredom.after_move(f.unpredictability, f.moving_near_body > 0);
      f.boredom_b = step.b;
      f.boredom_reason = step.reason;
      if (step.bored) {
        h.bored_after = h.moves;
        h.boredom_log["fired_at_move"] = h.moves;
        h.boredom_log["fired_at_frame"] = f.frame;
        h.boredom_log["why"] = std::to_string(step.b) + " moves in a row predicted by the body image (P < " +
                               std::to_string(t.p.boredom.success_threshold) + "), no novelty";
        break;
      }
    }
  }
  h.boredom_log["moves"] = h.moves;
  h.boredom_log["b_final"] = boredom.b();
  return h;
}

struct Release {
  double release_time = -1;        // s from the grasp until boredom put the tool down
  double deintegration_time = -1;  // s from then until no tool point was left in the body image
};

// 5. Bored: the robot puts the tool down and, moving on, the tool leaves
// the body image. Never bored (max_holding_moves reached), it keeps it.
Release put_tool_down(Trial& t, const ToolTaken& taken, const Holding& h) {
  Release out;
  if (!taken.held || h.bored_after <= 0) return out;
  out.release_time = t.ctx.data->time - taken.grasped_at;
  const auto down = robot::choose_closest(
      robot::ik_tcp_symmetric(Eigen::Translation3d(0.45, -0.12, sim::CellLayout::floor_z + 0.05) *
                              Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())),
      robot::arm_qpos(t.ctx.data, t.robot.ids()));
  if (down) t.robot.move({*down}, holding_motion(t.p));
  t.robot.gripper().command(robot::PG70::max_jaw);
  t.robot.hold(1.5);
  const double released_at = t.ctx.data->time;
  t.run.tool = -1;
  auto tool_points = [&] {
    return static_cast<int>(embodiment::held_tool_points(t.run.body(), h.tool_born, t.p.gripper_reach).size());
  };
  for (int k = 0; k < t.p.after_frames; ++k) {
    t.run.wander("released");
    if (out.deintegration_time < 0 && tool_points() == 0) out.deintegration_time = t.ctx.data->time - released_at;
  }
  return out;
}

// The metrics of the body image over the trial's frames (truth: scoring).
void score_frames(const std::vector<FrameRecord>& frames, harness::TrialResult& r) {
  auto frac = [](int part, int whole) { return whole > 0 ? static_cast<double>(part) / whole : 0.0; };
  int world = 0, world_body = 0, drifting = 0, drifting_body = 0;
  for (const auto& f : frames) {
    world += f.truth.world, world_body += f.truth.world_body;
    if (f.phase == "learn_body") drifting += f.truth.drifting, drifting_body += f.truth.drifting_body;  // where it drifts
  }
  r.metrics["drifting_primitives"] = drifting;
  // Over the last three learning frames: how much of the gripper one view shows varies.
  int robot = 0, robot_body = 0, seen = 0;
  for (auto it = frames.rbegin(); it != frames.rend(); ++it)
    if (it->phase == "learn_body" && seen < 3) robot += it->truth.robot, robot_body += it->truth.robot_body, ++seen;
  r.metrics["gripper_body_fraction"] = frac(robot_body, robot);
  r.metrics["false_body_fraction"] = frac(world_body, world);
  r.metrics["drifting_body_fraction"] = frac(drifting_body, drifting);
  r.metrics["tool_integrated_fraction_final"] = 0;
  double holding_sum = 0;
  int holding_frames = 0;
  for (const auto& f : frames)
    if (f.phase == "holding") {
      const double integrated = frac(f.truth.tool_body, f.truth.tool);
      r.metrics["tool_integrated_fraction_final"] = integrated;
      holding_sum += integrated, ++holding_frames;
    }
  r.metrics["tool_integrated_fraction_mean"] = holding_frames ? holding_sum / holding_frames : 0.0;
  nlohmann::json records = nlohmann::json::array();
  for (const auto& f : frames) records.push_back(frame_json(f));
  r.details["frames"] = records;
}

harness::TrialResult run_temporary_embodiment(harness::TrialContext& ctx, const TemporaryEmbodimentParams& p) {
  harness::TrialResult r;
  skills::RobotSession robot(ctx.stepper, robot::kHome);
  skills::settle_scene(ctx, robot);
  EmbodimentRun run(ctx, robot, p.body_image, p.novelty, p.table_plane_margin);
  Trial t{ctx, p, robot, run, find_roles(ctx.workcell, p), r};
  run.drifting = t.roles.drifting;
  run.tool_object = t.roles.tool;

  const FrameRecord learned = learn_body(t);
  Grasping grasping = arm_grasping(t);
  const FirstNewcomer first = meet_first_newcomer(t, grasping);
  const ToolTaken taken = take_tool(t, grasping);
  const Holding holding = hold_tool(t, grasping, taken);
  const Release release = put_tool_down(t, taken, holding);

  r.details["boredom"] = holding.boredom_log;
  r.details["push"] = holding.push;
  r.metrics["body_points_learned"] = learned.body_points;
  r.metrics["first_grasp_success"] = first.grasped;
  r.metrics["pushed_after_failed_grasp"] = first.pushed_after_failure;
  r.metrics["tool_held"] = taken.held ? 1.0 : 0.0;
  r.metrics["tool_integration_time_s"] = holding.integration_time;
  r.metrics["tool_push_success"] = holding.push_success;
  r.metrics["tool_pushes"] = holding.pushes;
  r.metrics["released_by_boredom"] = holding.bored_after > 0 ? 1.0 : 0.0;
  r.metrics["bored_after_moves"] = holding.bored_after;
  r.metrics["moves_after_push_to_boredom"] =
      holding.bored_after > 0 && holding.push_move > 0 ? holding.bored_after - holding.push_move : -1;
  r.metrics["holding_time_s"] = release.release_time;
  r.metrics["deintegration_time_s"] = release.deintegration_time;
  score_frames(run.frames, r);
  r.images = run.images;
  r.events = robot.events();
  return r;
}

}  // namespace

harness::Experiment temporary_embodiment_experiment() {
  harness::Experiment e;
  e.name = "temporary_embodiment";
  e.description = "The body image learned from motion; a held spoon joins it, pushes a newcomer, and leaves it again ([G] §4.1).";
  e.source = "[G] Wörgötter et al. §4.1, Fig. 4, seed lines 2128-2477; deliverable §4.2, Fig. 7";
  harness::set_params<TemporaryEmbodimentParams>(e);
  e.metrics = {
      {"body_points_learned", "", "body-image points at `body_threshold` confidence or more at the end of the learning phase ([G] §4.1, processes D and C)"},
      {"gripper_body_fraction", "", "share of the gripper's and wrist's primitives (truth: robot within 12 cm of the TCP) labelled body, last three learning frames"},
      {"false_body_fraction", "", "share of the primitives on the floor and the objects other than a held tool (truth) labelled body, all frames"},
      {"drifting_body_fraction", "", "share of `drifting_object`'s primitives labelled body while learning (a test device: moved beside the gripper every frame)"},
      {"drifting_primitives", "", "`drifting_object`'s primitives seen while learning"},
      {"tool_held", "", "1 when the grasp of the tool held (finger distance), else 0 (process F)"},
      {"first_grasp_success", "", "1 when the reflex grasped the first newcomer ([G] Fig. 4B)"},
      {"pushed_after_failed_grasp", "", "1 when the reflex grasp of the first newcomer failed and the push moved it more than 1 cm (processes F, E)"},
      {"tool_integrated_fraction_final", "", "share of the held tool's primitives labelled body in the last holding frame ([G] Fig. 4)"},
      {"tool_integrated_fraction_mean", "", "share of the held tool's primitives labelled body, mean over the holding frames"},
      {"tool_integration_time_s", "s", "simulated time from the grasp until half of the tool's primitives in a frame were body (-1: never)"},
      {"tool_push_success", "", "1 when the push with the held tool moved the newcomer more than 1 cm, the tool touched it and the gripper did not"},
      {"deintegration_time_s", "s", "simulated time from putting the tool down until no tool point was left in the body image (-1: never)"},
      {"released_by_boredom", "", "1 when boredom fired and the tool was put down"},
      {"bored_after_moves", "", "held moves until boredom fired (-1: never)"},
      {"moves_after_push_to_boredom", "", "held moves from the push until boredom fired (-1: never, or no push)"},
      {"holding_time_s", "s", "simulated time from the grasp until boredom fired (-1: never)"},
      {"tool_pushes", "", "pushes with the held tool"},
  };
  e.run_trial = harness::with_params<TemporaryEmbodimentParams>(run_temporary_embodiment);
  return e;
}

}  // namespace oac::experiments
