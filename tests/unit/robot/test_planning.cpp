// Motion planning (issue 3, thesis [F] §5.2): RRT-Connect home -> approach in
// a cluttered cell, its determinism under threads, the no_path reasons, path
// simplification, and the straight tool line approach -> grasp.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <thread>

#include "core/rng.hpp"
#include "robot/collision.hpp"
#include "robot/kinematics.hpp"
#include "robot/planner.hpp"
#include "robot/rx60.hpp"
#include "sim/world.hpp"

using namespace oac;
using robot::CollisionWorld;
using robot::Joints;
using robot::NoPathReason;

namespace {

constexpr double kFloorZ = sim::CellLayout::floor_z;
constexpr double kOpen = robot::PG70::max_opening;

// Eight objects of the set standing on the floor in front of the robot, the
// tall ones (bottle, carton) in the middle of the workspace.
std::vector<sim::ObjectInstance> cluttered_scene() {
  struct Place { const char* type; double x, y, yaw; };
  const Place places[] = {{"mug", 0.35, -0.25, 0.3},   {"box", 0.45, -0.10, 1.0},   {"bottle", 0.52, 0.05, 0.0},
                          {"cup", 0.40, 0.17, 2.0},    {"can", 0.60, -0.25, 0.0},   {"bowl", 0.62, 0.22, 0.0},
                          {"carton", 0.33, 0.03, 0.4}, {"toolbox", 0.50, 0.36, 0.2}};
  std::vector<sim::ObjectInstance> out;
  for (const auto& p : places) {
    auto obj = sim::make_instance(*sim::find_object_type(p.type), std::string(p.type));
    obj.pose.pos = {p.x, p.y, kFloorZ};
    obj.pose.quat = {std::cos(p.yaw / 2), 0, 0, std::sin(p.yaw / 2)};
    out.push_back(obj);
  }
  return out;
}

struct Scene {
  sim::Workcell wc;
  sim::DataPtr d;
  std::optional<CollisionWorld> world;
  Scene() {
    sim::WorkcellSpec spec;
    spec.scene.floor = "hard";
    spec.scene.objects = cluttered_scene();
    wc = sim::make_workcell(spec, 0);
    d = sim::make_data(wc.model.get());
    mj_forward(wc.model.get(), d.get());
    world = CollisionWorld(wc.model.get()).with_oracle_objects(d.get());
  }
};

// An approach configuration: the TCP 12-30 cm above the floor over the
// objects, pointing down within 40 degrees, collision-free.
std::optional<Joints> random_approach(const CollisionWorld& world, Rng& rng) {
  for (int attempt = 0; attempt < 1000; ++attempt) {
    Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
    const double tilt = rng.uniform(0, robot::deg(40)), azimuth = rng.uniform(-M_PI, M_PI), yaw = rng.uniform(-M_PI, M_PI);
    tcp.linear() = (Eigen::AngleAxisd(azimuth, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))
                       .toRotationMatrix();
    tcp.translation() = Eigen::Vector3d(rng.uniform(0.3, 0.65), rng.uniform(-0.35, 0.35), kFloorZ + rng.uniform(0.12, 0.3));
    std::vector<Joints> free;
    for (const auto& q : robot::ik_tcp_symmetric(tcp))
      if (!world.in_collision(q, kOpen)) free.push_back(q);
    if (auto q = robot::choose_closest(free, robot::kHome)) return q;
  }
  return std::nullopt;
}

// An approach whose straight joint-space segment from home is blocked, so the
// planner has to search.
Joints blocked_approach(const CollisionWorld& world, std::uint64_t seed) {
  Rng rng(seed);
  for (int attempt = 0; attempt < 500; ++attempt) {
    const auto q = random_approach(world, rng);
    if (q && !robot::path_is_valid(world, {robot::kHome, *q}, kOpen)) return *q;
  }
  throw std::runtime_error("no blocked approach found");
}

double path_length(const std::vector<Joints>& w) {
  double s = 0;
  for (std::size_t k = 1; k < w.size(); ++k) {
    double d = 0;
    for (std::size_t i = 0; i < 6; ++i) d += (w[k][i] - w[k - 1][i]) * (w[k][i] - w[k - 1][i]);
    s += std::sqrt(d);
  }
  return s;
}

Eigen::Isometry3d tcp_down(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

}  // namespace

TEST(Planning, FindsAPathAroundTheObjects) {
  Scene scene;
  const CollisionWorld& world = *scene.world;
  int found = 0;
  for (std::uint64_t k = 0; k < 5; ++k) {
    const Joints goal = blocked_approach(world, 100 + k);
    robot::PlannerOptions options;
    options.seed = k;
    const auto plan = robot::plan_rrt_connect(world, robot::kHome, goal, options);
    ASSERT_TRUE(plan.found()) << robot::to_string(plan.reason) << ": " << plan.detail;
    ++found;
    EXPECT_EQ(plan.reason, NoPathReason::none);
    EXPECT_EQ(plan.waypoints.front(), robot::kHome);
    EXPECT_EQ(plan.waypoints.back(), goal);
    EXPECT_GE(plan.waypoints.size(), 3u);  // the direct segment is blocked
    EXPECT_TRUE(robot::path_is_valid(world, plan.waypoints, kOpen, options.motion_resolution));
    std::printf("plan %d: %zu waypoints, %d iterations, %lld checks, %.1f ms\n", static_cast<int>(k),
                plan.waypoints.size(), plan.iterations, plan.collision_checks, 1e3 * plan.seconds);
  }
  EXPECT_EQ(found, 5);
}

TEST(Planning, SamePathForTheSameSeedWhateverOtherThreadsDo) {
  Scene scene;
  const CollisionWorld& world = *scene.world;
  const Joints goal = blocked_approach(world, 7);
  robot::PlannerOptions options;
  options.seed = 42;
  const auto reference = robot::plan_rrt_connect(world, robot::kHome, goal, options);
  ASSERT_TRUE(reference.found());
  for (int k = 0; k < 20; ++k) {
    const auto again = robot::plan_rrt_connect(world, robot::kHome, goal, options);
    EXPECT_EQ(again.waypoints, reference.waypoints);
    EXPECT_EQ(again.iterations, reference.iterations);
    EXPECT_EQ(again.collision_checks, reference.collision_checks);
  }
  // Two threads planning concurrently, one of them interleaving other seeds.
  std::vector<std::vector<Joints>> a, b;
  std::thread t1([&] {
    for (int k = 0; k < 10; ++k) a.push_back(robot::plan_rrt_connect(world, robot::kHome, goal, options).waypoints);
  });
  std::thread t2([&] {
    robot::PlannerOptions other = options;
    for (int k = 0; k < 10; ++k) {
      other.seed = 1000 + static_cast<std::uint64_t>(k);
      robot::plan_rrt_connect(world, robot::kHome, goal, other);
      b.push_back(robot::plan_rrt_connect(world, robot::kHome, goal, options).waypoints);
    }
  });
  t1.join();
  t2.join();
  for (const auto& w : a) EXPECT_EQ(w, reference.waypoints);
  for (const auto& w : b) EXPECT_EQ(w, reference.waypoints);
  // The seed is used: other seeds give other paths.
  int different = 0;
  for (std::uint64_t s = 1; s <= 5; ++s) {
    robot::PlannerOptions other = options;
    other.seed = s;
    different += robot::plan_rrt_connect(world, robot::kHome, goal, other).waypoints != reference.waypoints;
  }
  EXPECT_GE(different, 4);
}

TEST(Planning, NoPathResultsSayWhy) {
  Scene scene;
  const CollisionWorld& world = *scene.world;
  const Joints goal = blocked_approach(world, 3);
  const auto into_floor = robot::choose_closest(robot::ik_tcp(tcp_down(0.35, -0.3, kFloorZ)), robot::kHome);
  ASSERT_TRUE(into_floor);

  auto start_bad = robot::plan_rrt_connect(world, *into_floor, goal);
  EXPECT_FALSE(start_bad.found());
  EXPECT_EQ(start_bad.reason, NoPathReason::start_invalid);
  EXPECT_NE(start_bad.detail.find("floor"), std::string::npos) << start_bad.detail;

  auto goal_bad = robot::plan_rrt_connect(world, robot::kHome, *into_floor);
  EXPECT_EQ(goal_bad.reason, NoPathReason::goal_invalid);

  Joints beyond = goal;
  beyond[1] = robot::kJointMax[1] + 0.1;
  EXPECT_EQ(robot::plan_rrt_connect(world, robot::kHome, beyond).reason, NoPathReason::goal_invalid);

  robot::PlannerOptions starved;
  starved.max_iterations = 1;
  starved.range = 0.05;
  const auto timeout = robot::plan_rrt_connect(world, robot::kHome, goal, starved);
  EXPECT_EQ(timeout.status, robot::PlanStatus::no_path);
  EXPECT_EQ(timeout.reason, NoPathReason::timeout);
  EXPECT_TRUE(timeout.waypoints.empty());

  robot::PlannerOptions wrong;
  wrong.jaw_opening = 0.5;
  EXPECT_EQ(robot::plan_rrt_connect(world, robot::kHome, goal, wrong).reason, NoPathReason::invalid_request);
  Joints nan_goal = goal;
  nan_goal[2] = std::nan("");
  EXPECT_EQ(robot::plan_rrt_connect(world, robot::kHome, nan_goal).reason, NoPathReason::invalid_request);
}

TEST(Planning, SimplificationShortensAndSmoothingKeepsThePathValid) {
  Scene scene;
  const CollisionWorld& world = *scene.world;
  for (std::uint64_t k = 0; k < 3; ++k) {
    const Joints goal = blocked_approach(world, 200 + k);
    robot::PlannerOptions raw;
    raw.seed = k;
    raw.simplify = false;
    robot::PlannerOptions simplified = raw;
    simplified.simplify = true;
    robot::PlannerOptions smoothed = simplified;
    smoothed.smoothing_steps = 3;
    const auto a = robot::plan_rrt_connect(world, robot::kHome, goal, raw);
    const auto b = robot::plan_rrt_connect(world, robot::kHome, goal, simplified);
    const auto c = robot::plan_rrt_connect(world, robot::kHome, goal, smoothed);
    ASSERT_TRUE(a.found() && b.found() && c.found());
    EXPECT_LE(path_length(b.waypoints), path_length(a.waypoints) + 1e-9);
    EXPECT_LE(b.waypoints.size(), a.waypoints.size());
    EXPECT_TRUE(robot::path_is_valid(world, b.waypoints, kOpen));
    EXPECT_TRUE(robot::path_is_valid(world, c.waypoints, kOpen));
    std::printf("raw %zu waypoints %.2f rad, simplified %zu waypoints %.2f rad, smoothed %zu waypoints\n",
                a.waypoints.size(), path_length(a.waypoints), b.waypoints.size(), path_length(b.waypoints),
                c.waypoints.size());
  }
}

TEST(Planning, PlansAroundPerceivedPrimitives) {
  Scene scene;
  // A wall of perceived primitives 3 cm apart between home and the goal.
  std::vector<Eigen::Vector3d> wall;
  for (double y = -0.3; y <= 0.3; y += 0.03)
    for (double z = kFloorZ; z <= kFloorZ + 0.35; z += 0.03) wall.emplace_back(0.42, y, z);
  const CollisionWorld world = CollisionWorld(scene.wc.model.get()).with_perceived_points(wall);
  const Joints goal = blocked_approach(world, 11);
  const auto plan = robot::plan_rrt_connect(world, robot::kHome, goal);
  ASSERT_TRUE(plan.found()) << plan.detail;
  EXPECT_TRUE(robot::path_is_valid(world, plan.waypoints, kOpen));
}

TEST(Planning, StraightToolLineFromApproachToGrasp) {
  Scene scene;
  const CollisionWorld empty = CollisionWorld(scene.wc.model.get());
  const Eigen::Isometry3d grasp = tcp_down(0.4, -0.3, kFloorZ + 0.03);
  Eigen::Isometry3d approach = grasp;
  approach.translation().z() += 0.10;
  const auto q_approach = robot::choose_closest(robot::ik_tcp(approach), robot::kHome);
  ASSERT_TRUE(q_approach);
  const auto line = robot::straight_tool_line(empty, *q_approach, grasp);
  ASSERT_TRUE(line.ok()) << robot::to_string(line.status) << " at step " << line.failed_step;
  EXPECT_EQ(line.waypoints.size(), 21u);  // 10 cm in 5 mm steps
  EXPECT_EQ(line.waypoints.front(), *q_approach);
  const Eigen::Vector3d a = approach.translation(), g = grasp.translation(), dir = (g - a).normalized();
  for (std::size_t k = 0; k < line.waypoints.size(); ++k) {
    const Eigen::Isometry3d tcp = robot::fk_tcp(line.waypoints[k]);
    const Eigen::Vector3d p = tcp.translation() - a;
    EXPECT_LT((p - p.dot(dir) * dir).norm(), 1e-9);  // on the line
    EXPECT_LT(Eigen::Quaterniond(tcp.linear()).angularDistance(Eigen::Quaterniond(grasp.linear())), 1e-9);
    if (k > 0) {
      EXPECT_LE((tcp.translation() - robot::fk_tcp(line.waypoints[k - 1]).translation()).norm(), 0.005 + 1e-12);
      EXPECT_EQ(robot::branch_of(line.waypoints[k]), robot::branch_of(line.waypoints[k - 1]));
    }
  }
  EXPECT_LT((robot::fk_tcp(line.waypoints.back()).translation() - g).norm(), 1e-9);

  // Continued 5 cm into the floor: a collision on the way, named.
  Eigen::Isometry3d below = grasp;
  below.translation().z() = kFloorZ - 0.02;
  const auto into_floor = robot::straight_tool_line(empty, *q_approach, below);
  EXPECT_EQ(into_floor.status, robot::StraightLineStatus::collision);
  ASSERT_TRUE(into_floor.collision);
  EXPECT_EQ(into_floor.collision->kind, robot::CollisionKind::floor);
  EXPECT_GT(into_floor.failed_step, 0);

  // Out of reach.
  Eigen::Isometry3d far = grasp;
  far.translation().x() = 1.2;
  EXPECT_EQ(robot::straight_tool_line(empty, *q_approach, far).status, robot::StraightLineStatus::unreachable);

  // A joint-step limit below what the line needs reads as a branch jump.
  robot::StraightLineOptions strict;
  strict.max_joint_step = 1e-4;
  EXPECT_EQ(robot::straight_tool_line(empty, *q_approach, grasp, strict).status,
            robot::StraightLineStatus::branch_jump);
}

// A goal sealed in a shell of perceived cubes (two layers, 18 and 20 cm
// around the TCP, with only the cubes the robot itself occupies at the goal
// removed): the budget runs out and the result says so.
TEST(Planning, ACagedGoalRunsOutOfIterations) {
  Scene scene;
  const CollisionWorld base(scene.wc.model.get());
  const auto goal = robot::choose_closest(robot::ik_tcp(tcp_down(0.45, 0.0, kFloorZ + 0.15)), robot::kHome);
  ASSERT_TRUE(goal);
  const Eigen::Vector3d centre = robot::fk_tcp(*goal).translation();
  std::vector<Eigen::Vector3d> shell;
  for (double r : {0.18, 0.20})
    for (int i = 0; i < 60; ++i)
      for (int j = 0; j < 120; ++j) {
        const double theta = M_PI * (i + 0.5) / 60, phi = 2 * M_PI * j / 120;
        shell.push_back(centre + r * Eigen::Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                                     std::cos(theta)));
      }
  std::vector<char> occupied(shell.size(), 0);
  for (const auto& p : base.with_perceived_points(shell).all_collisions(*goal, kOpen))
    if (p.kind == robot::CollisionKind::perceived_point)
      occupied[std::stoul(p.other.substr(std::string("perceived_point_").size()))] = 1;
  std::vector<Eigen::Vector3d> cage;
  for (std::size_t k = 0; k < shell.size(); ++k)
    if (!occupied[k]) cage.push_back(shell[k]);
  const CollisionWorld world = base.with_perceived_points(cage);
  ASSERT_FALSE(world.in_collision(*goal, kOpen));
  ASSERT_FALSE(world.in_collision(robot::kHome, kOpen));
  robot::PlannerOptions options;
  options.max_iterations = 100;
  const auto plan = robot::plan_rrt_connect(world, robot::kHome, *goal, options);
  EXPECT_EQ(plan.status, robot::PlanStatus::no_path);
  EXPECT_EQ(plan.reason, NoPathReason::timeout);
  EXPECT_EQ(plan.iterations, 100);
  EXPECT_NE(plan.detail.find("100 iterations"), std::string::npos) << plan.detail;
}
