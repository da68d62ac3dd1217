#include "learning/discovery.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <set>
#include <sstream>

namespace oac::learning {

std::string to_string(const Situation& s) {
  return std::string(s.front ? "X" : "-X") + "^" + (s.left ? "Y" : "-Y");
}

std::string to_string(const Attribute& a) {
  std::ostringstream o;
  o << (a.robot ? "robot" : "box") << "(" << (a.row_offset >= 0 ? "+" : "") << a.row_offset << "," << a.lane << ")";
  return o.str();
}

Situation View::situation() const { return {occupied(robot_row + 1, 0), occupied(robot_row + 1, 1)}; }

bool View::occupied(int row, int lane) const {
  if (row < 0 || row >= static_cast<int>(cells.size()) || lane < 0 || lane > 1) return false;
  return cells[row][lane].occupied;
}

double View::value(const Attribute& a) const {
  const int row = robot_row + a.row_offset;
  if (row < 0 || row >= static_cast<int>(cells.size())) return 0.0;
  const CellView& c = cells[row][a.lane];
  return a.robot ? c.robot : c.box;
}

View perceive_view(ClearingWorld& world) {
  View v;
  v.robot_row = world.robot_row();
  v.cells = world.perceive();
  return v;
}

LaneGrid occupancy(const View& v) {
  LaneGrid g(v.cells.size(), {false, false});
  for (std::size_t row = 0; row < v.cells.size(); ++row)
    for (int lane = 0; lane < 2; ++lane) g[row][lane] = v.cells[row][lane].occupied;
  return g;
}

std::string Oac::name() const {
  return std::string(action_name(action)) + "_" + (taught_in ? to_string(*taught_in) : std::string("(A v -A)"));
}

bool Oac::performable(const Situation& s) const {
  if (taught_in && !(*taught_in == s)) return false;
  return std::find(refuted.begin(), refuted.end(), s) == refuted.end();
}

Lesson corridor_teacher(const Situation& s) {
  // The teacher watches what the action is for: walking into the cell ahead,
  // moving the box ahead to the left, moving the box beside it away.
  if (!s.front) return {PushAction::go, {{1, 0, true}, {1, 0, false}}};
  if (!s.left) return {PushAction::push_from_right, {{1, 0, false}, {1, 1, false}}};
  return {PushAction::push_left, {{1, 1, false}}};
}

std::vector<int> rule_window(const LaneGrid& grid, int robot_row) {
  std::vector<int> w(kRuleCells, kOffCorridor);
  for (int dr = -kRuleRowsBehind; dr <= kRuleRowsAhead; ++dr)
    for (int lane = 0; lane < 2; ++lane) {
      const int row = robot_row + dr;
      if (row >= 0 && row < static_cast<int>(grid.size()))
        w[(dr + kRuleRowsBehind) * 2 + lane] = grid[row][lane] ? 1 : 0;
    }
  return w;
}

namespace {

std::string cell_name(int cell) {
  const int dr = cell / 2 - kRuleRowsBehind, lane = cell % 2;
  std::ostringstream o;
  o << "box(" << (dr >= 0 ? "+" : "") << dr << "," << lane << ")";
  return o.str();
}

}  // namespace

std::string Rule::describe() const {
  std::ostringstream o;
  o << action_name(action) << ": pre {";
  for (std::size_t i = 0; i < preconditions.size(); ++i)
    o << (i ? ", " : "") << (preconditions[i].second ? "" : "not ") << cell_name(preconditions[i].first);
  o << "} eff {";
  for (std::size_t i = 0; i < effects.size(); ++i)
    o << (i ? ", " : "") << (effects[i].second ? "" : "not ") << cell_name(effects[i].first);
  if (robot_moved) o << (effects.empty() ? "" : ", ") << "robot " << (robot_moved > 0 ? "+" : "") << robot_moved << " row";
  o << "} (" << examples << " examples)";
  return o.str();
}

std::vector<Rule> induce_rules(const std::vector<CauseEffect>& pairs, double effect_share) {
  std::vector<Rule> rules;
  for (PushAction a : {PushAction::go, PushAction::push_from_right, PushAction::push_left}) {
    std::vector<const CauseEffect*> ex;
    for (const auto& p : pairs)
      if (p.action == a) ex.push_back(&p);
    if (ex.empty()) continue;
    Rule r;
    r.action = a;
    r.examples = static_cast<int>(ex.size());
    for (int c = 0; c < kRuleCells; ++c) {
      // Cells off the corridor say nothing, either way.
      std::vector<const CauseEffect*> seen;
      for (const auto* e : ex)
        if (e->before[c] != kOffCorridor && e->after[c] != kOffCorridor) seen.push_back(e);
      if (seen.empty()) continue;
      const int v = seen[0]->before[c];
      const bool constant = std::all_of(seen.begin(), seen.end(), [&](const CauseEffect* e) { return e->before[c] == v; });
      if (constant) r.preconditions.emplace_back(c, v);
      // An effect needs most examples, not all: while Φ_S is still large a
      // performance that changed nothing can pass as a success ([G] §5.1).
      for (int value : {0, 1}) {
        const auto changed = std::count_if(seen.begin(), seen.end(), [&](const CauseEffect* e) {
          return e->before[c] != value && e->after[c] == value;
        });
        if (changed >= effect_share * static_cast<double>(seen.size())) r.effects.emplace_back(c, value);
      }
    }
    std::map<int, int> moves;
    for (const auto* e : ex) ++moves[e->robot_moved];
    r.robot_moved = std::max_element(moves.begin(), moves.end(), [](auto& x, auto& y) { return x.second < y.second; })->first;
    rules.push_back(r);
  }
  return rules;
}

bool same_on_corridor(const std::vector<int>& a, const std::vector<int>& b) {
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    if (a[i] != kOffCorridor && b[i] != kOffCorridor && a[i] != b[i]) return false;
  return a.size() == b.size();
}

bool rule_applies(const Rule& r, const LaneGrid& grid, int robot_row) {
  const auto w = rule_window(grid, robot_row);
  // Off the corridor there is free floor: it meets "no box" and nothing else.
  return std::all_of(r.preconditions.begin(), r.preconditions.end(), [&](const auto& pre) {
    return w[pre.first] == pre.second || (w[pre.first] == kOffCorridor && pre.second == 0);
  });
}

LaneGrid apply_rule(const Rule& r, const LaneGrid& grid, int robot_row) {
  LaneGrid g = grid;
  for (const auto& [cell, value] : r.effects) {
    const int row = robot_row + cell / 2 - kRuleRowsBehind, lane = cell % 2;
    if (row >= 0 && row < static_cast<int>(g.size())) g[row][lane] = value != 0;
  }
  return g;
}

std::optional<std::vector<PushAction>> plan_clearing(const std::vector<Rule>& rules, const LaneGrid& grid, int robot_row,
                                                     int goal_row, int max_steps) {
  struct Node {
    LaneGrid grid;
    int row;
    std::vector<PushAction> plan;
  };
  auto key = [](const LaneGrid& g, int row) {
    std::string k = std::to_string(row) + ":";
    for (const auto& c : g) k += static_cast<char>('0' + c[0] + 2 * c[1]);
    return k;
  };
  std::deque<Node> open{{grid, robot_row, {}}};
  std::set<std::string> seen{key(grid, robot_row)};
  while (!open.empty()) {
    Node n = std::move(open.front());
    open.pop_front();
    if (n.row >= goal_row) return n.plan;
    if (static_cast<int>(n.plan.size()) >= max_steps) continue;
    for (const auto& r : rules) {
      if (!rule_applies(r, n.grid, n.row)) continue;
      Node next{apply_rule(r, n.grid, n.row), n.row + r.robot_moved, n.plan};
      next.plan.push_back(r.action);
      if (!seen.insert(key(next.grid, next.row)).second) continue;
      open.push_back(std::move(next));
    }
  }
  return std::nullopt;
}

DiscoveryAgent::DiscoveryAgent(OacParams params, Teacher teacher) : params_(params), teacher_(std::move(teacher)) {
  // Line 1, and [G] §5.1: the robot "assumes that it can move forward
  // regardless of any visual input" - an innate Go on anything, watching the
  // cell it walks into.
  Oac go;
  go.action = PushAction::go;
  go.attended = {{1, 0, true}, {1, 0, false}};
  go.expected = Eigen::VectorXd::Zero(2);
  go.sigma = go.phi_s = go.phi_b = params_.phi_large;
  go.phi_b = params_.phi_b;
  oacs_.push_back(go);
}

int DiscoveryAgent::new_oac(const Lesson& lesson, const Situation& s) {
  // The teacher may name an OAC the agent already has here: then it is that one.
  for (std::size_t i = 0; i < oacs_.size(); ++i)
    if (oacs_[i].action == lesson.action && oacs_[i].taught_in && *oacs_[i].taught_in == s) return static_cast<int>(i);
  Oac o;
  o.action = lesson.action;
  o.attended = lesson.attended;
  o.taught_in = s;
  // Line 16: N = B = <O'> = 0, Φ_S = Φ_B = σ = large.
  o.expected = Eigen::VectorXd::Zero(static_cast<int>(lesson.attended.size()));
  o.sigma = o.phi_s = params_.phi_large;
  o.phi_b = params_.phi_b;
  oacs_.push_back(o);
  return static_cast<int>(oacs_.size()) - 1;
}

void DiscoveryAgent::judge(Oac& oac, const Eigen::VectorXd& outcome, const Situation& s, OacTrial& t) {
  // Line 22: P = |O' - <O'>| (the absolute outcome, as [G] Fig. 5B).
  t.expected_before.assign(oac.expected.data(), oac.expected.data() + oac.expected.size());
  t.phi_s_before = oac.phi_s;
  t.p = (outcome - oac.expected).norm();
  oac.last_p = t.p;
  t.success = t.p < oac.phi_s;
  if (t.success) {
    // Lines 24-26: model update within the forgetting window, Φ_S lowered.
    oac.outcomes.push_back(outcome);
    while (static_cast<int>(oac.outcomes.size()) > params_.window) oac.outcomes.pop_front();
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(outcome.size());
    for (const auto& o : oac.outcomes) mean += o;
    mean /= static_cast<double>(oac.outcomes.size());
    double var = 0;
    for (const auto& o : oac.outcomes) var += (o - mean).squaredNorm();
    oac.expected = mean;
    oac.sigma = std::sqrt(var / static_cast<double>(oac.outcomes.size()));
    oac.phi_s = std::max(params_.phi_s_min, params_.phi_s_lowering * oac.phi_s);
    oac.last_failed = false;
    if (oac.last_failed_in && *oac.last_failed_in == s) oac.last_failed_in.reset();
  } else {
    // Line 28: surprise, no model update. A second failure in the same
    // situation is a genuine surprise ([G] §5.1: "as the surprise is
    // genuine"): the OAC is no longer performable there.
    ++failures_;
    oac.last_failed = true;
    if (oac.last_failed_in && *oac.last_failed_in == s) {
      if (std::find(oac.refuted.begin(), oac.refuted.end(), s) == oac.refuted.end()) oac.refuted.push_back(s);
    }
    oac.last_failed_in = s;
  }
}

OacTrial DiscoveryAgent::step(ClearingWorld& world, int episode) {
  OacTrial t;
  t.step = steps_++;
  t.episode = episode;
  // Lines 2-3: perceive, and match against memory.
  const View before = perceive_view(world);
  const Situation s = before.situation();
  t.situation = to_string(s);
  std::vector<int> performable;
  for (std::size_t i = 0; i < oacs_.size(); ++i)
    if (oacs_[i].performable(s)) performable.push_back(static_cast<int>(i));

  int chosen = -1;
  bool ask = false;
  bool assessed = false;  // lines 4-10 decided (or sent to exploration)
  if (last_ >= 0) {
    const Oac& last = oacs_[last_];
    if (last.sigma < last.phi_b || last.b >= params_.boredom_repeats) {  // line 4: boredom
      t.code_lines.push_back(4);
      assessed = true;
      for (int i : performable)
        if (i != last_) {
          chosen = i;
          break;
        }
      t.code_lines.push_back(chosen >= 0 ? 5 : 6);
      ask = chosen < 0;
    } else if (last.n < params_.retry_below_n && last.last_failed) {  // line 8: failure, maybe chance
      t.code_lines.push_back(8);
      if (last.performable(s)) {
        chosen = last_;
        assessed = true;
        t.code_lines.push_back(9);
      } else {
        t.code_lines.push_back(10);
      }
    }
  }
  if (!assessed && chosen < 0) {  // lines 11-14: exploration
    t.code_lines.push_back(11);
    if (!performable.empty()) {
      // Line 13, task oriented: the goal is to get ahead, so walking first,
      // then what was taught for exactly this situation, then the most used.
      auto rank = [&](int i) {
        const Oac& o = oacs_[i];
        return std::make_tuple(o.action == PushAction::go, o.taught_in.has_value(), o.n, -i);
      };
      chosen = *std::max_element(performable.begin(), performable.end(), [&](int a, int b) { return rank(a) < rank(b); });
      t.code_lines.push_back(13);
    } else {
      ask = true;
    }
  }
  if (ask) {  // lines 15-16: NOAC, ask for a new OAC
    t.code_lines.push_back(15);
    t.asked_teacher = true;
    ++teacher_requests_;
    chosen = new_oac(teacher_(s), s);
    if (!oacs_[chosen].performable(s)) {
      t.stuck = true;
      t.oac = oacs_[chosen].name();
      return t;
    }
  }
  Oac& oac = oacs_[chosen];
  if (chosen != last_) oac.b = 0;  // lines 17-18
  t.oac = oac.name();
  t.code_lines.push_back(19);
  world.perform(oac.action);  // line 19
  ++oac.b;                    // line 20
  ++oac.n;
  // Line 21: measure the outcome on the attributes this OAC changes.
  const View after = perceive_view(world);
  View relative = after;
  relative.robot_row = before.robot_row;
  Eigen::VectorXd outcome(static_cast<int>(oac.attended.size()));
  for (std::size_t k = 0; k < oac.attended.size(); ++k) outcome[static_cast<int>(k)] = relative.value(oac.attended[k]);
  t.outcome.assign(outcome.data(), outcome.data() + outcome.size());
  judge(oac, outcome, s, t);
  t.code_lines.push_back(t.success ? 23 : 28);
  if (t.success)
    experience_.push_back({oac.action, rule_window(occupancy(before), before.robot_row),
                           rule_window(occupancy(after), before.robot_row), after.robot_row - before.robot_row});
  last_ = chosen;
  return t;
}

}  // namespace oac::learning
