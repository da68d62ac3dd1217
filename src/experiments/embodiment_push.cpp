#include "experiments/embodiment_push.hpp"

#include <cmath>

#include "robot/kinematics.hpp"
#include "sim/world.hpp"

namespace oac::experiments {

namespace {

// The direction of a push through `centre`: away from the robot's base side
// (x = 0.30 m), in the table plane.
Eigen::Vector3d push_direction(const Eigen::Vector3d& centre) {
  Eigen::Vector3d dir(centre.x() - 0.30, centre.y(), 0);
  dir.normalize();
  return dir;
}

// Who touches `body` at this step (scoring): the tool's body, or the robot's own.
void note_contacts(const mjModel* m, const mjData* d, int body, int tool_body, int robot_root, bool& tool_touched,
                   bool& robot_touched) {
  for (int c = 0; c < d->ncon; ++c) {
    if (d->contact[c].exclude) continue;  // in a gap: found, but pushes nothing
    const int b1 = m->geom_bodyid[d->contact[c].geom[0]], b2 = m->geom_bodyid[d->contact[c].geom[1]];
    if (b1 != body && b2 != body) continue;
    const int other = b1 == body ? b2 : b1;
    if (other == tool_body) tool_touched = true;
    else if (other != 0 && m->body_rootid[other] == robot_root) robot_touched = true;
  }
}

}  // namespace

std::vector<robot::Joints> push_path(const Eigen::Vector3d& from, const Eigen::Vector3d& along, double drop, int steps,
                                     const std::function<Eigen::Isometry3d(const Eigen::Vector3d&)>& pose_at,
                                     robot::Joints last) {
  std::vector<robot::Joints> path;
  for (int k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    const Eigen::Vector3d at = t < 0.25 ? Eigen::Vector3d(from + Eigen::Vector3d(0, 0, drop * (1 - 4 * t)))
                                        : Eigen::Vector3d(from + along * ((t - 0.25) / 0.75));
    const auto q = robot::choose_closest(robot::ik_tcp(pose_at(at)), last);
    if (!q) break;
    path.push_back(*q);
    last = *q;
  }
  return path;
}

double push_with_fingers(harness::TrialContext& ctx, skills::RobotSession& robot, const Eigen::Vector3d& centre, int body,
                         const PushSettings& push, const robot::TrajectoryLimits& tool_motion) {
  robot.gripper().command(0.0);
  robot.hold(1.0);
  const Eigen::Vector3d dir = push_direction(centre);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(std::atan2(dir.y(), dir.x()), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  // The TCP 2 cm above the push height: the finger ends reach 18 mm below it.
  const double tcp_height = sim::CellLayout::floor_z + push.height + 0.02;
  const Eigen::Vector3d from = Eigen::Vector3d(centre.x(), centre.y(), tcp_height) - dir * push.finger_start;
  const Eigen::Vector3d object_before(ctx.data->xpos + 3 * body);
  auto last = robot::choose_closest(robot::ik_tcp(Eigen::Translation3d(from + Eigen::Vector3d(0, 0, 0.10)) * T),
                                    robot::arm_qpos(ctx.data, robot.ids()));
  if (last) {
    robot.move({*last}, {0.5, 4.0});
    const auto line = push_path(from, dir * (push.finger_start + push.length), 0.10, 20,
                                [&](const Eigen::Vector3d& at) { return Eigen::Isometry3d(Eigen::Translation3d(at) * T); },
                                *last);
    if (!line.empty()) last = line.back();
    if (!line.empty()) robot.move_along(line, tool_motion, 0.05);
    robot.hold(0.3);
    const auto up = robot::choose_closest(
        robot::ik_tcp(Eigen::Translation3d(robot::fk_tcp(*last).translation() + Eigen::Vector3d(0, 0, 0.10)) * T), *last);
    if (up) robot.move({*up}, {0.5, 4.0});
  }
  const double moved = (Eigen::Vector3d(ctx.data->xpos + 3 * body) - object_before).head<2>().norm();
  robot.move({robot::kHome}, {0.5, 4.0});
  robot.gripper().command(robot::PG70::max_jaw);
  robot.hold(1.0);
  return moved;
}

ToolPushResult push_with_tool(harness::TrialContext& ctx, skills::RobotSession& robot, const embodiment::BodyImage& body,
                              const HeldTool& tool, const embodiment::NovelGroup& novel, int newcomer,
                              const PushSettings& push, const robot::TrajectoryLimits& tool_motion,
                              const robot::TrajectoryLimits& gentle) {
  ToolPushResult out;
  nlohmann::json& log = out.log;
  const int newcomer_body = ctx.workcell.object_body[newcomer];
  const auto tip = embodiment::held_tool_end(body, tool.born, tool.gripper_reach);
  const Eigen::Vector3d centre = novel.centre;
  log["novel_centre"] = {centre.x(), centre.y(), centre.z()};
  if (!tip) return out;
  log["tool_end_in_tcp"] = {tip->x(), tip->y(), tip->z()};
  const Eigen::Vector3d dir = push_direction(centre);
  const double yaw = std::atan2(dir.y(), dir.x());
  // Fingers down, turned so the tool's end leads along the push.
  const double tip_yaw = std::atan2(tip->y(), tip->x());
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(-tip_yaw, Eigen::Vector3d::UnitZ()))
                   .toRotationMatrix();
  const double push_height = sim::CellLayout::floor_z + push.height;
  auto tcp_for_tip = [&](const Eigen::Vector3d& tip_world) {
    Eigen::Isometry3d X = T;
    X.translation() = tip_world - T.linear() * *tip;
    return X;
  };
  const Eigen::Vector3d before_tip = Eigen::Vector3d(centre.x(), centre.y(), push_height) - dir * push.start;
  const Eigen::Vector3d after_tip = before_tip + dir * (push.start + push.length);
  const auto above = robot::choose_closest(robot::ik_tcp(tcp_for_tip(before_tip + Eigen::Vector3d(0, 0, 0.08))),
                                           robot::arm_qpos(ctx.data, robot.ids()));
  if (!above) {
    log["reachable"] = false;
    return out;
  }
  const Eigen::Vector3d newcomer_before(ctx.data->xpos + 3 * newcomer_body);
  robot.move({*above}, gentle);
  const int steps = 24;
  const auto line = push_path(before_tip, after_tip - before_tip, 0.08, steps, tcp_for_tip, *above);
  // Out of reach before the end, the push ends where the arm can go, if it
  // got past the way down.
  const bool ok = static_cast<int>(line.size()) > steps / 4;
  // Who touches the newcomer during the push (scoring): the tool, or the
  // robot's own gripper.
  bool tool_touched = false, robot_touched = false;
  if (ok) {
    robot.start_path(line, tool_motion, 0.05);
    const mjModel* m = ctx.model();
    const int tool_body = ctx.workcell.object_body[tool.object];
    const int robot_root = m->body_rootid[m->site_bodyid[robot.ids().tcp_site]];
    while (robot.moving()) {
      robot.step();
      note_contacts(m, ctx.data, newcomer_body, tool_body, robot_root, tool_touched, robot_touched);
    }
    robot.hold(0.3);
  }
  const Eigen::Vector3d newcomer_after(ctx.data->xpos + 3 * newcomer_body);
  const double moved = (newcomer_after - newcomer_before).head<2>().norm();
  log["reachable"] = ok;
  log["push_steps"] = static_cast<int>(line.size());
  log["newcomer_moved_m"] = moved;
  log["tool_touched"] = tool_touched;
  log["gripper_touched"] = robot_touched;
  // Back up before looking again.
  const auto up = robot::choose_closest(robot::ik_tcp(tcp_for_tip(after_tip + Eigen::Vector3d(0, 0, 0.10))),
                                        robot::arm_qpos(ctx.data, robot.ids()));
  if (up) robot.move({*up}, gentle);
  out.success = ok && moved > 0.01 && tool_touched && !robot_touched;
  return out;
}

}  // namespace oac::experiments
