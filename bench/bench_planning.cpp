// Planning and collision-checking cost (issue 3, performance: "a planning
// query at most 50 ms median on the complex scenes").
//
// The scene: 8 objects of the evaluation set, of different types, standing
// on the floor at random non-overlapping places in the randomiser's region
// (0.30-0.65 m x -0.30-0.30 m), the storage box, hard floor. A query plans
// home -> an approach configuration: the TCP 12-30 cm above the floor over
// the objects, pointing down within 40 degrees, reachable and collision-free
// (the closest such IK solution to home, as the grasp chooser picks it). The
// knowledge is `oracle` (the true geometry) or `perceived` (100 cubes per
// object on the objects' surfaces).
//
// BM_PlanningQuery times one query per iteration, cycling through 64 goals,
// and reports the median, 90th percentile and maximum over the 64 as
// counters (ms), with the share of plans found. Most such goals are reached
// by the straight joint segment from home (RRT-Connect's first connect);
// the _Blocked variant takes 64 goals (TCP 5-30 cm above the floor) whose
// straight segment collides, so that the planner has to search.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <vector>

#include "core/rng.hpp"
#include "robot/collision.hpp"
#include "robot/kinematics.hpp"
#include "robot/planner.hpp"
#include "robot/rx60.hpp"
#include "sim/objects.hpp"
#include "sim/world.hpp"

namespace {

using oac::Rng;
using oac::robot::CollisionWorld;
using oac::robot::Joints;
namespace robot = oac::robot;
namespace sim = oac::sim;

constexpr double kFloorZ = sim::CellLayout::floor_z;
constexpr double kOpen = robot::PG70::max_opening;
constexpr int kGoals = 64;

std::vector<sim::ObjectInstance> complex_scene(std::uint64_t seed) {
  const char* pool[] = {"mug", "box", "pan", "bottle", "cup", "can", "bowl", "toolbox", "carton", "vase", "glass", "tin"};
  Rng rng(seed, "bench_scene");
  std::vector<std::string> types(std::begin(pool), std::end(pool));
  std::vector<sim::ObjectInstance> out;
  struct Placed { double x, y, r; };
  std::vector<Placed> placed;
  while (out.size() < 8) {
    const std::size_t pick = rng.below(types.size());
    const std::string type = types[pick];
    types.erase(types.begin() + static_cast<long>(pick));
    const sim::ObjectType* t = sim::find_object_type(type);
    auto obj = sim::make_instance(*t, type);
    // Footprint radius: the bounding sphere is centred on the body origin at
    // the bottom, so it overstates tall objects; half of it keeps them apart.
    const double r = 0.5 * t->bounding_radius(obj);
    for (int attempt = 0; attempt < 1000; ++attempt) {
      const double x = rng.uniform(0.30, 0.65), y = rng.uniform(-0.30, 0.30);
      bool clear = true;
      for (const auto& p : placed) clear &= std::hypot(x - p.x, y - p.y) > r + p.r + 0.01;
      if (!clear) continue;
      const double yaw = rng.uniform(-M_PI, M_PI);
      obj.pose.pos = {x, y, kFloorZ};
      obj.pose.quat = {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
      placed.push_back({x, y, r});
      out.push_back(obj);
      break;
    }
  }
  return out;
}

std::optional<Joints> random_approach(const CollisionWorld& world, Rng& rng, double min_height = 0.12) {
  for (int attempt = 0; attempt < 1000; ++attempt) {
    Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
    const double tilt = rng.uniform(0, robot::deg(40)), azimuth = rng.uniform(-M_PI, M_PI);
    const double yaw = rng.uniform(-M_PI, M_PI);
    tcp.linear() = (Eigen::AngleAxisd(azimuth, Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))
                       .toRotationMatrix();
    tcp.translation() =
        Eigen::Vector3d(rng.uniform(0.3, 0.65), rng.uniform(-0.35, 0.35), kFloorZ + rng.uniform(min_height, 0.3));
    std::vector<Joints> free;
    for (const auto& q : robot::ik_tcp_symmetric(tcp))
      if (!world.in_collision(q, kOpen)) free.push_back(q);
    if (auto q = robot::choose_closest(free, robot::kHome)) return q;
  }
  return std::nullopt;
}

struct BenchScene {
  sim::Workcell wc;
  sim::DataPtr d;
  std::optional<CollisionWorld> oracle, perceived;
  std::vector<Joints> goals;
  int blocked_goals = 0;  // whose straight joint segment from home collides
  // Goals (TCP 5-30 cm above the floor) whose straight segment from home is
  // blocked, so that RRT-Connect has to search: the hard queries.
  std::vector<Joints> blocked;
  std::size_t cubes = 0;

  BenchScene() {
    sim::WorkcellSpec spec;
    spec.scene.floor = "hard";
    spec.scene.objects = complex_scene(1);
    wc = sim::make_workcell(spec, 0);
    d = sim::make_data(wc.model.get());
    mj_forward(wc.model.get(), d.get());
    const CollisionWorld base(wc.model.get());
    oracle = base.with_oracle_objects(d.get());
    // Perceived: 100 points per object on the surfaces of its geoms' boxes
    // (a stand-in for the 3D primitives' density on edges and faces).
    Rng rng(2, "bench_points");
    std::vector<Eigen::Vector3d> points;
    const mjModel* m = wc.model.get();
    for (int body : wc.object_body) {
      std::vector<int> geoms;
      for (int g = 0; g < m->ngeom; ++g)
        if (m->geom_bodyid[g] == body) geoms.push_back(g);
      for (int k = 0; k < 100; ++k) {
        const int g = geoms[rng.below(geoms.size())];
        double half[3];
        for (int i = 0; i < 3; ++i) half[i] = m->geom_type[g] == mjGEOM_BOX ? m->geom_size[3 * g + i] : m->geom_rbound[g] * 0.7;
        if (m->geom_type[g] == mjGEOM_CYLINDER || m->geom_type[g] == mjGEOM_CAPSULE) {
          half[0] = half[1] = m->geom_size[3 * g];
          half[2] = m->geom_size[3 * g + 1];
        }
        Eigen::Vector3d local(rng.uniform(-half[0], half[0]), rng.uniform(-half[1], half[1]), rng.uniform(-half[2], half[2]));
        const int face = static_cast<int>(rng.below(3));  // onto one face of the box
        local[face] = rng.uniform() < 0.5 ? -half[face] : half[face];
        Eigen::Matrix3d R;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) R(i, j) = d->geom_xmat[9 * g + 3 * i + j];
        points.push_back(Eigen::Vector3d(d->geom_xpos + 3 * g) + R * local);
      }
    }
    cubes = points.size();
    perceived = base.with_perceived_points(points);
    Rng goal_rng(3, "bench_goals");
    while (goals.size() < kGoals) {
      const auto q = random_approach(*oracle, goal_rng);
      if (!q || perceived->in_collision(*q, kOpen)) continue;
      goals.push_back(*q);
      blocked_goals += !robot::path_is_valid(*oracle, {robot::kHome, *q}, kOpen);
    }
    while (blocked.size() < kGoals) {
      const auto q = random_approach(*oracle, goal_rng, 0.05);
      if (!q || perceived->in_collision(*q, kOpen)) continue;
      if (!robot::path_is_valid(*oracle, {robot::kHome, *q}, kOpen)) blocked.push_back(*q);
    }
  }
};

BenchScene& scene() {
  static BenchScene s;
  return s;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double idx = p * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(idx)), hi = static_cast<std::size_t>(std::ceil(idx));
  return v[lo] + (v[hi] - v[lo]) * (idx - static_cast<double>(lo));
}

