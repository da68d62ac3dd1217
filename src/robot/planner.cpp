#include "robot/planner.hpp"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>

#include "core/rng.hpp"

namespace oac::robot {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// OMPL logs every plan at INFO level; trials print their own summaries.
void quiet_ompl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); });
}

// ompl::RNG takes a 32-bit seed; fold ours into it.
std::uint_fast32_t ompl_seed(std::uint64_t seed) {
  const std::uint64_t h = splitmix64(seed);
  return static_cast<std::uint_fast32_t>((h ^ (h >> 32)) & 0xffffffffULL);
}

// Uniform sampling of the joint box from our own engine (OMPL's default
// sampler seeds itself from a process-wide generator shared by all threads).
class SeededJointSampler : public ob::StateSampler {
 public:
  SeededJointSampler(const ob::StateSpace* space, std::uint64_t seed)
      : ob::StateSampler(space), engine_(seed),
        bounds_(space->as<ob::RealVectorStateSpace>()->getBounds()) {}

  void sampleUniform(ob::State* state) override {
    auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t i = 0; i < bounds_.low.size(); ++i) v[i] = engine_.uniform(bounds_.low[i], bounds_.high[i]);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const auto* c = near->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t i = 0; i < bounds_.low.size(); ++i)
      v[i] = engine_.uniform(std::max(bounds_.low[i], c[i] - distance), std::min(bounds_.high[i], c[i] + distance));
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const auto* c = mean->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t i = 0; i < bounds_.low.size(); ++i)
      v[i] = std::clamp(engine_.normal(c[i], stddev), bounds_.low[i], bounds_.high[i]);
  }

 private:
  Rng engine_;
  ob::RealVectorBounds bounds_;
};

// RRT-Connect with its own RNG seeded and a nearest-neighbour structure that
// has no randomness (OMPL's default GNAT picks pivots with a globally seeded
// RNG; exact either way, but only the linear scan is tie-proof).
class SeededRRTConnect : public og::RRTConnect {
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& si, std::uint64_t seed) : og::RRTConnect(si) {
    rng_.setLocalSeed(ompl_seed(seed));
  }
  void setup() override {
    if (!tStart_) tStart_ = std::make_shared<ompl::NearestNeighborsLinear<Motion*>>();
    if (!tGoal_) tGoal_ = std::make_shared<ompl::NearestNeighborsLinear<Motion*>>();
    og::RRTConnect::setup();
  }
};

// The simplifier draws the shortcut points from its own RNG.
class SeededPathSimplifier : public og::PathSimplifier {
 public:
  SeededPathSimplifier(const ob::SpaceInformationPtr& si, std::uint64_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(ompl_seed(seed));
  }
};

class WorldValidityChecker : public ob::StateValidityChecker {
 public:
  WorldValidityChecker(const ob::SpaceInformationPtr& si, const CollisionWorld& world, double jaw)
      : ob::StateValidityChecker(si), world_(world), jaw_(jaw) {}
  bool isValid(const ob::State* state) const override {
    ++checks_;
    if (!si_->satisfiesBounds(state)) return false;
    return !world_.in_collision(to_joints(state), jaw_);
  }
  long long checks() const { return checks_; }
  static Joints to_joints(const ob::State* state) {
    const auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    Joints q;
    for (std::size_t i = 0; i < 6; ++i) q[i] = v[i];
    return q;
  }

 private:
  const CollisionWorld& world_;
  double jaw_;
  mutable long long checks_ = 0;  // one checker per plan, used by one thread
};

bool finite(const Joints& q) {
  return std::all_of(q.begin(), q.end(), [](double v) { return std::isfinite(v); });
}

std::string describe(const std::optional<CollisionPair>& p) {
  if (!p) return "";
  return std::string(to_string(p->kind)) + " collision: " + p->robot_geom + " / " + p->other;
}

