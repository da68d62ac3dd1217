// `discovery_by_doing` ([G] §5.1, Fig. 5; deliverable §4.2): a pusher that
// should clear its path of boxes learns OACs by doing, asking a teacher when
// none of its OACs is performable, then induces STRIPS-like rules from its
// cause-effect pairs and plans with them on arrangements it has not seen.
// Everything the agent knows comes from the rendered top view and its own
// drives; the boxes' true cells only score. docs/discovery.md.
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "experiments/experiments.hpp"
#include "experiments/session.hpp"
#include "learning/discovery.hpp"

namespace oac::experiments {

namespace {

using harness::ParamKind;
using namespace oac::learning;

nlohmann::json grid_json(const LaneGrid& g) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& row : g) a.push_back({row[0] ? 1 : 0, row[1] ? 1 : 0});
  return a;
}

nlohmann::json trial_json(const OacTrial& t) {
  return {{"step", t.step},         {"episode", t.episode},     {"oac", t.oac},
          {"situation", t.situation}, {"code_lines", t.code_lines}, {"asked_teacher", t.asked_teacher},
          {"p", t.p},               {"phi_s", t.phi_s_before},  {"success", t.success}, {"stuck", t.stuck},
          {"outcome", t.outcome},   {"expected", t.expected_before}};
}

// Runs a plan in the world, checking every step's prediction against what
// the robot then sees; true when the goal row is reached as predicted.
bool execute_plan(ClearingWorld& world, const std::vector<Rule>& rules, const std::vector<PushAction>& plan, int goal_row,
                  nlohmann::json& log) {
  for (PushAction a : plan) {
    const View before = perceive_view(world);
    const LaneGrid grid = occupancy(before);
    const Rule* rule = nullptr;
    for (const auto& r : rules)
      if (r.action == a) rule = &r;
    nlohmann::json step = {{"action", action_name(a)}, {"row", before.robot_row}};
    if (!rule || !rule_applies(*rule, grid, before.robot_row)) {
      step["result"] = "precondition_not_seen";
      log.push_back(step);
      return false;
    }
    const LaneGrid predicted = apply_rule(*rule, grid, before.robot_row);
    world.perform(a);
    const View after = perceive_view(world);
    const bool as_predicted = after.robot_row == before.robot_row + rule->robot_moved &&
                              same_on_corridor(rule_window(occupancy(after), before.robot_row), rule_window(predicted, before.robot_row));
    step["result"] = as_predicted ? "as_predicted" : "surprise";
    log.push_back(step);
    if (!as_predicted) return false;
  }
  return world.robot_row() >= goal_row;
}

