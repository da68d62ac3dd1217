#include "skills/trial_rendering.hpp"
#include "experiments/embodiment_grasps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/stereo_renderer.hpp"
#include "robot/rx60.hpp"
#include "sim/world.hpp"

namespace oac::experiments {

namespace {

// The PG70's fingers (mjcf/grippers/pg70.xml; grasp/ega.hpp's file comment):
// they end this far along Z_TCP past the TCP, each reaches this far out
// along X_TCP from its face, and is this wide along Y_TCP.
constexpr double kTcpToFingerEnd = 0.018;
constexpr double kFingerThickness = 0.020;
constexpr double kFingerWidth = 0.030;

}  // namespace

double lowest_finger_end(const grasp::GraspHypothesis& g) {
  // The widest the fingers stand at the grasp pose: a closing grasp arrives
  // at its initial opening and closes from there, an opening one opens fully.
  const double opening = g.type == grasp::GraspType::opening
                             ? robot::PG70::max_opening
                             : std::clamp(g.initial_opening, 0.0, robot::PG70::max_opening);
  double lowest = std::numeric_limits<double>::infinity();
  for (int side : {-1, 1})
    for (double x : {opening / 2, opening / 2 + kFingerThickness})
      for (double y : {-kFingerWidth / 2, kFingerWidth / 2})
        lowest = std::min(lowest, (g.tcp * Eigen::Vector3d(side * x, y, kTcpToFingerEnd)).z());
  return lowest;
}

double stop_short_of_table(grasp::GraspHypothesis& g, double clearance) {
  const Eigen::Vector3d z = g.tcp.linear().col(2);
  // The finger ends' lowest corner, not the point on the TCP axis: with the
  // closing axis tilted a few degrees the outer corners of the open fingers
  // lie millimetres below it (3.6 mm at 3.8 deg and the full opening).
  const double end = lowest_finger_end(g);
  const double lowest = sim::CellLayout::floor_z + clearance;
  if (end >= lowest || z.z() > -0.5) return 0.0;
  const double back = (lowest - end) / -z.z();
  g.tcp.translation() -= back * z;
  return back;
}

ReflexChoice reflex_hypotheses(const vision::SceneRepresentation& scene, const Eigen::Vector3d& camera,
                               const embodiment::NovelGroup& novel, const ReflexSettings& reflex) {
  ReflexChoice out;
  grasp::EgaParams ega = reflex.ega;
  ega.aarno.roi.min.z() = sim::CellLayout::floor_z + reflex.floor_clearance;
  const auto& roi = ega.aarno.roi;
  std::vector<bool> keep(scene.primitives.size());
  for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = roi.contains(scene.primitives[i].position);
  const grasp::Grouping groups = grasp::group_primitives(scene, ega.aarno.grouping, keep);
  int in_roi = 0, grouped = 0;
  double lowest = 1e9, highest = -1e9;
  for (int i : novel.members) {
    const double h = scene.primitives[i].position.z() - sim::CellLayout::floor_z;
    lowest = std::min(lowest, h), highest = std::max(highest, h);
    in_roi += keep[i];
    grouped += groups.large_group[i] >= 0;
  }
  auto generation = grasp::generate_egas(scene, camera, ega);
  for (const auto& h : generation.hypotheses) {
    if ((h.grasp.tcp.translation() - novel.centre).head<2>().norm() >= reflex.radius) continue;
    out.near.push_back(h.grasp);
    if (stop_short_of_table(out.near.back(), reflex.finger_floor_clearance) > 0)
      out.log["raised"] = out.log.value("raised", 0) + 1;
  }
  std::stable_sort(out.near.begin(), out.near.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  out.log["novel_primitives"] = static_cast<int>(novel.members.size());
  out.log["novel_height_min_m"] = lowest;
  out.log["novel_height_max_m"] = highest;
  out.log["novel_in_region_of_interest"] = in_roi;
  out.log["novel_in_large_groups"] = grouped;
  out.log["hypotheses_scene"] = static_cast<int>(generation.hypotheses.size());
  out.log["hypotheses"] = static_cast<int>(out.near.size());
  return out;
}

ReflexGrasp grasp_by_reflex(harness::TrialContext& ctx, skills::RobotSession& robot, const vision::SceneRepresentation& scene,
                            const embodiment::NovelGroup& novel, int object, const ReflexSettings& reflex,
                            const skills::AttemptSettings& settings, const robot::CollisionWorld& cell, Rng& sensor_noise,
                            int attempts_allowed, std::uint64_t seed_offset) {
  ReflexGrasp out;
  const int body = ctx.workcell.object_body[object];
  const cv::Vec3d cam = skills::trial_renderer(ctx).calibration(ctx.data).left.t_base_cam;
  const ReflexChoice choice = reflex_hypotheses(scene, Eigen::Vector3d(cam[0], cam[1], cam[2]), novel, reflex);
  out.log["reflex"] = choice.log;
  nlohmann::json attempts = nlohmann::json::array();
  int tried = 0;
  nlohmann::json planned = nlohmann::json::array();
  for (std::size_t k = 0; k < choice.near.size() && tried < attempts_allowed; ++k) {
    skills::GraspPlan plan;
    const auto status = skills::plan_grasp(choice.near[k], cell.with_oracle_objects(ctx.data, {body}), robot::kHome, settings,
                                   stream_seed(ctx.seed, seed_offset + k), plan);
    planned.push_back(choice.near[k].label + " " + to_string(status));
    out.log["planned"] = planned;
    if (status != skills::GraspPlanStatus::ok) continue;
    ++tried;
    const auto a = skills::execute_grasp(ctx, robot, plan, choice.near[k], settings, sensor_noise);
    auto j = a.to_json();
    j["hypothesis_rank"] = static_cast<int>(k);
    attempts.push_back(j);
    if (a.outcome == "success") {
      out.grasped = true;
      break;
    }
  }
  out.log["attempts"] = attempts;
  return out;
}

bool oracle_tool_grasp(harness::TrialContext& ctx, skills::RobotSession& robot, int tool, const OracleToolGrasp& grasp,
                       const skills::AttemptSettings& settings, const robot::CollisionWorld& cell, nlohmann::json& log) {
  mj_forward(ctx.model(), ctx.data);
  const int tool_body = ctx.workcell.object_body[tool];
  const Eigen::Isometry3d spoon = skills::body_pose(ctx.data, tool_body);
  const double spoon_yaw = std::atan2(spoon.linear()(1, 0), spoon.linear()(0, 0));
  grasp::GraspHypothesis g;
  g.tcp.linear() = (Eigen::AngleAxisd(spoon_yaw + M_PI / 2, Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
  g.tcp.translation() = spoon * Eigen::Vector3d(grasp.along, 0.0, grasp.height);
  g.type = grasp::GraspType::closing;
  g.initial_opening = robot::PG70::max_opening;
  g.label = "tool";
  skills::GraspPlan plan;
  const auto status = skills::plan_grasp(g, cell.with_oracle_objects(ctx.data, {tool_body}), robot::kHome, settings,
                                 stream_seed(ctx.seed, 1), plan);
  log["plan"] = to_string(status);
  if (status != skills::GraspPlanStatus::ok) return false;
  robot.gripper().force_limit = settings.grip_force;
  robot.gripper().command(robot::PG70::max_jaw);
  robot.move(plan.home_to_approach, settings.free_motion);
  robot.move_along(plan.approach_to_grasp, settings.tool_motion, settings.tool_line_speed);
  robot.gripper().command(0.0);
  robot.hold(1.5);
  std::vector<robot::Joints> back(plan.approach_to_grasp.rbegin(), plan.approach_to_grasp.rend());
  robot.move_along(back, settings.tool_motion, settings.tool_line_speed);
  return robot::finger_distance(ctx.data, robot.ids()) > settings.empty_margin;
}

}  // namespace oac::experiments
