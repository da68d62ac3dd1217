#include "skills/grasp_attempt.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "robot/planner.hpp"
#include "scoring/object_truth.hpp"
#include "tactile/elements.hpp"

namespace oac::skills {

namespace {

using robot::Joints;

// Above the storage box, fingers down (thesis §5.2: "moves the tool to a
// position above a storing box and releases the object").
Eigen::Isometry3d storage_drop_pose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();  // Z_TCP down
  T.translation() = Eigen::Vector3d(sim::CellLayout::storage_box_center[0], sim::CellLayout::storage_box_center[1],
                                    sim::CellLayout::floor_z + 0.30);
  return T;
}

std::vector<Joints> reversed(std::vector<Joints> v) {
  std::reverse(v.begin(), v.end());
  return v;
}

// After a touch stopped the tool line: back off `touch_backoff` along -Z_TCP
// (the arm's own encoders give where it stopped) and return the way out,
// the tool line's waypoints above that point, nearest first.
// How far each tool-line waypoint (approach first) still is from the grasp
// pose, along the grasp's Z: the touch zone and the way out after a touch both
// cut the line by it.
std::vector<double> remaining_to_grasp(const GraspPlan& plan, const grasp::GraspHypothesis& g) {
  const Eigen::Vector3d z = g.tcp.linear().col(2);
  std::vector<double> remaining;
  remaining.reserve(plan.approach_to_grasp.size());
  for (const Joints& q : plan.approach_to_grasp)
    remaining.push_back((g.tcp.translation() - robot::fk_tcp(q).translation()).dot(z));
  return remaining;
}

// After a touch: back the fingers off along the tool, and return the way out,
// the tool-line waypoints above that point in reverse.
std::vector<Joints> back_off_from_touch(RobotSession& robot, const GraspPlan& plan, const grasp::GraspHypothesis& g,
                                        const std::vector<double>& remaining, const AttemptSettings& s,
                                        double& short_of_grasp) {
  const Joints stopped = robot::arm_qpos(robot.data(), robot.ids());
  const Eigen::Isometry3d backed = robot::fk_tcp(stopped) * Eigen::Translation3d(0, 0, -s.touch_backoff);
  short_of_grasp = (g.tcp.translation() - backed.translation()).dot(g.tcp.linear().col(2));
  // The IK solution nearest the stopped configuration keeps its branch and turn.
  if (const auto nearest = robot::choose_closest(robot::ik_tcp_symmetric(backed), stopped))
    robot.move({*nearest}, s.tool_motion);
  std::vector<Joints> way_out;
  for (std::size_t i = 0; i < plan.approach_to_grasp.size(); ++i)
    if (remaining[i] > short_of_grasp) way_out.push_back(plan.approach_to_grasp[i]);
  if (way_out.empty()) way_out.push_back(plan.approach);
  return reversed(way_out);
}

// Waits until the fingers stop moving (or the time is up).
void settle_fingers(RobotSession& robot, double max_seconds) {
  const auto& ids = robot.ids();
  mjData* d = robot.data();
  const double t_end = d->time + max_seconds;
  double still_since = -1;
  while (d->time < t_end) {
    robot.step();
    const bool target_reached = std::abs(robot.gripper().setpoint - robot.gripper().target_jaw) < 1e-9;
    const bool still = std::abs(d->qvel[ids.finger_pos_dof]) < 1e-3;
    if (target_reached && still) {
      if (still_since < 0) still_since = d->time;
      if (d->time - still_since > 0.1) return;
    } else {
      still_since = -1;
    }
  }
}

// [A] §5 R_fc: reads the side arrays once; nothing when the fingers have none.
void read_side_contact(const harness::TrialContext& ctx, RobotSession& robot, Rng& sensor_noise, AttemptResult& r) {
  const mjModel* m = robot.model();
  const tactile::TactileSensors sensors(m, tactile::MicronavParams{}, ctx.seed);
  std::vector<int> side;
  for (const auto& name : kSideTactileArrays) {
    const auto a = sensors.array(name);
    side.insert(side.end(), a.begin(), a.end());
  }
  if (side.empty()) return;
  const auto readings = sensors.read(robot.data(), &sensor_noise);
  r.side_force = tactile::array_force(readings, side);
  // Below the break force an element reads nothing at all, so any reading is a contact.
  r.side_contact = std::any_of(side.begin(), side.end(), [&](int i) { return readings[i].element_force() > 0; });
}

}  // namespace

