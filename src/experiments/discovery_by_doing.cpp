// `discovery_by_doing` ([G] §5.1, Fig. 5; deliverable §4.2): a pusher that
// should clear its path of boxes learns OACs by doing, asking a teacher when
// none of its OACs is performable, then induces STRIPS-like rules from its
// cause-effect pairs and plans with them on arrangements it has not seen.
// Everything the agent knows comes from the rendered top view and its own
// drives; the boxes' true cells only score. docs/discovery.md.
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "experiments/experiments.hpp"
#include "skills/session.hpp"
#include "harness/typed_params.hpp"
#include "learning/discovery.hpp"

namespace oac::experiments {

namespace {

using namespace oac::learning;

// The parameters of a discovery run. The corridor and the OAC procedure are
// the learning library's own settings, bound by name; their defaults are the
// declared ones.
struct DiscoveryParams {
  int episodes = 12;
  ClearingWorldSpec world;  // rows, box_mass, box_friction, pusher_force_n, walk_force_n
  int max_steps_per_episode = 40;
  int test_arrangements = 4;
  double p_path = 0.5;
  double p_left = 0.4;
  bool first_episode_empty = true;
  OacParams oac;  // phi_s_lowering, phi_s_min, phi_b, boredom_repeats, retry_below_n, forgetting_window

  template <class Visitor>
  void visit(Visitor& v) {
    v("episodes", episodes,
      {.meaning = "training arrangements, one after the other; the agent keeps what it learned", .source = "ours",
       .min = 1, .max = 1000});
    v("rows", world.rows,
      {.meaning = "cells along the corridor (row 0 start, the last the goal)", .source = "ours", .min = 3, .max = 20});
    v("max_steps_per_episode", max_steps_per_episode,
      {.meaning = "OAC performances allowed per arrangement", .source = "ours", .min = 1, .max = 10000});
    v("test_arrangements", test_arrangements,
      {.meaning = "unseen arrangements cleared by the planner with the learned rules", .source = "ours", .min = 0,
       .max = 100});
    v("p_path", p_path, {.meaning = "probability of a box on each path row", .source = "ours", .min = 0, .max = 1});
    v("p_left", p_left, {.meaning = "probability of a box beside a path box", .source = "ours", .min = 0, .max = 1});
    v("first_episode_empty", first_episode_empty,
      {.meaning = "the first corridor has no boxes: Go first learns free walking", .source = "[G] §5.1"});
    v("box_mass", world.box_mass, {.unit = "kg", .meaning = "mass of each box", .source = "ours", .min = 0.05, .max = 5});
    v("box_friction", world.box_friction,
      {.meaning = "box-floor friction coefficient", .source = "ours", .min = 0.05, .max = 1.5});
    v("pusher_force_n", world.pusher_force,
      {.unit = "N", .meaning = "drive force limit for pushes: more than one box resists, less than two",
       .source = "ours", .min = 0.1, .max = 100});
    v("walk_force_n", world.walk_force,
      {.unit = "N", .meaning = "drive force limit while walking (Go): less than a box resists", .source = "ours",
       .min = 0.1, .max = 100});
    v("phi_s_lowering", oac.phi_s_lowering,
      {.meaning = "factor that lowers Φ_S after a success ([G] §5 box, line 25)",
       .source = "ours ([G] gives no value)", .min = 0.05, .max = 1});
    v("phi_s_min", oac.phi_s_min,
      {.meaning = "the lowest Φ_S (above the outcomes' spread)", .source = "ours", .min = 0, .max = 10});
    v("phi_b", oac.phi_b,
      {.meaning = "Φ_B: boredom when σ < Φ_B (0 turns it off)", .source = "[G] §5 box, line 4", .min = 0, .max = 10});
    v("boredom_repeats", oac.boredom_repeats,
      {.meaning = "B large: boredom after this many performances in a row", .source = "[G] §5 box, line 4",
       .min = 1, .max = 1000});
    v("retry_below_n", oac.retry_below_n,
      {.meaning = "N small: a failed OAC is retried while N is below this", .source = "[G] §5 box, line 8",
       .min = 0, .max = 1000});
    v("forgetting_window", oac.window,
      {.meaning = "successful outcomes the inner model averages (forgetting)", .source = "[G] §5", .min = 1,
       .max = 1000});
  }
};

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

harness::TrialResult run_discovery(harness::TrialContext& ctx, const DiscoveryParams& p) {
  const ClearingWorldSpec& spec = p.world;
  ClearingWorld world(spec);
  DiscoveryAgent agent(p.oac, corridor_teacher);

  const int goal = spec.rows - 1;
  const int episodes = p.episodes;
  const int max_steps = p.max_steps_per_episode;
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
    const LaneGrid boxes = e == 0 && p.first_episode_empty
                               ? LaneGrid(spec.rows, {false, false})
                               : ClearingWorld::random_arrangement(spec, p.p_path, p.p_left, arrangement_rng);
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
      r.images.push_back(skills::save_trial_picture(ctx, label, world.last_view()));
    }
  }

  // The rules from the experienced cause-effect pairs, and plans with them on
  // arrangements the agent has not seen.
  const auto rules = induce_rules(agent.experience());
  Rng test_rng(ctx.seed, "test_arrangements");
  const int tests = p.test_arrangements;
  int planned = 0, plan_ok = 0;
  double plan_steps = 0;
  nlohmann::json test_log = nlohmann::json::array();
  for (int k = 0; k < tests; ++k) {
    LaneGrid boxes;
    do {
      boxes = ClearingWorld::random_arrangement(spec, p.p_path, p.p_left, test_rng);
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
  harness::set_params<DiscoveryParams>(e);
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
  e.run_trial = harness::with_params<DiscoveryParams>(run_discovery);
  return e;
}

}  // namespace oac::experiments
