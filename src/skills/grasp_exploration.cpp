#include "skills/grasp_exploration.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>

#include "skills/observe.hpp"

namespace oac::skills {

nlohmann::json CycleCounts::to_json() const {
  nlohmann::json j{{"generated", generated}, {"processed", processed},     {"accepted", accepted},
                   {"unreachable", unreachable}, {"in_collision", in_collision}, {"no_path", no_path},
                   {"invalid", invalid},     {"wall_strategy_ms", strategy_wall_ms}};
  if (!invalid_reasons.empty()) j["invalid_reasons"] = invalid_reasons;
  return j;
}

std::map<std::string, double> ExplorationResult::metrics() const {
  std::map<std::string, double> m;
  m["attempts"] = static_cast<double>(attempts.size());
  m["attempted"] = attempts.empty() ? 0.0 : 1.0;
  for (const char* k : {"successful", "unstable", "collisions", "unsuccessful"}) m[k] = 0;
  double min_force_margin = 1e9, min_torque_margin = 1e9;
  for (const auto& a : attempts) {
    if (a.outcome == "success") m["successful"] += 1;
    if (a.outcome == "unstable") m["unstable"] += 1;
    if (a.outcome == "collision") m["collisions"] += 1;
    if (a.outcome == "unsuccessful") m["unsuccessful"] += 1;
    if (a.outcome != "collision") {
      min_force_margin = std::min(min_force_margin, limit_force - a.detector_max_force);
      min_torque_margin = std::min(min_torque_margin, limit_torque - a.detector_max_torque);
    }
  }
  CycleCounts total;
  for (const auto& c : cycles) {
    total.generated += c.generated;
    total.processed += c.processed;
    total.accepted += c.accepted;
    total.unreachable += c.unreachable;
    total.in_collision += c.in_collision;
    total.no_path += c.no_path;
    total.invalid += c.invalid;
  }
  m["cycles"] = static_cast<double>(cycles.size());
  m["hypotheses_generated"] = total.generated;
  m["hypotheses_processed"] = total.processed;
  m["accepted"] = total.accepted;
  m["unreachable"] = total.unreachable;
  m["in_collision"] = total.in_collision;
  m["no_path"] = total.no_path;
  m["invalid_grasps"] = total.invalid;
  // Margin of the F/T detector on motions that met nothing: how far the
  // arm's own acceleration peaks stayed below L_force and L_torque.
  if (min_force_margin < 1e9) {
    m["detector_force_margin_n"] = min_force_margin;
    m["detector_torque_margin_nm"] = min_torque_margin;
  }
  return m;
}

nlohmann::json ExplorationResult::to_json() const {
  nlohmann::json j;
  j["attempts"] = nlohmann::json::array();
  for (const auto& a : attempts) j["attempts"].push_back(a.to_json());
  j["cycles"] = nlohmann::json::array();
  for (const auto& c : cycles) j["cycles"].push_back(c.to_json());
  j["strategy"] = {{"name", strategy.name}, {"version", strategy.version},
                   {"observation", strategy.needs.oracle ? "oracle" : "sensors"}};
  if (!strategy_error.empty()) j["strategy_error"] = strategy_error;
  return j;
}

void settle_scene(harness::TrialContext& ctx, RobotSession& robot, double max_seconds) {
  require_robot_of(ctx, robot);
  const auto& wc = ctx.workcell;
  Rng layout = scene_layout_rng(ctx);
  sim::place_random_objects(wc, ctx.data, layout);
  mj_forward(ctx.model(), ctx.data);
  const double t_end = ctx.data->time + max_seconds;
  double still_since = -1;
  while (ctx.data->time < t_end) {
    for (int k = 0; k < 10; ++k) robot.step();
    const auto motion = sim::object_motion(wc, ctx.data);
    if (motion.max_linear_speed < 0.005 && motion.max_angular_speed < 0.05) {
      if (still_since < 0) still_since = ctx.data->time;
      if (ctx.data->time - still_since > 0.2) return;
    } else {
      still_since = -1;
    }
  }
}

namespace {

// The planner's knowledge of one cycle: the world it checks against, and the
// worlds without one perceived object or without the points near a target
// point, made when a grasp asks for them.
class CycleWorld {
 public:
  CycleWorld(const robot::CollisionWorld& cell, SceneKnowledge knowledge, const mjData* d,
             const strategies::Proposal& first)
      : cell_(cell), knowledge_(knowledge),
        world_(knowledge == SceneKnowledge::oracle      ? cell.with_oracle_objects(d)
               : knowledge == SceneKnowledge::perceived ? cell.with_perceived_points(first.perceived_points)
                                                        : cell.without_objects()),
        points_(first.perceived_points), objects_(first.perceived_objects) {}

