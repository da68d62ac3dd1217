// The rules of GraspIt's auto-grasp (grasp/auto_grasp.hpp) on made-up link
// distances: what one closing step does to a finger's joints, phase and
// step. The hand grasps of test_hand_grasp reach only some of these cases
// (a proximal link that goes in at the smallest step never happens on the
// shipped models), so each rule is pinned here on its own.
#include <gtest/gtest.h>

#include "grasp/auto_grasp.hpp"

namespace oac::grasp {
namespace {

constexpr double kFree = 1e9;  // no contact within the margin
const ClosingSteps kSteps{0.070, 0.0022, 0.001};

HandJoints joint_limits(double limit = 1.5) {
  HandJoints max{};
  max.fill(limit);
  return max;
}

HandFingers fingers_at(FingerPhase phase, double step = kSteps.close_step) {
  HandFingers fingers;
  for (auto& f : fingers) f = {phase, step};
  return fingers;
}

TEST(AutoGrasp, CoupledFingersTurnBothJointsTogetherUpToTheLimits) {
  HandJoints joints{};
  joints[2] = 1.48;  // index j0, 0.02 rad below its limit
  joints[5] = 1.46;  // middle j1, 0.04 below
  const HandJoints trial = closing_step(joints, fingers_at(FingerPhase::Coupled), joint_limits());
  EXPECT_DOUBLE_EQ(trial[0], 0.070);
  EXPECT_DOUBLE_EQ(trial[1], 0.070);
  // The proximal joint's room bounds both joints' step; the distal one stops at its limit.
  EXPECT_NEAR(trial[2], 1.5, 1e-12);
  EXPECT_NEAR(trial[3], 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(trial[4], 0.070);
  EXPECT_DOUBLE_EQ(trial[5], 1.5);
}

TEST(AutoGrasp, OnlyTheDistalJointOfABrokenAwayFingerTurnsAndDoneFingersStay) {
  HandFingers fingers = fingers_at(FingerPhase::Done);
  fingers[1] = {FingerPhase::DistalOnly, 0.05};
  HandJoints joints{};
  joints.fill(0.3);
  const HandJoints trial = closing_step(joints, fingers, joint_limits());
  for (std::size_t j = 0; j < joints.size(); ++j) EXPECT_DOUBLE_EQ(trial[j], j == 3 ? 0.35 : 0.3) << j;
  EXPECT_EQ(moving_links(fingers), 3u << 4);  // the index finger's two links
  EXPECT_FALSE(all_fingers_done(fingers));
  fingers[1].phase = FingerPhase::Done;
  EXPECT_TRUE(all_fingers_done(fingers));
  EXPECT_EQ(moving_links(fingers), 0u);
}

TEST(AutoGrasp, AFreeStepIsKeptAndTheFingerGoesOn) {
  FingerClosing finger{FingerPhase::Coupled, kSteps.close_step};
  HandJoints joints{}, trial{};
  trial[0] = trial[1] = 0.07;
  advance_finger(0, kFree, kFree, trial, joint_limits(), kSteps, finger, joints);
  EXPECT_EQ(finger.phase, FingerPhase::Coupled);
  EXPECT_DOUBLE_EQ(joints[0], 0.07);
  EXPECT_DOUBLE_EQ(joints[1], 0.07);
}

TEST(AutoGrasp, ATouchingProximalLinkBreaksAwayAndATouchingDistalLinkStops) {
  HandJoints joints{}, trial{};
  trial[4] = trial[5] = 0.3;
  FingerClosing finger{FingerPhase::Coupled, 0.01};
  advance_finger(2, 0.0005, kFree, trial, joint_limits(), kSteps, finger, joints);
  EXPECT_EQ(finger.phase, FingerPhase::DistalOnly);
  EXPECT_DOUBLE_EQ(finger.step, kSteps.close_step);  // the distal joint starts with a full step
  EXPECT_DOUBLE_EQ(joints[4], 0.3);
  advance_finger(2, 0.0005, 0.0009, trial, joint_limits(), kSteps, finger, joints);
  EXPECT_EQ(finger.phase, FingerPhase::Done);
}

TEST(AutoGrasp, JointLimitsMoveTheFingerOn) {
  HandJoints joints{}, trial{};
  trial[0] = 1.5;  // thumb j0 at its limit, j1 not
  trial[1] = 1.2;
  FingerClosing finger{FingerPhase::Coupled, kSteps.close_step};
  advance_finger(0, kFree, kFree, trial, joint_limits(), kSteps, finger, joints);
  EXPECT_EQ(finger.phase, FingerPhase::DistalOnly);
  trial[1] = 1.5;
  advance_finger(0, kFree, kFree, trial, joint_limits(), kSteps, finger, joints);
  EXPECT_EQ(finger.phase, FingerPhase::Done);
}

TEST(AutoGrasp, AStepIntoTheObjectIsHalvedUntilThePenetratingLinkStops) {
  // The proximal link goes in, the distal one does not: the step is halved
  // (the joints stay) until it is below the minimum; then the proximal link
  // stops and the distal joint goes on with a full step.
  HandJoints joints{}, trial{};
  trial[6] = trial[7] = 0.07;
  FingerClosing finger{FingerPhase::Coupled, kSteps.close_step};
  int halvings = 0;
  while (finger.phase == FingerPhase::Coupled && halvings < 100) {
    advance_finger(3, -0.0001, kFree, trial, joint_limits(), kSteps, finger, joints);
    ++halvings;
  }
  EXPECT_EQ(halvings, 5);  // 0.070 / 2^5 = 0.0021875, the first below 0.0022
  EXPECT_EQ(finger.phase, FingerPhase::DistalOnly);
  EXPECT_DOUBLE_EQ(finger.step, kSteps.close_step);
  EXPECT_DOUBLE_EQ(joints[6], 0.0);
  EXPECT_DOUBLE_EQ(joints[7], 0.0);
  // The distal link going in at the smallest step stops the finger.
  finger = {FingerPhase::Coupled, 0.003};
  advance_finger(3, kFree, -0.0001, trial, joint_limits(), kSteps, finger, joints);
  EXPECT_EQ(finger.phase, FingerPhase::Done);
  EXPECT_DOUBLE_EQ(finger.step, 0.0015);
}

}  // namespace
}  // namespace oac::grasp
