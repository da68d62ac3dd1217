// Discovery by doing ([G] §5.1): the corridor world's perception and actions,
// the OAC procedure, rule induction and the planner.
#include <gtest/gtest.h>

#include "learning/discovery.hpp"

using namespace oac::learning;

namespace {

LaneGrid empty_grid(int rows) { return LaneGrid(rows, {false, false}); }

}  // namespace

TEST(ClearingWorld, PerceivesTheBoxesWhereTheyStand) {
  ClearingWorld world({});
  LaneGrid boxes = empty_grid(world.spec().rows);
  boxes[2][0] = true;
  boxes[2][1] = true;
  boxes[4][0] = true;
  world.reset(boxes);
  const auto cells = world.perceive();
  for (int row = 0; row < world.spec().rows; ++row)
    for (int lane = 0; lane < 2; ++lane) {
      EXPECT_EQ(cells[row][lane].occupied, boxes[row][lane]) << row << "," << lane << " box " << cells[row][lane].box;
      if (boxes[row][lane]) EXPECT_GT(cells[row][lane].box, 0.9);
      else EXPECT_LT(cells[row][lane].box, 0.05);
    }
  // The robot sees itself in its own cell, not as a box.
  EXPECT_GT(cells[0][0].robot, 0.7);
  EXPECT_FALSE(cells[0][0].occupied);
}

TEST(ClearingWorld, GoWalksIntoAFreeCellAndStopsAtABox) {
  ClearingWorld world({});
  LaneGrid boxes = empty_grid(world.spec().rows);
  boxes[2][0] = true;
  world.reset(boxes);
  world.perform(PushAction::go);
  EXPECT_EQ(world.robot_row(), 1);
  auto cells = world.perceive();
  EXPECT_GT(cells[1][0].robot, 0.7);
  // The box ahead: walking does not shove it, the robot steps back.
  world.perform(PushAction::go);
  EXPECT_EQ(world.robot_row(), 1);
  cells = world.perceive();
  EXPECT_TRUE(cells[2][0].occupied);
  EXPECT_EQ(world.true_occupancy()[2][0], true);
}

TEST(ClearingWorld, PushFromTheRightMovesTheBoxOneLaneUnlessItsSideIsBlocked) {
  ClearingWorld world({});
  LaneGrid boxes = empty_grid(world.spec().rows);
  boxes[1][0] = true;
  world.reset(boxes);
  world.perform(PushAction::push_from_right);
  auto truth = world.true_occupancy();
  EXPECT_FALSE(truth[1][0]);
  EXPECT_TRUE(truth[1][1]);
  EXPECT_EQ(world.robot_row(), 0);
  // With a box beside it, the push needs more than the drive's force.
  boxes[1][1] = true;
  world.reset(boxes);
  world.perform(PushAction::push_from_right);
  truth = world.true_occupancy();
  EXPECT_TRUE(truth[1][0]);
  EXPECT_TRUE(world.perceive()[1][0].occupied);
}

TEST(ClearingWorld, PushLeftMovesTheSideBoxAlongTheCorridor) {
  ClearingWorld world({});
  LaneGrid boxes = empty_grid(world.spec().rows);
  boxes[1][0] = true;
  boxes[1][1] = true;
  world.reset(boxes);
  world.perform(PushAction::push_left);
  const auto truth = world.true_occupancy();
  EXPECT_TRUE(truth[1][0]);   // the path box stays
  EXPECT_FALSE(truth[1][1]);  // its neighbour is gone ...
  EXPECT_TRUE(truth[3][1]);   // ... two cells along
  EXPECT_EQ(world.robot_row(), 0);
}

TEST(DiscoveryAgent, InnateGoWalksAnEmptyCorridorWithoutTheTeacher) {
  ClearingWorld world({});
  world.reset(empty_grid(world.spec().rows));
  OacParams params;
  DiscoveryAgent agent(params, corridor_teacher);
  double last_phi = params.phi_large;
  for (int k = 0; k < world.spec().rows - 1; ++k) {
    const OacTrial t = agent.step(world, 0);
    EXPECT_TRUE(t.success);
    EXPECT_FALSE(t.asked_teacher);
    // Line 25: every success makes the next judgement more demanding, down to the floor.
    EXPECT_LE(t.phi_s_before, last_phi);
    last_phi = t.phi_s_before;
  }
  EXPECT_EQ(world.robot_row(), world.spec().rows - 1);
  EXPECT_EQ(agent.teacher_requests(), 0);
  ASSERT_EQ(agent.oacs().size(), 1u);
  EXPECT_EQ(agent.oacs()[0].n, world.spec().rows - 1);
  EXPECT_DOUBLE_EQ(agent.oacs()[0].phi_s, params.phi_s_min);
}

