#pragma once
// The pushes of temporary_embodiment ([G] §4.1, process E): a newcomer the
// reflex could not grasp is pushed with the closed fingers, and a newcomer
// met while a tool is held is pushed with the tool's end, which the robot
// knows only from its body image. docs/embodiment.md.
#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "embodiment/body_image.hpp"
#include "embodiment/novelty.hpp"
#include "skills/session.hpp"
#include "harness/experiment.hpp"
#include "robot/controller.hpp"
#include "robot/rx60.hpp"

namespace oac::experiments {

// Where a push runs: through the novel group's centre, away from the robot.
struct PushSettings {
  double height = 0.02;        // m above the floor at which the tool's end pushes
  double start = 0.07;         // m before the newcomer's centre where the push with the tool starts
  double length = 0.08;        // m of push past that start
  double finger_start = 0.12;  // m before the centre where the push with the fingers starts
};

// The joint waypoints of a push: down from `drop` above `from` over the first
// quarter of the `steps`, then `along` from there; each pose (`pose_at` a
// position) solved closest to the one before. The path ends where the arm
// can no longer follow.
std::vector<robot::Joints> push_path(const Eigen::Vector3d& from, const Eigen::Vector3d& along, double drop, int steps,
                                     const std::function<Eigen::Isometry3d(const Eigen::Vector3d&)>& pose_at,
                                     robot::Joints last);

// Pushes the object on `body` (its MuJoCo body) through `centre` with the
// closed fingers, from the robot's side, and goes home with the fingers
// open. Returns how far (m, in the table plane; truth, for scoring) the
// object moved.
double push_with_fingers(harness::TrialContext& ctx, skills::RobotSession& robot, const Eigen::Vector3d& centre, int body,
                         const PushSettings& push, const robot::TrajectoryLimits& tool_motion);

// The held tool as the push knows it: its part of the body image (born from
// body-image update `born`, beyond `gripper_reach`; embodiment::held_tool_points),
// and, for scoring the contacts only, its object index.
struct HeldTool {
  int object = -1;
  int born = 0;
  double gripper_reach = 0.06;
};

struct ToolPushResult {
  // The newcomer moved more than 1 cm, the tool touched it and the gripper did not.
  bool success = false;
  nlohmann::json log = nlohmann::json::object();
};

// Pushes the newcomer (object index) through the novel group's centre, led by
// the tool's end (the tool's body point farthest from the TCP's axis), with
// the `gentle` limits of holding.
ToolPushResult push_with_tool(harness::TrialContext& ctx, skills::RobotSession& robot, const embodiment::BodyImage& body,
                              const HeldTool& tool, const embodiment::NovelGroup& novel, int newcomer,
                              const PushSettings& push, const robot::TrajectoryLimits& tool_motion,
                              const robot::TrajectoryLimits& gentle);

}  // namespace oac::experiments