double joint_norm(const Joints& a, const Joints& b) {
  double s = 0;
  for (std::size_t i = 0; i < 6; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

}  // namespace

const char* to_string(PlanStatus s) { return s == PlanStatus::found ? "found" : "no_path"; }

const char* to_string(NoPathReason r) {
  switch (r) {
    case NoPathReason::none: return "none";
    case NoPathReason::invalid_request: return "invalid_request";
    case NoPathReason::start_invalid: return "start_invalid";
    case NoPathReason::goal_invalid: return "goal_invalid";
    case NoPathReason::timeout: return "timeout";
  }
  return "?";
}

const char* to_string(StraightLineStatus s) {
  switch (s) {
    case StraightLineStatus::ok: return "ok";
    case StraightLineStatus::unreachable: return "unreachable";
    case StraightLineStatus::branch_jump: return "branch_jump";
    case StraightLineStatus::collision: return "collision";
  }
  return "?";
}

PlanResult plan_rrt_connect(const CollisionWorld& world, const Joints& start, const Joints& goal,
                            const PlannerOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  auto fail = [&](NoPathReason reason, std::string detail) {
    result.status = PlanStatus::no_path;
    result.reason = reason;
    result.detail = std::move(detail);
    result.waypoints.clear();
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
  };
  try {
    if (!finite(start) || !finite(goal)) return fail(NoPathReason::invalid_request, "non-finite joint value");
    if (!(options.motion_resolution > 0) || options.max_iterations <= 0)
      return fail(NoPathReason::invalid_request, "motion_resolution and max_iterations must be positive");
    if (!(options.jaw_opening >= 0 && options.jaw_opening <= PG70::max_opening + 1e-9))
      return fail(NoPathReason::invalid_request, "jaw opening outside the fingers' range");
    if (!within_limits(start)) return fail(NoPathReason::start_invalid, "start outside the joint limits");
    if (!within_limits(goal)) return fail(NoPathReason::goal_invalid, "goal outside the joint limits");
    if (auto p = world.first_collision(start, options.jaw_opening)) return fail(NoPathReason::start_invalid, describe(p));
    if (auto p = world.first_collision(goal, options.jaw_opening)) return fail(NoPathReason::goal_invalid, describe(p));
    if (start == goal) {
      result.status = PlanStatus::found;
      result.waypoints = {start};
      return result;
    }
    quiet_ompl();

    auto space = std::make_shared<ob::RealVectorStateSpace>(6);
    ob::RealVectorBounds bounds(6);
    for (std::size_t i = 0; i < 6; ++i) {
      bounds.setLow(static_cast<unsigned>(i), kJointMin[i]);
      bounds.setHigh(static_cast<unsigned>(i), kJointMax[i]);
    }
    space->setBounds(bounds);
    // OMPL states the resolution as a fraction of the space's extent.
    space->setLongestValidSegmentFraction(options.motion_resolution / space->getMaximumExtent());
    // Every sampler this plan allocates gets its own stream, in allocation order.
    auto sampler_count = std::make_shared<std::uint64_t>(0);
    const std::uint64_t seed = options.seed;
    space->setStateSamplerAllocator([seed, sampler_count](const ob::StateSpace* s) -> ob::StateSamplerPtr {
      return std::make_shared<SeededJointSampler>(s, stream_seed(seed, label_hash("sampler") + (*sampler_count)++));
    });

    auto si = std::make_shared<ob::SpaceInformation>(space);
    auto checker = std::make_shared<WorldValidityChecker>(si, world, options.jaw_opening);
    si->setStateValidityChecker(checker);
    si->setup();

    ob::ScopedState<ob::RealVectorStateSpace> s(space), g(space);
    for (std::size_t i = 0; i < 6; ++i) {
      s[static_cast<unsigned>(i)] = start[i];
      g[static_cast<unsigned>(i)] = goal[i];
    }
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(s, g);

    auto planner = std::make_shared<SeededRRTConnect>(si, stream_seed(seed, label_hash("rrt_connect")));
    if (options.range > 0) planner->setRange(options.range);
    planner->setProblemDefinition(pdef);
    planner->setup();

    // RRT-Connect evaluates the condition once per iteration.
    int iterations = 0;
    const double time_limit = options.time_limit;
    bool timed_out = false;
    ob::PlannerTerminationCondition ptc([&]() {
      if (++iterations > options.max_iterations) return true;
      if (time_limit > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > time_limit)
        return timed_out = true;
      return false;
    });
    const ob::PlannerStatus status = planner->solve(ptc);
    result.iterations = std::min(iterations, options.max_iterations);
    if (status != ob::PlannerStatus::EXACT_SOLUTION) {
      result.collision_checks = checker->checks();
      return fail(NoPathReason::timeout,
                  timed_out ? "no path within the time limit of " + std::to_string(time_limit) + " s"
                            : "no path within " + std::to_string(options.max_iterations) + " iterations");
    }
    auto path = *pdef->getSolutionPath()->as<og::PathGeometric>();

    if (options.simplify) {
      SeededPathSimplifier simplifier(si, stream_seed(seed, label_hash("simplifier")));
      for (int round = 0; round < options.shortcut_rounds; ++round) {
        const bool reduced = simplifier.reduceVertices(path);
        const bool shortened = simplifier.shortcutPath(path);
        if (!reduced && !shortened) break;
      }
      simplifier.collapseCloseVertices(path);
      if (options.smoothing_steps > 0) simplifier.smoothBSpline(path, static_cast<unsigned>(options.smoothing_steps));
    }

    result.status = PlanStatus::found;
    for (std::size_t k = 0; k < path.getStateCount(); ++k)
      result.waypoints.push_back(WorldValidityChecker::to_joints(path.getState(static_cast<unsigned>(k))));
    // The ends are the requested configurations, bit for bit.
    result.waypoints.front() = start;
    result.waypoints.back() = goal;
    result.collision_checks = checker->checks();
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
  } catch (const std::exception& e) {
    return fail(NoPathReason::invalid_request, std::string("planner error: ") + e.what());
  }
}

bool path_is_valid(const CollisionWorld& world, const std::vector<Joints>& waypoints, double jaw_opening,
                   double resolution) {
  if (waypoints.empty()) return false;
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    const Joints& b = waypoints[k];
    const Joints& a = k == 0 ? b : waypoints[k - 1];
    const int steps = std::max(1, static_cast<int>(std::ceil(joint_norm(a, b) / resolution)));
    for (int s = k == 0 ? steps : 1; s <= steps; ++s) {
      Joints q;
      const double t = static_cast<double>(s) / steps;
      for (std::size_t i = 0; i < 6; ++i) q[i] = a[i] + t * (b[i] - a[i]);
      if (!within_limits(q, 1e-12) || world.in_collision(q, jaw_opening)) return false;
    }
  }
  return true;
}

