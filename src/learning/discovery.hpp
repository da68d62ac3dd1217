#pragma once
// Discovery by doing ([G] §5, §5.1 and its pseudo-code box, Fig. 5; the
// deliverable §4.2): Object-Action Complexes with their inner models (Change,
// Expected Change, Repeatability, Unpredictability, success and boredom
// thresholds, counters, a forgetting window), the procedure of [G]'s box
// (lines 1-30) with a teacher who gives a new OAC when none is performable,
// and STRIPS-like rules induced from the experienced cause-effect pairs for a
// small forward planner. The world is the box-pushing corridor of
// clearing_world.hpp; docs/discovery.md gives our reading of every step.
#include <Eigen/Core>

#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "learning/clearing_world.hpp"

namespace oac::learning {

// The perceived situation the OACs are defined on, [G] Fig. 5's observable
// attributes: X, the path cell ahead holds a box; Y, the cell left of it does.
struct Situation {
  bool front = false;
  bool left = false;
  bool operator==(const Situation& o) const { return front == o.front && left == o.left; }
};
std::string to_string(const Situation& s);  // "X^Y", "X^-Y", ...

// One observable attribute of the outcome, relative to the robot's row
// before the action: a cell's fraction of box-coloured or robot-coloured pixels.
struct Attribute {
  int row_offset = 1;
  int lane = 0;
  bool robot = false;  // robot-coloured pixels instead of box-coloured ones
};
std::string to_string(const Attribute& a);

// The view the agent works on: every cell of lanes 0 and 1, relative rows
// resolved from the robot's own row.
struct View {
  int robot_row = 0;
  std::vector<std::array<CellView, 2>> cells;
  Situation situation() const;
  double value(const Attribute& a) const;  // 0 outside the corridor
  bool occupied(int row, int lane) const;  // false outside the corridor
};

struct OacParams {
  double phi_large = 10.0;       // "large" initial Φ_S, Φ_B and σ (line 16)
  double phi_s_lowering = 0.5;   // Φ_S <- max(phi_s_min, factor Φ_S) on success (line 25, "lower Φ_S")
  double phi_s_min = 0.25;       // the most demanding Φ_S: above the outcome's spread (ours)
  double phi_b = 0.0;            // Φ_B: 0 turns boredom by repeatability off (line 26 "if desired")
  int boredom_repeats = 10;      // "B large" (line 4)
  int retry_below_n = 3;         // "N small" (line 8)
  int window = 8;                // forgetting: the inner model averages the last successes only
};

// An OAC [O ->A O'] ([G] §3, §5): an action, the attributes it changes (what
// the teacher said to watch, [G] footnote 12), where it may be performed, and
// its inner model. Variables as [G] Table 1.
struct Oac {
  PushAction action = PushAction::go;
  std::vector<Attribute> attended;
  std::optional<Situation> taught_in;  // nullopt: anything, (A v -A)
  std::vector<Situation> refuted;      // situations where a failure was confirmed
  std::deque<Eigen::VectorXd> outcomes;  // successful outcomes in the forgetting window
  Eigen::VectorXd expected;            // <O'>: the inner object model
  double sigma = 0;                    // σ: repeatability
  double phi_s = 0, phi_b = 0;         // Φ_S, Φ_B
  int n = 0, b = 0;                    // N (performed in life), B (performed in a row)
  double last_p = 0;                   // P of the last performance
  bool last_failed = false;
  std::optional<Situation> last_failed_in;
  std::string name() const;            // "Go_(A v -A)", "PFR_X^-Y", ...
  bool performable(const Situation& s) const;
};

// One performance, as the agent recorded it.
struct OacTrial {
  int step = 0;
  int episode = 0;
  std::string oac;
  std::string situation;
  std::vector<int> code_lines;         // lines of [G]'s box that chose it
  bool asked_teacher = false;
  // The teacher named an OAC that has already failed twice here: nothing was
  // performed, and the episode is given up (the arrangement is stuck).
  bool stuck = false;
  double p = 0;                        // unpredictability
  double phi_s_before = 0;             // the threshold it was judged by
  bool success = false;
  std::vector<double> outcome;         // O'
  std::vector<double> expected_before; // <O'> before the update
};

// What the teacher does: name the pre-programmed action for a situation and
// the attributes it changes (the simulated supervisor of [G] §5.1).
struct Lesson {
  PushAction action;
  std::vector<Attribute> attended;
};
Lesson corridor_teacher(const Situation& s);

// A cause-effect pair: the occupancy window around the robot before and after
// a successful action, and the robot's move.
struct CauseEffect {
  PushAction action;
  std::vector<int> before, after;      // window cells (see rule_window), 0/1
  int robot_moved = 0;                 // rows
};

// The window the rules are written over, relative to the robot's row:
// rows -1..+3, lanes 0 and 1; index (row_offset + 1) * 2 + lane; 1 a box,
// 0 none, kOffCorridor beyond the corridor's ends.
constexpr int kRuleRowsBehind = 1, kRuleRowsAhead = 3;
constexpr int kRuleCells = 2 * (kRuleRowsBehind + kRuleRowsAhead + 1);
constexpr int kOffCorridor = -1;
std::vector<int> rule_window(const LaneGrid& grid, int robot_row);
// Equal on every cell both windows see.
bool same_on_corridor(const std::vector<int>& a, const std::vector<int>& b);

// A STRIPS-like rule (deliverable §4.2): preconditions (cell = value), the
// action, effects (cell := value) and the robot's move.
struct Rule {
  PushAction action;
  std::vector<std::pair<int, int>> preconditions;  // (window cell, value)
  std::vector<std::pair<int, int>> effects;        // (window cell, value)
  int robot_moved = 0;
  int examples = 0;
  std::string describe() const;
};
// Preconditions: the window cells whose value was the same before every
// example; effects: the cells that changed to the same value in at least
// `effect_share` of the examples.
std::vector<Rule> induce_rules(const std::vector<CauseEffect>& pairs, double effect_share = 0.8);

// Breadth-first forward search from `grid` with the robot at `robot_row` to
// the goal row; empty when no plan within `max_steps` exists.
std::optional<std::vector<PushAction>> plan_clearing(const std::vector<Rule>& rules, const LaneGrid& grid, int robot_row,
                                                     int goal_row, int max_steps);
// Applies a rule to a grid (the planner's prediction).
LaneGrid apply_rule(const Rule& r, const LaneGrid& grid, int robot_row);
bool rule_applies(const Rule& r, const LaneGrid& grid, int robot_row);

// The procedure of [G]'s box over a world it perceives and acts on.
class DiscoveryAgent {
 public:
  using Teacher = std::function<Lesson(const Situation&)>;
  DiscoveryAgent(OacParams params, Teacher teacher);

  // One pass through lines 2-30: perceive, choose (asking the teacher when
  // nothing is performable), perform, measure, judge, update.
  OacTrial step(ClearingWorld& world, int episode);

  const std::vector<Oac>& oacs() const { return oacs_; }
  const std::vector<CauseEffect>& experience() const { return experience_; }
  int teacher_requests() const { return teacher_requests_; }
  int failures() const { return failures_; }

 private:
  int new_oac(const Lesson& lesson, const Situation& s);
  void judge(Oac& oac, const Eigen::VectorXd& outcome, const Situation& s, OacTrial& trial);

  OacParams params_;
  Teacher teacher_;
  std::vector<Oac> oacs_;
  std::vector<CauseEffect> experience_;
  int last_ = -1;
  int steps_ = 0;
  int teacher_requests_ = 0;
  int failures_ = 0;
};

// Perceives the world into a View (the robot's own cell is its body, not a box).
View perceive_view(ClearingWorld& world);
LaneGrid occupancy(const View& v);

}  // namespace oac::learning
