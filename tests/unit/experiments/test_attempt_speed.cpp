// The motion that makes a grasp attempt 10-20 s instead of 40 (issue 3,
// performance): the tool line as one path trajectory (robot::
// make_path_trajectory) that passes its 5 mm waypoints without stopping,
// inside the joint speed and acceleration limits, with continuous
// acceleration (no jerk spikes for the F/T detector, thesis Fig. 6.3), and no
// faster along the line than a TCP speed limit.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "skills/grasp_attempt.hpp"
#include "robot/collision.hpp"
#include "robot/controller.hpp"
#include "robot/kinematics.hpp"
#include "robot/planner.hpp"
#include "robot/rx60.hpp"
#include "sim/world.hpp"

using namespace oac;

namespace {

// A 10 cm straight tool line down onto the floor area in front of the robot,
// as plan_grasp makes it: IK solutions 5 mm apart.
std::vector<robot::Joints> tool_line(const Eigen::Vector3d& grasp_position, double yaw) {
  sim::WorkcellSpec spec;
  spec.scene.floor = "hard";
  const auto wc = sim::make_workcell(spec, 1);
  const robot::CollisionWorld world(wc.model.get(), robot::CollisionOptions{});
  Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();
  grasp.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
  grasp.translation() = grasp_position;
  const Eigen::Isometry3d approach = grasp * Eigen::Translation3d(0, 0, -0.10);
  const auto start = robot::choose_closest(robot::ik_tcp(approach), robot::kHome);  // same tool orientation as the grasp
  EXPECT_TRUE(start.has_value());
  robot::StraightLineOptions options;
  options.max_step = 0.005;
  const auto line = robot::straight_tool_line(world.without_objects(), *start, grasp, options);
  EXPECT_TRUE(line.ok());
  return line.waypoints;
}

double tcp_distance(const robot::Joints& a, const robot::Joints& b) {
  return (robot::fk_tcp(a).translation() - robot::fk_tcp(b).translation()).norm();
}

struct Peaks {
  double speed_fraction = 0;      // max |qd_i| / (fraction * nominal_i)
  double acceleration = 0;        // max |qdd_i| (rad/s^2)
  double acceleration_jump = 0;   // max |qdd_i(t + dt) - qdd_i(t)|
};

Peaks peaks(const robot::JointTrajectory& traj, const robot::TrajectoryLimits& limits, double dt = 1e-4) {
  Peaks p;
  robot::JointSample previous = traj.sample(traj.start());
  for (double t = traj.start(); t <= traj.end() + dt; t += dt) {
    const auto s = traj.sample(t);
    for (int i = 0; i < 6; ++i) {
      p.speed_fraction = std::max(p.speed_fraction, std::abs(s.qd[i]) / (limits.speed_fraction * robot::kNominalSpeed[i]));
      p.acceleration = std::max(p.acceleration, std::abs(s.qdd[i]));
      p.acceleration_jump = std::max(p.acceleration_jump, std::abs(s.qdd[i] - previous.qdd[i]));
    }
    previous = s;
  }
  return p;
}

}  // namespace

TEST(PathTrajectory, PassesEveryWaypointAndRestsOnlyAtTheEnds) {
  const auto line = tool_line({0.42, 0.02, -0.21}, M_PI / 2);
  ASSERT_GE(line.size(), 20u);
  const robot::TrajectoryLimits limits{0.10, 2.0};
  const auto traj = robot::make_path_trajectory(line, 3.0, limits);
  ASSERT_EQ(traj.times.size(), line.size());
  EXPECT_DOUBLE_EQ(traj.start(), 3.0);
  for (std::size_t k = 0; k < line.size(); ++k) {
    const auto s = traj.sample(traj.times[k]);
    double speed = 0;
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(s.q[i], line[k][i], 1e-9) << "waypoint " << k;
      speed = std::max(speed, std::abs(s.qd[i]));
    }
    if (k == 0 || k + 1 == line.size()) {
      EXPECT_NEAR(speed, 0.0, 1e-9);
    } else if (k >= 3 && k + 3 < line.size()) {
      EXPECT_GT(speed, 1e-3) << "waypoint " << k;  // rest-to-rest segments (make_trajectory) stop here
    }
  }
  // Faster than stopping at every waypoint with the same limits.
  const auto stop_and_go = robot::make_trajectory(line, 3.0, limits);
  EXPECT_LT(traj.end() - traj.start(), 0.5 * (stop_and_go.end() - stop_and_go.start()));
}

TEST(PathTrajectory, KeepsTheJointLimitsAndASmoothAcceleration) {
  const robot::TrajectoryLimits limits{0.10, 2.0};
  // A real tool line, and a path whose middle segment turns the wrist by
  // 0.6 rad between 5 mm steps (a line through the wrist singularity): the
  // spline must not overshoot the limits there.
  auto bent = tool_line({0.40, -0.10, -0.20}, 0.3);
  std::vector<robot::Joints> turn = bent;
  for (std::size_t k = turn.size() / 2; k < turn.size(); ++k) {
    turn[k][3] += 0.6;
    turn[k][5] -= 0.6;
  }
  for (const auto* path : {&bent, &turn}) {
    const auto traj = robot::make_path_trajectory(*path, 0.0, limits);
    const auto p = peaks(traj, limits);
    EXPECT_LE(p.speed_fraction, 1.0 + 1e-3);
    EXPECT_LE(p.acceleration, limits.max_acceleration * (1 + 1e-3));
    // Quintic blends and a C2 spline: the acceleration changes by a tiny
    // step per 0.1 ms, never jumps (rest-to-rest 5 mm segments switch
    // between +-max_acceleration at every waypoint).
    EXPECT_LT(p.acceleration_jump, 0.02 * limits.max_acceleration);
  }
}