void planning_query(benchmark::State& state, bool use_perceived, bool hard) {
  BenchScene& s = scene();
  const CollisionWorld& world = use_perceived ? *s.perceived : *s.oracle;
  const std::vector<Joints>& goals = hard ? s.blocked : s.goals;
  std::vector<double> ms(kGoals, 0.0);
  std::vector<int> seen(kGoals, 0);
  int found = 0, plans = 0, most_iterations = 0;
  double checks = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    robot::PlannerOptions options;
    options.seed = k;
    const auto t0 = std::chrono::steady_clock::now();
    const auto plan = robot::plan_rrt_connect(world, robot::kHome, goals[k], options);
    const double elapsed = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(plan.waypoints.data());
    // The latest time of each goal (the later passes are warm).
    ms[k] = elapsed;
    seen[k] = 1;
    found += plan.found();
    most_iterations = std::max(most_iterations, plan.iterations);
    checks += static_cast<double>(plan.collision_checks);
    ++plans;
    k = (k + 1) % kGoals;
  }
  std::vector<double> timed;
  for (int i = 0; i < kGoals; ++i)
    if (seen[static_cast<std::size_t>(i)]) timed.push_back(ms[static_cast<std::size_t>(i)]);
  state.counters["median_ms"] = percentile(timed, 0.5);
  state.counters["p90_ms"] = percentile(timed, 0.9);
  state.counters["max_ms"] = *std::max_element(timed.begin(), timed.end());
  state.counters["found"] = static_cast<double>(found) / plans;
  state.counters["checks_per_plan"] = checks / plans;
  state.counters["most_iterations"] = most_iterations;
  if (!hard) state.counters["blocked_goals"] = s.blocked_goals;
  if (use_perceived) state.counters["cubes"] = static_cast<double>(s.cubes);
}

void BM_PlanningQuery_Oracle(benchmark::State& state) { planning_query(state, false, false); }
void BM_PlanningQuery_Perceived(benchmark::State& state) { planning_query(state, true, false); }
void BM_PlanningQuery_Oracle_Blocked(benchmark::State& state) { planning_query(state, false, true); }
BENCHMARK(BM_PlanningQuery_Oracle)->Unit(benchmark::kMillisecond)->Iterations(kGoals * 3);
BENCHMARK(BM_PlanningQuery_Perceived)->Unit(benchmark::kMillisecond)->Iterations(kGoals * 3);
BENCHMARK(BM_PlanningQuery_Oracle_Blocked)->Unit(benchmark::kMillisecond)->Iterations(kGoals * 3);