const char* to_string(GraspPlanStatus s) {
  switch (s) {
    case GraspPlanStatus::ok: return "ok";
    case GraspPlanStatus::unreachable: return "unreachable";
    case GraspPlanStatus::in_collision: return "in_collision";
    case GraspPlanStatus::no_path: return "no_path";
  }
  return "?";
}

nlohmann::json AttemptResult::to_json() const {
  nlohmann::json j = {{"outcome", outcome},
          {"early_failure", early_failure},
          {"label", label},
          {"grasp_type", grasp_type},
          {"finger_after_grasp_m", finger_after_grasp},
          {"finger_home_m", finger_home},
          {"detector_max_force_n", detector_max_force},
          {"detector_max_torque_nm", detector_max_torque},
          {"lifted_truth", lifted_truth},
          {"sim_seconds", sim_seconds},
          {"tcp_m", tcp},
          {"closing_axis", closing_axis}};
  if (!strategy.empty()) {
    j["strategy"] = strategy;
    j["strategy_version"] = strategy_version;
    j["cycle"] = cycle;
    j["rank"] = rank;
    j["score"] = score;
    j["wall_strategy_ms"] = strategy_wall_ms;
  }
  if (!nearest_object_truth.empty()) {
    j["nearest_object_truth"] = nearest_object_truth;
    j["tcp_from_nearest_object_m"] = tcp_from_nearest_object;
  }
  // The reflex's hypotheses are EGAs: name the type where other tools look for it.
  if (label.rfind("EGA", 0) == 0) j["ega"] = label;
  if (side_contact) {
    j["side_contact"] = *side_contact;
    j["side_force_n"] = side_force;
  }
  if (!collision_phase.empty()) j["collision_phase"] = collision_phase;
  if (stopped_at_touch) {
    j["stopped_at_touch"] = true;
    j["touch_short_of_grasp_m"] = touch_short_of_grasp;
  }
  return j;
}

GraspPlanStatus plan_grasp(const grasp::GraspHypothesis& g, const robot::CollisionWorld& world, const Joints& home,
                      const AttemptSettings& s, std::uint64_t planner_seed, GraspPlan& plan) {
  const auto t0 = std::chrono::steady_clock::now();
  auto done = [&](GraspPlanStatus status) {
    plan.planning_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return status;
  };
  const Eigen::Isometry3d grasp_pose = g.tcp;
  const Eigen::Isometry3d approach_pose = g.tcp * Eigen::Translation3d(0, 0, -s.approach_distance);
  const auto grasp_solutions = robot::ik_tcp_symmetric_labelled(grasp_pose);
  const auto approach_solutions = robot::ik_tcp_symmetric_labelled(approach_pose);

  // Approach and grasp on the same branch and the same side of the gripper's
  // symmetry, so the straight tool line between them exists (thesis §5.2).
  struct Pair { Joints approach, grasp; bool turned; double cost; };
  std::vector<Pair> pairs;
  for (const auto& a : approach_solutions)
    for (const auto& gr : grasp_solutions)
      if (a.branch == gr.branch && a.turned == gr.turned)
        pairs.push_back({a.q, gr.q, a.turned, robot::joint_distance(home, a.q)});
  if (pairs.empty()) return done(GraspPlanStatus::unreachable);
  // Closest to home first: faster and less prone to collision; home is elbow up.
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.cost < y.cost; });

  const double jaw = std::clamp(g.initial_opening, 0.0, robot::PG70::max_opening);
  bool any_free_line = false;
  for (const auto& p : pairs) {
    if (world.in_collision(p.approach, jaw) || world.in_collision(p.grasp, jaw)) continue;
    // The thesis assumed the tool line free when both ends are; we check it.
    robot::StraightLineOptions line_options;
    line_options.max_step = s.tool_line_step;
    line_options.jaw_opening = jaw;
    // The line ends in the grasp pose the pair was solved for: for a pair
    // of the gripper's turned symmetry that is the grasp turned by 180 deg
    // about Z_TCP, so the tool descends without turning its wrist on the way.
    Eigen::Isometry3d line_goal = grasp_pose;
    if (p.turned) line_goal.linear() = grasp_pose.linear() * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ());
    const auto line = robot::straight_tool_line(world, p.approach, line_goal, line_options);
    if (!line.ok()) continue;
    any_free_line = true;
    robot::PlannerOptions options;
    options.time_limit = 0;  // a wall-clock limit would make outcomes depend on machine load
    options.max_iterations = s.planner_iterations;
    options.motion_resolution = s.path_resolution;
    options.seed = planner_seed;
    options.jaw_opening = jaw;
    const auto path = robot::plan_rrt_connect(world, home, p.approach, options);
    if (!path.found()) continue;
    plan.approach = p.approach;
    plan.grasp = line.waypoints.back();
    plan.home_to_approach = path.waypoints;
    plan.approach_to_grasp = line.waypoints;
    return done(GraspPlanStatus::ok);
  }
  // No pair whose ends and tool line are all free: Table 7.1's "in collision".
  if (!any_free_line) return done(GraspPlanStatus::in_collision);
  return done(GraspPlanStatus::no_path);
}