TEST(PathTrajectory, MinimumSegmentTimesBoundTheTcpSpeed) {
  const auto line = tool_line({0.45, 0.10, -0.21}, 0.0);
  const robot::TrajectoryLimits limits{0.10, 2.0};
  const double tcp_speed = 0.05;
  std::vector<double> min_seconds;
  for (std::size_t k = 1; k < line.size(); ++k) min_seconds.push_back(tcp_distance(line[k - 1], line[k]) / tcp_speed);
  const auto traj = robot::make_path_trajectory(line, 0.0, limits, min_seconds);
  for (std::size_t k = 1; k < line.size(); ++k)
    EXPECT_GE(traj.times[k] - traj.times[k - 1], min_seconds[k - 1] * (1 - 1e-6)) << "segment " << k;
  // The TCP itself, between the waypoints too.
  const double dt = 1e-3;
  double fastest = 0;
  for (double t = 0; t + dt <= traj.end(); t += dt)
    fastest = std::max(fastest, tcp_distance(traj.sample(t).q, traj.sample(t + dt).q) / dt);
  EXPECT_LE(fastest, tcp_speed * 1.02);
  EXPECT_GT(fastest, tcp_speed * 0.9);  // it cruises at the limit
  // 10 cm at 5 cm/s plus the blends.
  EXPECT_NEAR(traj.end(), 2.0, 0.4);
}

TEST(PathTrajectory, RepeatedWaypointsAreOneWaypoint) {
  const auto line = tool_line({0.42, 0.02, -0.21}, M_PI / 2);
  std::vector<robot::Joints> doubled{line.front()};
  doubled.insert(doubled.end(), line.begin(), line.end());  // a move that starts where the reference is
  const robot::TrajectoryLimits limits{0.10, 2.0};
  const auto a = robot::make_path_trajectory(line, 0.0, limits);
  const auto b = robot::make_path_trajectory(doubled, 0.0, limits);
  EXPECT_EQ(b.waypoints.size(), line.size());
  EXPECT_DOUBLE_EQ(a.end(), b.end());
  const auto still = robot::make_path_trajectory({robot::kHome, robot::kHome}, 1.0, limits);
  EXPECT_DOUBLE_EQ(still.end(), 1.0);
  EXPECT_EQ(still.sample(2.0).q, robot::kHome);
}

// plan_grasp pairs approach and grasp solutions on the same side of the
// gripper's 180-degree symmetry; the tool line between them must then keep
// the tool's orientation (a straight approach), not turn the wrist by half a
// turn on the way down (which made some attempts' tool lines 28 s long).
TEST(PlanGrasp, TheToolLineKeepsTheToolOrientation) {
  sim::WorkcellSpec spec;
  spec.scene.floor = "hard";
  const auto wc = sim::make_workcell(spec, 1);
  const robot::CollisionWorld world = robot::CollisionWorld(wc.model.get(), robot::CollisionOptions{}).without_objects();
  int planned = 0;
  for (int k = 0; k < 24; ++k) {
    const double yaw = 2 * M_PI * k / 24;
    grasp::GraspHypothesis g;
    g.tcp = Eigen::Isometry3d::Identity();
    g.tcp.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI * 0.8, Eigen::Vector3d::UnitX()))
                         .toRotationMatrix();
    g.tcp.translation() = Eigen::Vector3d(0.40 + 0.1 * std::cos(yaw), 0.2 * std::sin(yaw), -0.18);
    g.initial_opening = 0.068;
    skills::GraspPlan plan;
    if (skills::plan_grasp(g, world, robot::kHome, skills::AttemptSettings{}, 7, plan) !=
        skills::GraspPlanStatus::ok)
      continue;
    ++planned;
    const Eigen::Matrix3d first = robot::fk_tcp(plan.approach_to_grasp.front()).linear();
    for (const auto& q : plan.approach_to_grasp)
      EXPECT_LT(Eigen::AngleAxisd(first.transpose() * robot::fk_tcp(q).linear()).angle(), 1e-6) << "yaw " << yaw;
    // It ends on the hypothesis' pose or its turned twin (same grasp).
    const Eigen::Isometry3d end = robot::fk_tcp(plan.grasp);
    EXPECT_LT((end.translation() - g.tcp.translation()).norm(), 1e-6);
    EXPECT_LT(std::abs(end.linear().col(2).dot(g.tcp.linear().col(2)) - 1), 1e-9);
    EXPECT_GT(std::abs(end.linear().col(0).dot(g.tcp.linear().col(0))), 1 - 1e-9);
  }
  EXPECT_GE(planned, 12);
}