harness::TrialResult run_discovery(harness::TrialContext& ctx) {
  const auto& p = ctx.params;
  ClearingWorldSpec spec;
  spec.rows = p.integer("rows");
  spec.box_mass = p.num("box_mass");
  spec.box_friction = p.num("box_friction");
  spec.pusher_force = p.num("pusher_force_n");
  spec.walk_force = p.num("walk_force_n");
  ClearingWorld world(spec);
  OacParams op;
  op.phi_s_lowering = p.num("phi_s_lowering");
  op.phi_s_min = p.num("phi_s_min");
  op.phi_b = p.num("phi_b");
  op.boredom_repeats = p.integer("boredom_repeats");
  op.retry_below_n = p.integer("retry_below_n");
  op.window = p.integer("forgetting_window");
  DiscoveryAgent agent(op, corridor_teacher);

  const int goal = spec.rows - 1;
  const int episodes = p.integer("episodes");
  const int max_steps = p.integer("max_steps_per_episode");
  Rng arrangement_rng(ctx.seed, "training_arrangements");
  std::vector<LaneGrid> seen;
  nlohmann::json trials = nlohmann::json::array(), episode_log = nlohmann::json::array();
  std::vector<int> requests_per_episode;
  std::map<std::string, nlohmann::json> phi_s_history, model_error_history;
  int reached = 0, stuck = 0;
  harness::TrialResult r;
  for (int e = 0; e < episodes; ++e) {
    // [G]: the robot first walks over empty space, so the innate Go has a
    // model of free walking before it meets a box.
    const LaneGrid boxes = e == 0 && p.flag("first_episode_empty")
                               ? LaneGrid(spec.rows, {false, false})
                               : ClearingWorld::random_arrangement(spec, p.num("p_path"), p.num("p_left"), arrangement_rng);
    seen.push_back(boxes);
    world.reset(boxes);
    const int requests_before = agent.teacher_requests();
    int steps = 0;
    while (world.robot_row() < goal && steps < max_steps) {
      const OacTrial t = agent.step(world, e);
      trials.push_back(trial_json(t));
      if (t.stuck) {
        ++stuck;
        break;
      }
      phi_s_history[t.oac].push_back(t.phi_s_before);
      model_error_history[t.oac].push_back(t.p);
      ++steps;
    }
    const bool done = world.robot_row() >= goal;
    reached += done ? 1 : 0;
    requests_per_episode.push_back(agent.teacher_requests() - requests_before);
    episode_log.push_back({{"boxes", grid_json(boxes)}, {"steps", steps}, {"reached_goal", done},
                           {"teacher_requests", requests_per_episode.back()}});
    if (!ctx.image_dir.empty() && e < 3) {
      char label[32];
      std::snprintf(label, sizeof label, "episode%02d_end", e);
      r.images.push_back(save_trial_picture(ctx, label, world.last_view()));
    }
  }

  // The rules from the experienced cause-effect pairs, and plans with them on
  // arrangements the agent has not seen.
  const auto rules = induce_rules(agent.experience());
  Rng test_rng(ctx.seed, "test_arrangements");
  const int tests = p.integer("test_arrangements");
  int planned = 0, plan_ok = 0;
  double plan_steps = 0;
  nlohmann::json test_log = nlohmann::json::array();
  for (int k = 0; k < tests; ++k) {
    LaneGrid boxes;
    do {
      boxes = ClearingWorld::random_arrangement(spec, p.num("p_path"), p.num("p_left"), test_rng);
    } while (std::find(seen.begin(), seen.end(), boxes) != seen.end());
    world.reset(boxes);
    const View start = perceive_view(world);
    const auto plan = plan_clearing(rules, occupancy(start), start.robot_row, goal, 4 * spec.rows);
    nlohmann::json entry = {{"boxes", grid_json(boxes)}, {"perceived", grid_json(occupancy(start))}};
    nlohmann::json steps = nlohmann::json::array();
    bool ok = false;
    if (plan) {
      ++planned;
      plan_steps += static_cast<double>(plan->size());
      ok = execute_plan(world, rules, *plan, goal, steps);
      // Scored by the truth as well: the path lane ahead of the goal is clear.
    }
    const LaneGrid truth = world.true_occupancy();
    bool path_clear = true;
    for (int row = 1; row < goal; ++row) path_clear = path_clear && !truth[row][0];
    entry["planned"] = plan.has_value();
    entry["steps"] = steps;
    entry["reached_goal"] = ok;
    entry["path_clear_truth"] = path_clear;
    test_log.push_back(entry);
    plan_ok += ok && path_clear ? 1 : 0;
  }

  const int half = episodes / 2;
  double early = 0, late = 0;
  for (int e = 0; e < episodes; ++e) (e < half ? early : late) += requests_per_episode[e];
  r.metrics["teacher_requests"] = agent.teacher_requests();
  r.metrics["teacher_requests_first_half"] = early;
  r.metrics["teacher_requests_second_half"] = late;
  r.metrics["failures"] = agent.failures();
  r.metrics["episodes_reaching_goal"] = reached;
  r.metrics["episodes_stuck"] = stuck;
  r.metrics["oacs"] = static_cast<double>(agent.oacs().size());
  r.metrics["rules_learned"] = static_cast<double>(rules.size());
  r.metrics["plan_success"] = tests > 0 ? static_cast<double>(plan_ok) / tests : 0.0;
  r.metrics["plans_found"] = planned;
  r.metrics["plan_steps_mean"] = planned ? plan_steps / planned : 0.0;
  // [G] Fig. 5B analogue: PFR's inner-model error P over its performances.
  for (const auto& o : agent.oacs()) {
    if (o.action != PushAction::push_from_right) continue;
    const auto& hist = model_error_history[o.name()];
    if (hist.empty()) continue;
    const std::size_t n = hist.size(), k = std::min<std::size_t>(3, n);
    double first = 0, last = 0;
    for (std::size_t i = 0; i < k; ++i) first += hist[i].get<double>(), last += hist[n - 1 - i].get<double>();
    r.metrics["pfr_model_error_first"] = first / k;
    r.metrics["pfr_model_error_last"] = last / k;
    r.metrics["pfr_phi_s_final"] = o.phi_s;
    r.metrics["pfr_performed"] = o.n;
  }
  nlohmann::json oacs = nlohmann::json::array();
  for (const auto& o : agent.oacs()) {
    nlohmann::json refuted = nlohmann::json::array();
    for (const auto& s : o.refuted) refuted.push_back(to_string(s));
    nlohmann::json attended = nlohmann::json::array();
    for (const auto& a : o.attended) attended.push_back(to_string(a));
    oacs.push_back({{"name", o.name()}, {"attended", attended}, {"refuted", refuted}, {"n", o.n}, {"phi_s", o.phi_s},
                    {"sigma", o.sigma}, {"expected", std::vector<double>(o.expected.data(), o.expected.data() + o.expected.size())},
                    {"phi_s_history", phi_s_history[o.name()]}, {"p_history", model_error_history[o.name()]}});
  }
  nlohmann::json rule_list = nlohmann::json::array();
  for (const auto& rule : rules) rule_list.push_back(rule.describe());
  r.details = {{"trials", trials}, {"episodes", episode_log}, {"oacs", oacs}, {"rules", rule_list}, {"tests", test_log},
               {"teacher_requests_per_episode", requests_per_episode}};
  r.sim_time = world.simulated_time();
  return r;
}

}  // namespace