robot::DeadLoad calibrate_ft(RobotSession& robot, int samples, Rng& noise, const robot::FtNoise& noise_model) {
  std::vector<robot::FtReading> readings;
  for (const auto& q : kFtCalibrationOrientations) {
    robot.move({q}, {0.5, 4.0});
    robot.hold(0.3);
    readings.push_back(average_ft_reading(robot, samples, noise, noise_model));
  }
  robot.move({robot::kHome}, {0.5, 4.0});
  return robot::calibrate_dead_load(readings);
}

AttemptResult execute_grasp(harness::TrialContext& ctx, RobotSession& robot, const GraspPlan& plan,
                            const grasp::GraspHypothesis& g, const AttemptSettings& s, Rng& sensor_noise) {
  require_robot_of(ctx, robot);
  const auto wall_start = std::chrono::steady_clock::now();
  AttemptResult r;
  r.label = g.label;
  r.grasp_type = grasp::to_string(g.type);
  r.planning_seconds = plan.planning_seconds;
  mjData* d = robot.data();
  const auto& wc = ctx.workcell;
  const double t_start = d->time;
  double phase_start = t_start;
  auto phase_done = [&](const char* name) {
    r.phase_sim_seconds.emplace_back(name, d->time - phase_start);
    phase_start = d->time;
  };
  auto finish = [&] {
    r.sim_seconds = d->time - t_start;
    r.execute_wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  const auto before = scoring::object_heights(wc, d);
  const bool closing = g.type == grasp::GraspType::closing;
  for (int k = 0; k < 3; ++k) r.tcp[k] = g.tcp.translation()[k], r.closing_axis[k] = g.tcp.linear()(k, 0);
  if (const auto nearest = scoring::nearest_object(wc, d, Eigen::Vector3d(r.tcp[0], r.tcp[1], r.tcp[2]))) {
    r.nearest_object_truth = nearest->name;
    for (int k = 0; k < 3; ++k) r.tcp_from_nearest_object[k] = nearest->offset[k];
  }

  // Fingers to the initial distance before leaving home.
  robot.gripper().force_limit = s.grip_force;
  robot.gripper().command(std::clamp(g.initial_opening, 0.0, robot::PG70::max_opening) / 2);
  settle_fingers(robot, s.finger_settle_s);
  phase_done("preshape");

  // Home -> approach -> grasp with the detector armed; on a collision stop and
  // go back along the same path to home.
  robot.reset_detector_trace();
  robot.arm_detector(s.detector, &sensor_noise);
  const std::vector<Joints> to_approach(plan.home_to_approach.begin() + 1, plan.home_to_approach.end());
  const std::vector<Joints> to_grasp(plan.approach_to_grasp.begin() + 1, plan.approach_to_grasp.end());
  bool free = robot.guarded_move(to_approach, s.free_motion);
  bool reached_approach = free;
  phase_done("to_approach");
  std::vector<double> tool_line_remaining;
  if (free && g.approach_until_touch) {
    robot.stop_at_touch(s.touch_force, s.touch_torque);
    tool_line_remaining = remaining_to_grasp(plan, g);
    std::vector<Joints> fast, slow;
    for (std::size_t i = 1; i < plan.approach_to_grasp.size(); ++i)
      (tool_line_remaining[i] > s.touch_zone ? fast : slow).push_back(plan.approach_to_grasp[i]);
    if (!fast.empty()) free = robot.guarded_move_along(fast, s.tool_motion, s.tool_line_speed);
    if (free && !robot.detector_trace().touched && !slow.empty())
      free = robot.guarded_move_along(slow, s.tool_motion, s.touch_speed);
    robot.stop_at_touch(0);
  } else if (free) {
    free = robot.guarded_move_along(to_grasp, s.tool_motion, s.tool_line_speed);
  }
  phase_done("tool_line");
  robot.disarm_detector();
  r.detector_max_force = robot.detector_trace().max_force;
  r.detector_max_torque = robot.detector_trace().max_torque;
  if (!free) {
    robot.hold(0.2);
    if (reached_approach) robot.move({plan.approach}, s.tool_motion);
    robot.move(reversed(plan.home_to_approach), s.free_motion);
    r.outcome = "collision";
    r.early_failure = "R_fe";
    r.collision_phase = reached_approach ? "tool_line" : "to_approach";
    r.finger_home = robot::finger_distance(d, robot.ids());
    r.lifted_truth = scoring::lifted_objects(wc, before, d);
    phase_done("back_off");
    finish();
    return r;
  }
  std::vector<Joints> unapproach = reversed(plan.approach_to_grasp);
  if (robot.detector_trace().touched) {
    r.stopped_at_touch = true;
    if (tool_line_remaining.empty()) tool_line_remaining = remaining_to_grasp(plan, g);
    unapproach = back_off_from_touch(robot, plan, g, tool_line_remaining, s, r.touch_short_of_grasp);
    phase_done("touch_back_off");
  }

  // Grasp: close (or open) against the object under the force limit.
  robot.gripper().command(closing ? 0.0 : robot::PG70::max_jaw);
  settle_fingers(robot, s.finger_settle_s);
  phase_done("close");
  r.finger_after_grasp = robot::finger_distance(d, robot.ids());
  const bool empty_now = closing ? r.finger_after_grasp <= s.empty_margin
                                 : r.finger_after_grasp >= robot::PG70::max_opening - s.empty_margin;
  if (g.side_contact_expected) read_side_contact(ctx, robot, sensor_noise, r);
  r.early_failure = "none";
  // [A] §5 names R_fc, not R_fh, as the failure of the grasp that expects side
  // contact; without side arrays only the finger distance can tell.
  if (r.side_contact && !*r.side_contact) r.early_failure = "R_fc";
  else if (closing && empty_now) r.early_failure = "R_fl";
  else if (!closing && empty_now) r.early_failure = "R_fh";
  else if (closing && g.pinch && r.finger_after_grasp > s.pinch_delta_min) r.early_failure = "R_ft";

  // Unapproach and go home: the lift test.
  robot.move_along(unapproach, s.tool_motion, s.tool_line_speed);
  phase_done("unapproach");
  robot.move(reversed(plan.home_to_approach), s.free_motion);
  phase_done("to_home");
  robot.hold(0.3);
  phase_done("hold_home");
  r.finger_home = robot::finger_distance(d, robot.ids());
  const bool held_home = closing ? r.finger_home > s.empty_margin
                                 : r.finger_home < robot::PG70::max_opening - s.empty_margin;
  r.lifted_truth = scoring::lifted_objects(wc, before, d);
  if (empty_now) r.outcome = "unsuccessful";
  else if (!held_home) r.outcome = "unstable";
  else r.outcome = "success";

  // A held object goes into the storage box; the gripper returns to home open.
  if (r.outcome == "success" && s.keep_holding) {
    finish();
    return r;
  }
  if (r.outcome == "success" && s.place_in_storage) {
    const auto drop = robot::choose_closest(robot::ik_tcp_symmetric(storage_drop_pose()), robot::kHome);
    if (drop) {
      robot.move({*drop}, s.free_motion);
      robot.gripper().command(closing ? robot::PG70::max_jaw : 0.0);
      settle_fingers(robot, s.finger_settle_s);
      robot.hold(0.5);
      robot.move({robot::kHome}, s.free_motion);
      phase_done("storage");
    }
  }
  robot.gripper().command(robot::PG70::max_jaw);
  settle_fingers(robot, s.finger_settle_s);
  phase_done("open");
  finish();
  return r;
}

}  // namespace oac::skills