// The cost of a failure: a goal sealed in a two-layer shell of perceived
// cubes (18 and 20 cm around the TCP, 12,000 cubes), planned until the
// default iteration budget runs out.
void BM_PlanningQuery_NoPath(benchmark::State& state) {
  BenchScene& s = scene();
  const CollisionWorld base(s.wc.model.get());
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
  tcp.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  tcp.translation() = Eigen::Vector3d(0.45, 0.0, kFloorZ + 0.15);
  const Joints goal = *robot::choose_closest(robot::ik_tcp(tcp), robot::kHome);
  std::vector<Eigen::Vector3d> shell;
  for (double r : {0.18, 0.20})
    for (int i = 0; i < 60; ++i)
      for (int j = 0; j < 120; ++j) {
        const double theta = M_PI * (i + 0.5) / 60, phi = 2 * M_PI * j / 120;
        shell.push_back(tcp.translation() + r * Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                                                std::sin(theta) * std::sin(phi), std::cos(theta)));
      }
  std::vector<char> occupied(shell.size(), 0);
  for (const auto& p : base.with_perceived_points(shell).all_collisions(goal, kOpen))
    if (p.kind == robot::CollisionKind::perceived_point)
      occupied[std::stoul(p.other.substr(std::string("perceived_point_").size()))] = 1;
  std::vector<Eigen::Vector3d> cage;
  for (std::size_t k = 0; k < shell.size(); ++k)
    if (!occupied[k]) cage.push_back(shell[k]);
  const CollisionWorld world = base.with_perceived_points(cage);
  int found = 0, iterations = 0;
  for (auto _ : state) {
    const auto plan = robot::plan_rrt_connect(world, robot::kHome, goal);
    found += plan.found();
    iterations = plan.iterations;
  }
  state.counters["found"] = found;
  state.counters["iterations"] = iterations;
  state.counters["cubes"] = static_cast<double>(cage.size());
}
BENCHMARK(BM_PlanningQuery_NoPath)->Unit(benchmark::kMillisecond)->Iterations(3);

// One in_collision call: on uniformly random configurations (many end early
// on the floor or the arm itself) and on collision-free ones (every pair
// tested, the planner's common case).
void in_collision_calls(benchmark::State& state, bool use_perceived, bool free_only) {
  BenchScene& s = scene();
  const CollisionWorld& world = use_perceived ? *s.perceived : *s.oracle;
  std::vector<Joints> qs;
  Rng rng(4, "bench_configurations");
  while (qs.size() < 1024) {
    Joints q;
    for (std::size_t i = 0; i < 6; ++i) q[i] = rng.uniform(robot::kJointMin[i], robot::kJointMax[i]);
    if (!free_only || !world.in_collision(q, kOpen)) qs.push_back(q);
  }
  std::size_t k = 0;
  int hits = 0;
  for (auto _ : state) {
    hits += world.in_collision(qs[k], kOpen);
    k = (k + 1) % qs.size();
  }
  state.counters["in_collision_share"] = static_cast<double>(hits) / static_cast<double>(state.iterations());
}

void BM_InCollision_Oracle_Random(benchmark::State& state) { in_collision_calls(state, false, false); }
void BM_InCollision_Oracle_Free(benchmark::State& state) { in_collision_calls(state, false, true); }
void BM_InCollision_Perceived_Random(benchmark::State& state) { in_collision_calls(state, true, false); }
void BM_InCollision_Perceived_Free(benchmark::State& state) { in_collision_calls(state, true, true); }
BENCHMARK(BM_InCollision_Oracle_Random)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InCollision_Oracle_Free)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InCollision_Perceived_Random)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InCollision_Perceived_Free)->Unit(benchmark::kMicrosecond);

void BM_Clearance_Oracle_Free(benchmark::State& state) {
  BenchScene& s = scene();
  std::vector<Joints> qs;
  Rng rng(5, "bench_configurations");
  while (qs.size() < 256) {
    Joints q;
    for (std::size_t i = 0; i < 6; ++i) q[i] = rng.uniform(robot::kJointMin[i], robot::kJointMax[i]);
    if (!s.oracle->in_collision(q, kOpen)) qs.push_back(q);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.oracle->clearance(qs[k], kOpen));
    k = (k + 1) % qs.size();
  }
}
BENCHMARK(BM_Clearance_Oracle_Free)->Unit(benchmark::kMicrosecond);

// Building the per-cycle knowledge: the oracle from an mjData, and the cubes.
void BM_BuildWorld_Oracle(benchmark::State& state) {
  BenchScene& s = scene();
  const CollisionWorld base(s.wc.model.get());
  for (auto _ : state) benchmark::DoNotOptimize(base.with_oracle_objects(s.d.get()).known_object_geoms());
}
BENCHMARK(BM_BuildWorld_Oracle)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