StraightLineResult straight_tool_line(const CollisionWorld& world, const Joints& start,
                                      const Eigen::Isometry3d& tcp_goal, const StraightLineOptions& options) {
  StraightLineResult result;
  result.waypoints.push_back(start);
  auto fail = [&](StraightLineStatus status, int step) {
    result.status = status;
    result.failed_step = step;
    return result;
  };
  // Both ends are always checked (the thesis checked only these).
  if (auto p = world.first_collision(start, options.jaw_opening)) {
    result.collision = p;
    return fail(StraightLineStatus::collision, 0);
  }
  const Eigen::Isometry3d from = fk_tcp(start, options.flange_to_tcp);
  const Eigen::Quaterniond q_from(from.linear()), q_to(tcp_goal.linear());
  const double distance = (tcp_goal.translation() - from.translation()).norm();
  const double rotation = q_from.angularDistance(q_to);
  const int steps = std::max({1, static_cast<int>(std::ceil(distance / options.max_step - 1e-9)),
                              static_cast<int>(std::ceil(rotation / options.max_rotation_step - 1e-9))});
  Joints previous = start;
  for (int k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = q_from.slerp(t, q_to).toRotationMatrix();
    pose.translation() = from.translation() + t * (tcp_goal.translation() - from.translation());
    if (k == steps) pose = tcp_goal;
    // Passing the current q4 keeps the wrist still through its singularity.
    const auto candidates = with_turn_equivalents(ik_tcp(pose, options.flange_to_tcp, previous[3]));
    const auto next = choose_closest(candidates, previous);
    if (!next) return fail(StraightLineStatus::unreachable, k);
    double jump = 0;
    for (std::size_t i = 0; i < 6; ++i) jump = std::max(jump, std::abs((*next)[i] - previous[i]));
    if (jump > options.max_joint_step) return fail(StraightLineStatus::branch_jump, k);
    const bool check = options.check_every_step || k == steps;
    if (check) {
      if (auto p = world.first_collision(*next, options.jaw_opening)) {
        result.collision = p;
        return fail(StraightLineStatus::collision, k);
      }
    }
    result.waypoints.push_back(*next);
    previous = *next;
  }
  result.status = StraightLineStatus::ok;
  return result;
}

}  // namespace oac::robot
