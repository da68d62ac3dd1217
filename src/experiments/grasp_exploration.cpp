#include "experiments/grasp_exploration.hpp"

#include <map>

#include <cmath>
#include <stdexcept>

namespace oac::experiments {

nlohmann::json CycleCounts::to_json() const {
  return {{"generated", generated}, {"processed", processed}, {"accepted", accepted},
          {"unreachable", unreachable}, {"in_collision", in_collision}, {"no_path", no_path}};
}

std::map<std::string, double> ExplorationResult::metrics() const {
  std::map<std::string, double> m;
  m["attempts"] = static_cast<double>(attempts.size());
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
  }
  m["cycles"] = static_cast<double>(cycles.size());
  m["hypotheses_generated"] = total.generated;
  m["hypotheses_processed"] = total.processed;
  m["accepted"] = total.accepted;
  m["unreachable"] = total.unreachable;
  m["in_collision"] = total.in_collision;
  m["no_path"] = total.no_path;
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

int objects_in_storage(const sim::Workcell& wc, const mjData* d) {
  int n = 0;
  const double cx = sim::CellLayout::storage_box_center[0], cy = sim::CellLayout::storage_box_center[1];
  for (int body : wc.object_body) {
    const double* p = d->xipos + 3 * body;
    if (std::abs(p[0] - cx) < 0.16 && std::abs(p[1] - cy) < 0.12 && p[2] < sim::CellLayout::floor_z + 0.15) ++n;
  }
  return n;
}

ExplorationResult explore(harness::TrialContext& ctx, RobotSession& robot, const Strategy& strategy,
                          const ExplorationSettings& s, const robot::CollisionWorld& cell, Rng& sensor_noise) {
  require_robot_of(ctx, robot);
  ExplorationResult out;
  out.limit_force = s.attempt.detector.limit_force;
  out.limit_torque = s.attempt.detector.limit_torque;
  std::uint64_t plan_counter = 0;
  const auto& wc = ctx.workcell;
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
  for (int cycle = 0; cycle < s.max_cycles && static_cast<int>(out.attempts.size()) < s.max_attempts; ++cycle) {
    // Perceive: what the robot knows of the scene for planning.
    mj_forward(ctx.model(), ctx.data);
    std::vector<Eigen::Vector3d> perceived;
    if (strategy.perceive) perceived = strategy.perceive(ctx, cycle);
    if (s.knowledge == SceneKnowledge::perceived && !strategy.perceive)
      throw std::invalid_argument("scene_knowledge 'perceived' needs a strategy that perceives; '" + strategy.name +
                                  "' does not");
    const robot::CollisionWorld world = s.knowledge == SceneKnowledge::oracle      ? cell.with_oracle_objects(ctx.data)
                                        : s.knowledge == SceneKnowledge::perceived ? cell.with_perceived_points(perceived)
                                                                                   : cell.without_objects();
    // Worlds without one perceived object, made when a hypothesis targets it.
    std::vector<std::vector<Eigen::Vector3d>> objects;
    if (s.knowledge == SceneKnowledge::perceived && strategy.perceived_objects) objects = strategy.perceived_objects();
    std::map<int, robot::CollisionWorld> without_target;
    auto world_for = [&](const grasp::GraspHypothesis& g) -> const robot::CollisionWorld& {
      if (g.target_object < 0 || g.target_object >= static_cast<int>(objects.size())) return world;
      auto it = without_target.find(g.target_object);
      if (it == without_target.end()) {
        std::vector<Eigen::Vector3d> others;
        for (std::size_t k = 0; k < objects.size(); ++k)
          if (static_cast<int>(k) != g.target_object) others.insert(others.end(), objects[k].begin(), objects[k].end());
        it = without_target.emplace(g.target_object, cell.with_perceived_points(others)).first;
      }
      return it->second;
    };
    CycleCounts counts;
    std::vector<std::pair<grasp::GraspHypothesis, GraspPlan>> accepted;
    for (int batch = 0; static_cast<int>(accepted.size()) < s.per_cycle && counts.processed < s.max_processed_per_cycle;
         ++batch) {
      auto hypotheses = strategy.propose(ctx, cycle, batch);
      if (hypotheses.empty()) break;
      counts.generated += static_cast<int>(hypotheses.size());
      std::stable_sort(hypotheses.begin(), hypotheses.end(),
                       [](const auto& a, const auto& b) { return a.score > b.score; });
      for (const auto& g : hypotheses) {
        if (static_cast<int>(accepted.size()) >= s.per_cycle || counts.processed >= s.max_processed_per_cycle) break;
        ++counts.processed;
        GraspPlan plan;
        const auto status = plan_grasp(g, world_for(g), robot::kHome, s.attempt, stream_seed(ctx.seed, ++plan_counter), plan);
        if (status == GraspPlanStatus::unreachable) ++counts.unreachable;
        else if (status == GraspPlanStatus::in_collision) ++counts.in_collision;
        else if (status == GraspPlanStatus::no_path) ++counts.no_path;
        else accepted.emplace_back(g, plan);
      }
    }
    counts.accepted = static_cast<int>(accepted.size());
    out.cycles.push_back(counts);
    if (strategy.accepted) {
      std::vector<grasp::GraspHypothesis> chosen;
      for (const auto& a : accepted) chosen.push_back(a.first);
      strategy.accepted(ctx, cycle, chosen);
    }
    if (accepted.empty()) break;  // nothing executable: the strategy has run dry
    for (const auto& [g, plan] : accepted) {
      if (static_cast<int>(out.attempts.size()) >= s.max_attempts) break;
      auto result = execute_grasp(ctx, robot, plan, g, s.attempt, sensor_noise);
      out.attempts.push_back(result);
      if (s.reset_scene_after_attempt) {
        reset_objects();
        continue;
      }
      // A success or an unstable grasp changed the scene: perceive again.
      if (result.outcome == "success" || result.outcome == "unstable") break;
    }
    // The scene is the same after every attempt: one cycle tests its list.
    if (s.reset_scene_after_attempt) break;
  }
  return out;
}

}  // namespace oac::experiments