  const robot::CollisionWorld& for_grasp(const strategies::ProposedGrasp& g) {
    if (knowledge_ != SceneKnowledge::perceived) return world_;
    if (g.target_object >= 0 && g.target_object < static_cast<int>(objects_.size())) {
      auto it = without_object_.find(g.target_object);
      if (it == without_object_.end()) {
        std::vector<Eigen::Vector3d> others;
        for (std::size_t k = 0; k < objects_.size(); ++k)
          if (static_cast<int>(k) != g.target_object) others.insert(others.end(), objects_[k].begin(), objects_[k].end());
        it = without_object_.emplace(g.target_object, cell_.with_perceived_points(others)).first;
      }
      return it->second;
    }
    if (g.target_point) {
      std::vector<Eigen::Vector3d> others;
      for (const auto& p : points_)
        if ((p - *g.target_point).norm() > g.target_radius) others.push_back(p);
      near_point_ = cell_.with_perceived_points(others);
      return *near_point_;
    }
    return world_;
  }

 private:
  const robot::CollisionWorld& cell_;
  SceneKnowledge knowledge_;
  robot::CollisionWorld world_;
  std::vector<Eigen::Vector3d> points_;
  std::vector<std::vector<Eigen::Vector3d>> objects_;
  std::map<int, robot::CollisionWorld> without_object_;
  std::optional<robot::CollisionWorld> near_point_;
};

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The strategy's answer, checked for what makes the whole answer unusable.
strategies::Proposal ask(strategies::Strategy& strategy, const strategies::StrategyInfo& info,
                         const strategies::Observation& obs, const ExplorationSettings& s, CycleCounts& counts) {
  const auto t0 = std::chrono::steady_clock::now();
  strategies::Proposal p = strategy.propose(obs);
  counts.strategy_wall_ms += ms_since(t0);
  if (static_cast<int>(p.grasps.size()) > s.max_proposal_size)
    throw strategies::StrategyError("strategy '" + info.name + "' proposed " + std::to_string(p.grasps.size()) +
                                    " grasps in cycle " + std::to_string(obs.cycle) + "; at most " +
                                    std::to_string(s.max_proposal_size) + " are allowed (max_proposal_size)");
  return p;
}

}  // namespace

ExplorationResult explore(harness::TrialContext& ctx, RobotSession& robot, strategies::Strategy& strategy,
                          const ExplorationSettings& s, const robot::CollisionWorld& cell, Rng& sensor_noise,
                          const CycleScorer& scorer) {
  require_robot_of(ctx, robot);
  ExplorationResult out;
  out.strategy = strategy.info();
  const strategies::StrategyInfo& info = out.strategy;
  out.limit_force = s.attempt.detector.limit_force;
  out.limit_torque = s.attempt.detector.limit_torque;
  std::uint64_t plan_counter = 0;
  const auto& wc = ctx.workcell;
  // The observation's F/T reading draws its noise from a stream of its own.
  Rng observation_noise(ctx.seed, "observation_ft_noise");
  // The objects' poses at the start, for reset_scene_after_attempt.
  std::vector<double> start_qpos(ctx.data->qpos, ctx.data->qpos + ctx.model()->nq);
  auto reset_objects = [&] {
    for (std::size_t k = 0; k < wc.object_body.size(); ++k) {
      if (wc.object_qpos[k] < 0) continue;
      std::copy_n(start_qpos.begin() + wc.object_qpos[k], 7, ctx.data->qpos + wc.object_qpos[k]);
      std::fill_n(ctx.data->qvel + wc.object_dof[k], 6, 0.0);
    }
    mj_forward(ctx.model(), ctx.data);
  };
  const std::uint64_t trial_seed = ctx.seed;
  strategies::TrialStart start;
  start.trial = ctx.index;
  start.named_stream = [trial_seed](const char* stream) { return Rng(trial_seed, stream); };
  start.stream_seed = [trial_seed](std::uint64_t stream) { return oac::stream_seed(trial_seed, stream); };
  start.work_dir = ctx.run_dir;
  // The attempt's settings for a grasp: the cycle's, or a copy in `own` with
  // the grasp's own approach distance.
  auto attempt_for = [&s](const strategies::ProposedGrasp& g, AttemptSettings& own) -> const AttemptSettings& {
    if (!g.approach_distance) return s.attempt;
    own = s.attempt;
    own.approach_distance = *g.approach_distance;
    return own;
  };
  std::vector<strategies::AttemptFeedback> feedback;
  try {
    strategy.begin_trial(start);
    // Again after begin_trial: an external strategy knows its name and
    // version only once its process has said hello (external.hpp).
    out.strategy = strategy.info();
    for (int cycle = 0; cycle < s.max_cycles && static_cast<int>(out.attempts.size()) < s.max_attempts; ++cycle) {
      mj_forward(ctx.model(), ctx.data);
      render::StereoFrame frame;
      strategies::Observation obs =
          observe(ctx, robot, info.needs, cycle, observation_noise, scorer ? &frame : nullptr);
      if (scorer) scorer(ctx, cycle, frame, obs.calibration);
      obs.earlier = feedback;
      CycleCounts counts;
      strategies::Proposal proposal = ask(strategy, info, obs, s, counts);
      CycleWorld world(cell, s.knowledge, ctx.data, proposal);
      struct Accepted {
        strategies::ProposedGrasp grasp;
        int rank;
        GraspPlan plan;
      };
      std::vector<Accepted> accepted;
      int rank = 0;
      for (int batch = 0; static_cast<int>(accepted.size()) < s.per_cycle && counts.processed < s.max_processed_per_cycle;
           ++batch) {
        if (batch > 0) {
          obs.batch = batch;
          proposal = ask(strategy, info, obs, s, counts);
        }
        if (proposal.grasps.empty()) break;
        counts.generated += static_cast<int>(proposal.grasps.size());
        for (const auto& g : proposal.grasps) {
          const int this_rank = rank++;
          if (static_cast<int>(accepted.size()) >= s.per_cycle || counts.processed >= s.max_processed_per_cycle) break;
          ++counts.processed;
          if (const std::string why = strategies::invalid_grasp_reason(g); !why.empty()) {
            ++counts.invalid;
            if (counts.invalid_reasons.size() < 5)
              counts.invalid_reasons.push_back("rank " + std::to_string(this_rank) + ": " + why);
            continue;
          }
          AttemptSettings own;
          GraspPlan plan;
          const auto status = plan_grasp(strategies::to_hypothesis(g), world.for_grasp(g), robot::kHome,
                                         attempt_for(g, own), stream_seed(ctx.seed, ++plan_counter), plan);
          if (status == GraspPlanStatus::unreachable) ++counts.unreachable;
          else if (status == GraspPlanStatus::in_collision) ++counts.in_collision;
          else if (status == GraspPlanStatus::no_path) ++counts.no_path;
          else accepted.push_back({g, this_rank, plan});
        }
      }
      counts.accepted = static_cast<int>(accepted.size());
      {
        std::vector<strategies::ProposedGrasp> chosen;
        for (const auto& a : accepted) chosen.push_back(a.grasp);
        const auto t0 = std::chrono::steady_clock::now();
        const cv::Mat picture = strategy.accepted(obs, chosen);
        counts.strategy_wall_ms += ms_since(t0);
        if (!picture.empty() && !ctx.image_dir.empty())
          out.images.push_back(save_trial_picture(
              ctx, cycle_label(cycle, info.picture_kind.empty() ? info.name : info.picture_kind), picture));
      }
      out.cycles.push_back(counts);
      if (accepted.empty()) break;  // nothing executable: the strategy has run dry
      for (const auto& a : accepted) {
        if (static_cast<int>(out.attempts.size()) >= s.max_attempts) break;
        AttemptSettings own;
        auto result =
            execute_grasp(ctx, robot, a.plan, strategies::to_hypothesis(a.grasp), attempt_for(a.grasp, own), sensor_noise);
        result.strategy = info.name;
        result.strategy_version = info.version;
        result.cycle = cycle;
        result.rank = a.rank;
        result.score = a.grasp.score;
        result.strategy_wall_ms = counts.strategy_wall_ms;
        out.attempts.push_back(result);
        strategies::AttemptFeedback f;
        f.attempt = static_cast<int>(out.attempts.size()) - 1;
        f.cycle = cycle;
        f.rank = a.rank;
        f.label = a.grasp.label;
        f.outcome = result.outcome;
        f.tcp = a.grasp.tcp;
        f.finger_distance = result.finger_after_grasp;
        f.finger_distance_home = result.finger_home;
        f.ft_peak_force = result.detector_max_force;
        f.ft_peak_torque = result.detector_max_torque;
        feedback.push_back(f);
        strategy.outcome(f);
        if (s.reset_scene_after_attempt) {
          reset_objects();
          continue;
        }
        // A success or an unstable grasp changed the scene: observe again.
        if (result.outcome == "success" || result.outcome == "unstable") break;
      }
      // The scene is the same after every attempt: one cycle tests its list.
      if (s.reset_scene_after_attempt) break;
    }
    out.report = strategy.end_trial();
  } catch (const strategies::StrategyError& e) {
    out.strategy_error = e.what();
  }
  return out;
}

}  // namespace oac::skills