harness::Experiment discovery_by_doing_experiment() {
  harness::Experiment e;
  e.name = "discovery_by_doing";
  e.description = "OACs learned by doing with a teacher, then STRIPS-like rules and a planner clear new box arrangements ([G] §5.1).";
  e.source = "[G] Wörgötter et al. §5, §5.1 (box, Fig. 5), seed lines 2128-2477; deliverable §4.2";
  auto num = [&](const char* n, double v, const char* unit, const char* meaning, const char* source, double lo, double hi) {
    e.params.push_back({n, ParamKind::Number, v, unit, meaning, source, lo, hi, {}});
  };
  auto integer = [&](const char* n, int v, const char* unit, const char* meaning, const char* source, int lo, int hi) {
    e.params.push_back({n, ParamKind::Integer, static_cast<double>(v), unit, meaning, source, lo, hi, {}});
  };
  integer("episodes", 12,
          "", "training arrangements, one after the other; the agent keeps what it learned",
          "ours", 1, 1000);
  integer("rows", 7, "", "cells along the corridor (row 0 start, the last the goal)", "ours", 3, 20);
  integer("max_steps_per_episode", 40, "", "OAC performances allowed per arrangement", "ours", 1, 10000);
  integer("test_arrangements", 4,
          "", "unseen arrangements cleared by the planner with the learned rules",
          "ours", 0, 100);
  num("p_path", 0.5, "", "probability of a box on each path row", "ours", 0, 1);
  num("p_left", 0.4, "", "probability of a box beside a path box", "ours", 0, 1);
  e.params.push_back({"first_episode_empty", ParamKind::Bool, true,
                      "", "the first corridor has no boxes: Go first learns free walking",
                      "[G] §5.1", std::nullopt, std::nullopt, {}});
  num("box_mass", 0.4, "kg", "mass of each box", "ours", 0.05, 5);
  num("box_friction", 0.5, "", "box-floor friction coefficient", "ours", 0.05, 1.5);
  num("pusher_force_n", 3.0,
      "N", "drive force limit for pushes: more than one box resists, less than two",
      "ours", 0.1, 100);
  num("walk_force_n", 1.0, "N", "drive force limit while walking (Go): less than a box resists", "ours", 0.1, 100);
  num("phi_s_lowering", 0.5,
      "", "factor that lowers Φ_S after a success ([G] §5 box, line 25)",
      "ours ([G] gives no value)", 0.05, 1);
  num("phi_s_min", 0.25, "", "the lowest Φ_S (above the outcomes' spread)", "ours", 0, 10);
  num("phi_b", 0.0, "", "Φ_B: boredom when σ < Φ_B (0 turns it off)", "[G] §5 box, line 4", 0, 10);
  integer("boredom_repeats", 10,
          "", "B large: boredom after this many performances in a row",
          "[G] §5 box, line 4", 1, 1000);
  integer("retry_below_n", 3,
          "", "N small: a failed OAC is retried while N is below this",
          "[G] §5 box, line 8", 0, 1000);
  integer("forgetting_window", 8, "", "successful outcomes the inner model averages (forgetting)", "[G] §5", 1, 1000);
  e.metrics = {
      {"teacher_requests", "", "questions to the teacher when no OAC was performable, over the training episodes ([G] §5.1 box, line 15)"},
      {"teacher_requests_first_half", "", "teacher requests in the first half of the episodes"},
      {"teacher_requests_second_half", "", "teacher requests in the second half: fewer than in the first is the learning"},
      {"failures", "", "performances whose unpredictability P was not below Φ_S: surprises ([G] box, line 28)"},
      {"episodes_reaching_goal", "", "training episodes in which the robot reached the goal row"},
      {"episodes_stuck", "", "training episodes given up: the teacher named an OAC that had already failed twice there"},
      {"oacs", "", "OACs in memory at the end ([G] §5)"},
      {"rules_learned", "", "STRIPS-like rules induced from the successful cause-effect pairs (deliverable §4.2)"},
      {"plan_success", "", "share of the unseen test arrangements the rule-based plan cleared, checked against the true boxes"},
      {"plans_found", "", "test arrangements for which the search over the rules found a plan"},
      {"plan_steps_mean", "", "mean number of actions of the plans found"},
      {"pfr_model_error_first", "", "push-from-right's unpredictability P = |ΔO - <ΔO>|, mean of its first three performances ([G] Table 1; Fig. 5B analogue)"},
      {"pfr_model_error_last", "", "push-from-right's P, mean of its last three performances"},
      {"pfr_phi_s_final", "", "push-from-right's success threshold Φ_S at the end (lowered after each success, box line 25)"},
      {"pfr_performed", "", "push-from-right's performances in life, N ([G] Table 1)"},
  };
  e.run_trial = run_discovery;
  return e;
}

}  // namespace oac::experiments