TEST(DiscoveryAgent, ABlockedGoIsAGenuineSurpriseAndTheTeacherGivesPfr) {
  ClearingWorld world({});
  LaneGrid boxes = empty_grid(world.spec().rows);
  world.reset(boxes);
  DiscoveryAgent agent({}, corridor_teacher);
  // Learn free walking first ([G] §5.1), then meet a box.
  for (int k = 0; k < 4; ++k) agent.step(world, 0);
  boxes[1][0] = true;
  world.reset(boxes);
  const OacTrial first = agent.step(world, 1);
  EXPECT_EQ(first.oac, "Go_(A v -A)");
  EXPECT_FALSE(first.success);
  EXPECT_EQ(world.robot_row(), 0);
  // N is not small any more, so no retry by line 9; but Go is chosen again
  // (line 13) and fails again in the same situation: no longer performable there.
  const OacTrial second = agent.step(world, 1);
  EXPECT_FALSE(second.success);
  ASSERT_EQ(agent.oacs()[0].refuted.size(), 1u);
  EXPECT_EQ(to_string(agent.oacs()[0].refuted[0]), "X^-Y");
  const OacTrial taught = agent.step(world, 1);
  EXPECT_TRUE(taught.asked_teacher);
  EXPECT_EQ(taught.oac, "PFR_X^-Y");
  EXPECT_TRUE(taught.success);
  EXPECT_FALSE(world.true_occupancy()[1][0]);  // the path is clear
  // The same situation later: PFR is performable, no question to the teacher.
  world.reset(boxes);
  const OacTrial again = agent.step(world, 2);
  EXPECT_EQ(again.oac, "PFR_X^-Y");
  EXPECT_FALSE(again.asked_teacher);
  EXPECT_EQ(agent.teacher_requests(), 1);
}

TEST(DiscoveryAgent, BoredomWithNothingElseToDoAsksTheTeacher) {
  ClearingWorld world({});
  world.reset(empty_grid(world.spec().rows));
  OacParams params;
  params.boredom_repeats = 2;
  DiscoveryAgent agent(params, corridor_teacher);
  agent.step(world, 0);
  agent.step(world, 0);
  const OacTrial bored = agent.step(world, 0);
  // Lines 4 and 6: bored, and no other OAC performable -> NOAC.
  ASSERT_GE(bored.code_lines.size(), 2u);
  EXPECT_EQ(bored.code_lines[0], 4);
  EXPECT_EQ(bored.code_lines[1], 6);
  EXPECT_TRUE(bored.asked_teacher);
}

namespace {

CauseEffect pair(PushAction a, std::vector<int> before, std::vector<int> after, int moved = 0) {
  return {a, std::move(before), std::move(after), moved};
}

// Window cells: index (row_offset + 1) * 2 + lane.
constexpr int kFront = 4, kLeft = 5, kAheadLeft3 = 9;

}  // namespace

TEST(Rules, PreconditionsAreWhatAllExamplesShareAndEffectsWhatMostChanged) {
  std::vector<int> a(kRuleCells, 0), b(kRuleCells, 0);
  a[kFront] = 1;
  b[kFront] = 1;
  b[8] = 1;  // something elsewhere differs between the examples
  std::vector<int> a_after = a, b_after = b;
  a_after[kFront] = 0, a_after[kLeft] = 1;
  b_after[kFront] = 0, b_after[kLeft] = 1;
  auto rules = induce_rules({pair(PushAction::push_from_right, a, a_after), pair(PushAction::push_from_right, b, b_after)});
  ASSERT_EQ(rules.size(), 1u);
  const Rule& r = rules[0];
  auto has = [](const std::vector<std::pair<int, int>>& v, int cell, int value) {
    return std::find(v.begin(), v.end(), std::make_pair(cell, value)) != v.end();
  };
  EXPECT_TRUE(has(r.preconditions, kFront, 1));
  EXPECT_TRUE(has(r.preconditions, kLeft, 0));
  EXPECT_FALSE(has(r.preconditions, 8, 0));
  EXPECT_FALSE(has(r.preconditions, 8, 1));
  EXPECT_TRUE(has(r.effects, kFront, 0));
  EXPECT_TRUE(has(r.effects, kLeft, 1));
  EXPECT_EQ(r.effects.size(), 2u);
  // A third example that changed nothing (passed while Φ_S was large) does
  // not remove the effects at the default share, but does at share 1.
  rules = induce_rules({pair(PushAction::push_from_right, a, a_after), pair(PushAction::push_from_right, b, b_after),
                        pair(PushAction::push_from_right, a, a), pair(PushAction::push_from_right, a, a_after),
                        pair(PushAction::push_from_right, b, b_after)});
  EXPECT_TRUE(has(rules[0].effects, kFront, 0));
  rules = induce_rules({pair(PushAction::push_from_right, a, a_after), pair(PushAction::push_from_right, a, a)}, 1.0);
  EXPECT_TRUE(rules[0].effects.empty());
}

TEST(Rules, ThePlannerChainsTheLearnedRulesAndFailsWithoutTheOneNeeded) {
  // The rules the corridor teaches, written by hand.
  Rule go{PushAction::go, {{kFront, 0}}, {}, 1, 1};
  Rule pfr{PushAction::push_from_right, {{kFront, 1}, {kLeft, 0}}, {{kFront, 0}, {kLeft, 1}}, 0, 1};
  Rule pl{PushAction::push_left, {{kFront, 1}, {kLeft, 1}}, {{kLeft, 0}, {kAheadLeft3, 1}}, 0, 1};
  LaneGrid grid = empty_grid(7);
  grid[2][0] = true;
  grid[4][0] = grid[4][1] = true;
  const auto plan = plan_clearing({go, pfr, pl}, grid, 0, 6, 30);
  ASSERT_TRUE(plan.has_value());
  const std::vector<PushAction> expected = {PushAction::go, PushAction::push_from_right, PushAction::go, PushAction::go,
                                            PushAction::push_left, PushAction::push_from_right, PushAction::go,
                                            PushAction::go, PushAction::go};
  EXPECT_EQ(*plan, expected);
  EXPECT_FALSE(plan_clearing({go, pfr}, grid, 0, 6, 30).has_value());
}
