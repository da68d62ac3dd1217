// The exploration cycle and its strategy (skills/grasp_exploration.hpp,
// strategies/strategy.hpp), with strategies made for the test: what a
// strategy is given (pixels and the robot's own state; ground truth only when
// it asks for an oracle mode), what becomes of grasps that cannot be grasps,
// of a strategy that misbehaves, and of the outcomes it is told.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "grasp/ega.hpp"
#include "harness/run_workcell.hpp"
#include "harness/scenario.hpp"
#include "harness/trial_worker.hpp"
#include "robot/kinematics.hpp"
#include "robot/rx60.hpp"
#include "skills/grasp_exploration.hpp"
#include "skills/session.hpp"
#include "strategies/random.hpp"

namespace fs = std::filesystem;
using namespace oac;

namespace {

const fs::path kScene = fs::path(OACBENCH_TEST_DATA) / "skills" / "one_box.yaml";

// A top-down closing grasp across the tea box's 50 mm (it stands at
// (0.42, 0.02) on the foam floor, 60 mm high): the one scripted_grasp's
// box_top_grasp scenario makes.
strategies::ProposedGrasp box_top_grasp() {
  strategies::ProposedGrasp g;
  g.tcp.linear() = (Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
  g.tcp.translation() = Eigen::Vector3d(0.42, 0.02, -0.25 + 0.060 - 0.025 + 0.018);
  g.opening = 0.068;
  g.label = "top";
  return g;
}

// A strategy whose answers the test writes, and which keeps what it was given.
class ScriptedStrategy : public strategies::Strategy {
 public:
  strategies::StrategyNeeds needs;
  std::function<strategies::Proposal(const strategies::Observation&)> answer;
  std::vector<strategies::Observation> seen;
  std::vector<strategies::AttemptFeedback> told;
  int trials_ended = 0;

  strategies::StrategyInfo info() const override {
    return strategies::StrategyInfo{.name = "scripted", .version = "7", .needs = needs, .picture_kind = ""};
  }
  strategies::Proposal propose(const strategies::Observation& obs) override {
    seen.push_back(obs);
    return answer(obs);
  }
  void outcome(const strategies::AttemptFeedback& f) override { told.push_back(f); }
  strategies::StrategyReport end_trial() override {
    ++trials_ended;
    return {};
  }
};

// One trial of the scene, the robot at home after the scene settled, and the
// exploration cycle with `strategy`.
struct Trial {
  harness::Scenario scenario = harness::load_scenario(kScene);
  harness::Experiment experiment;
  harness::Params params;
  sim::Workcell workcell;
  std::unique_ptr<harness::TrialWorker> worker;

  Trial() {
    experiment.name = "exploration_cycle_test";
    workcell = harness::run_workcell(scenario, experiment, params, scenario.seed);
    worker = std::make_unique<harness::TrialWorker>(scenario, params, workcell, scenario.seed);
  }

  skills::ExplorationResult explore(strategies::Strategy& strategy, skills::ExplorationSettings s = {},
                                    skills::SceneKnowledge knowledge = skills::SceneKnowledge::none) {
    harness::TrialContext& ctx = worker->begin_trial(0);
    skills::RobotSession robot(ctx.stepper, robot::kHome);
    skills::settle_scene(ctx, robot, 1.0);
    Rng noise(ctx.seed, "ft_noise");
    const robot::CollisionWorld cell(ctx.model(), robot::CollisionOptions{});
    s.knowledge = knowledge;
    return skills::explore(ctx, robot, strategy, s, cell, noise);
  }
};

}  // namespace

// The strategy sees the rendered pair, the calibration and the robot's own
// state, and nothing of the truth unless it asks for an oracle mode.
TEST(ExplorationCycle, AStrategySeesPixelsAndTheRobotAndTruthOnlyInAnOracleMode) {
  Trial t;
  ScriptedStrategy s;
  s.answer = [](const strategies::Observation&) { return strategies::Proposal{}; };
  const auto sensed = t.explore(s);
  ASSERT_EQ(s.seen.size(), 1u);
  const strategies::Observation& obs = s.seen[0];
  EXPECT_EQ(obs.cycle, 0);
  EXPECT_EQ(obs.left.type(), CV_8UC3);
  EXPECT_EQ(obs.left.size(), obs.calibration.image_size);
  EXPECT_EQ(obs.right.size(), obs.calibration.image_size);
  EXPECT_GT(obs.calibration.baseline, 0.05);
  EXPECT_FALSE(obs.oracle) << "ground truth outside an oracle mode";
  EXPECT_FALSE(obs.cloud);
  // The robot at home, its gripper open, read from its own joints.
  EXPECT_LT((obs.robot.tcp.translation() - robot::fk_tcp(robot::kHome).translation()).norm(), 0.005);
  EXPECT_NEAR(obs.robot.gripper_opening, 2 * robot::PG70::max_jaw, 0.003);
  EXPECT_EQ(sensed.strategy.name, "scripted");
  EXPECT_EQ(sensed.to_json()["strategy"]["observation"], "sensors");

  // Asking for the oracle: the true box, where the scene put it.
  ScriptedStrategy o;
  o.needs.oracle = true;
  o.answer = s.answer;
  const auto told = t.explore(o);
  ASSERT_EQ(o.seen.size(), 1u);
  ASSERT_TRUE(o.seen[0].oracle);
  ASSERT_EQ(o.seen[0].oracle->objects.size(), 1u);
  const auto& box = o.seen[0].oracle->objects[0];
  EXPECT_EQ(box.type, "box");
  EXPECT_LT((box.pose.translation().head<2>() - Eigen::Vector2d(0.42, 0.02)).norm(), 0.01);
  EXPECT_NEAR(box.half_extents.x(), 0.05, 1e-9);
  EXPECT_NEAR(box.half_extents.y(), 0.025, 1e-9);
  EXPECT_NEAR(box.half_extents.z(), 0.03, 1e-9);
  EXPECT_FALSE(o.seen[0].oracle->left_depth.empty());
  EXPECT_EQ(told.to_json()["strategy"]["observation"], "oracle");

  // The products the harness computes from the pixels, when asked: the
  // dense-stereo cloud (points on the box's 100 x 50 mm top, 6 cm above the floor)
  // and the early cognitive vision representation; still no truth.
  ScriptedStrategy p;
  p.needs.cloud = true;
  p.needs.early_vision = true;
  p.answer = s.answer;
  t.explore(p);
  ASSERT_EQ(p.seen.size(), 1u);
  EXPECT_FALSE(p.seen[0].oracle);
  ASSERT_TRUE(p.seen[0].cloud);
  ASSERT_TRUE(p.seen[0].early_vision);
  EXPECT_GT(p.seen[0].early_vision->primitives.size(), 20u);
  ASSERT_EQ(p.seen[0].cloud->points.size(), p.seen[0].cloud->colours.size());
  int on_box_top = 0;
  for (const auto& q : p.seen[0].cloud->points)
    if (std::abs(q.x() - 0.42) < 0.05 && std::abs(q.y() - 0.02) < 0.025 && std::abs(q.z() - (-0.25 + 0.06)) < 0.01)
      ++on_box_top;
  EXPECT_GT(on_box_top, 50) << "of " << p.seen[0].cloud->points.size() << " cloud points";
}

// Grasps that cannot be grasps are counted as invalid, each with its reason,
// and the rest of the answer is tried; the strategy is told each outcome,
// and sees it among the earlier attempts of its next observation.
TEST(ExplorationCycle, InvalidGraspsAreCountedAndTheRestIsTriedAndReported) {
  Trial t;
  ScriptedStrategy s;
  s.answer = [](const strategies::Observation& obs) {
    strategies::Proposal p;
    if (obs.cycle > 0 || obs.batch > 0) return p;
    strategies::ProposedGrasp nan = box_top_grasp();
    nan.tcp.translation().x() = std::numeric_limits<double>::quiet_NaN();
    strategies::ProposedGrasp skewed = box_top_grasp();
    skewed.tcp.linear()(0, 1) += 0.2;
    strategies::ProposedGrasp far = box_top_grasp();
    far.tcp.translation() = Eigen::Vector3d(3.0, 0, 0);
    strategies::ProposedGrasp wide = box_top_grasp();
    wide.opening = 0.2;
    p.grasps = {nan, skewed, far, wide, box_top_grasp()};
    return p;
  };
  skills::ExplorationSettings settings;
  settings.max_attempts = 1;
  const auto r = t.explore(s, settings);
  ASSERT_FALSE(r.cycles.empty());
  EXPECT_EQ(r.cycles[0].invalid, 4);
  ASSERT_EQ(r.cycles[0].invalid_reasons.size(), 4u);
  EXPECT_NE(r.cycles[0].invalid_reasons[0].find("rank 0: the TCP pose has a number that is not finite"), std::string::npos)
      << r.cycles[0].invalid_reasons[0];
  EXPECT_NE(r.cycles[0].invalid_reasons[1].find("not orthonormal"), std::string::npos) << r.cycles[0].invalid_reasons[1];
  EXPECT_NE(r.cycles[0].invalid_reasons[2].find("workspace"), std::string::npos) << r.cycles[0].invalid_reasons[2];
  EXPECT_NE(r.cycles[0].invalid_reasons[3].find("opening"), std::string::npos) << r.cycles[0].invalid_reasons[3];
  EXPECT_EQ(r.metrics().at("invalid_grasps"), 4.0);
  ASSERT_EQ(r.attempts.size(), 1u);
  EXPECT_EQ(r.attempts[0].rank, 4);
  EXPECT_EQ(r.attempts[0].strategy, "scripted");
  EXPECT_EQ(r.attempts[0].strategy_version, "7");
  EXPECT_EQ(r.attempts[0].label, "top");
  ASSERT_EQ(s.told.size(), 1u);
  EXPECT_EQ(s.told[0].outcome, r.attempts[0].outcome);
  EXPECT_EQ(s.told[0].rank, 4);
  EXPECT_DOUBLE_EQ(s.told[0].finger_distance, r.attempts[0].finger_after_grasp);
  EXPECT_EQ(s.trials_ended, 1);
}

// A strategy that misbehaves ends the trial's exploration with what it did;
// the attempts before stay.
TEST(ExplorationCycle, AStrategyErrorEndsTheTrialAndKeepsTheAttemptsBefore) {
  Trial t;
  ScriptedStrategy s;
  s.answer = [](const strategies::Observation& obs) {
    if (obs.cycle == 1) throw strategies::StrategyError("strategy 'scripted' wrote a line that is not JSON");
    strategies::Proposal p;
    if (obs.batch == 0) p.grasps = {box_top_grasp()};
    return p;
  };
  skills::ExplorationSettings settings;
  settings.per_cycle = 1;
  settings.max_attempts = 3;
  const auto r = t.explore(s, settings);
  EXPECT_EQ(r.strategy_error, "strategy 'scripted' wrote a line that is not JSON");
  ASSERT_EQ(r.attempts.size(), 1u) << "the attempt of cycle 0 is kept";
  EXPECT_EQ(s.trials_ended, 0);
  ASSERT_EQ(s.seen.size(), 2u);
  ASSERT_EQ(s.seen[1].earlier.size(), 1u);
  EXPECT_EQ(s.seen[1].earlier[0].outcome, r.attempts[0].outcome);
  EXPECT_EQ(r.to_json()["strategy_error"], r.strategy_error);

  // Too many grasps in one answer is an error of the strategy too.
  ScriptedStrategy flood;
  flood.answer = [](const strategies::Observation&) {
    strategies::Proposal p;
    p.grasps.assign(101, box_top_grasp());
    return p;
  };
  settings.max_proposal_size = 100;
  const auto f = t.explore(flood, settings);
  EXPECT_NE(f.strategy_error.find("proposed 101 grasps in cycle 0; at most 100"), std::string::npos) << f.strategy_error;
  EXPECT_TRUE(f.attempts.empty());
}

// The random baseline's grasps are blind, but the thesis chose its random
// grasps so "that they fulfil the same reachability and collisionfree
// requirements as in the case of grasping reflex" (§7.2): the strategy hands
// the planner the pair's 3D contour points in the reflex's region of
// interest, as the reflex does (thesis Fig. 5.7), and asks for no truth.
TEST(ExplorationCycle, TheRandomBaselineHandsThePlannerTheContourPointsOfThePair) {
  // Records what the random strategy proposes and hands the cycle nothing,
  // so that no grasp is planned.
  class Recording : public strategies::Strategy {
   public:
    explicit Recording(strategies::Strategy& inner) : inner_(inner) {}
    strategies::StrategyInfo info() const override { return inner_.info(); }
    strategies::Proposal propose(const strategies::Observation& obs) override {
      proposals.push_back(inner_.propose(obs));
      return {};
    }
    std::vector<strategies::Proposal> proposals;

   private:
    strategies::Strategy& inner_;
  };
  Trial t;
  strategies::RandomStrategy random(strategies::RandomStrategyParams{});
  EXPECT_FALSE(random.info().needs.oracle);
  Recording recording(random);
  const auto r = t.explore(recording, {}, skills::SceneKnowledge::perceived);
  ASSERT_EQ(recording.proposals.size(), 1u);
  const auto& proposal = recording.proposals[0];
  EXPECT_EQ(proposal.grasps.size(), 200u);
  EXPECT_EQ(r.to_json()["strategy"]["observation"], "sensors");
  // The tea box: 100 x 50 x 60 mm at (0.42, 0.02) on the foam (z -0.25).
  int near_box = 0;
  for (const auto& q : proposal.perceived_points) {
    EXPECT_TRUE(grasp::RegionOfInterest{}.contains(q)) << q.transpose();
    if (std::abs(q.x() - 0.42) < 0.065 && std::abs(q.y() - 0.02) < 0.065 && q.z() > -0.26 && q.z() < -0.175) ++near_box;
  }
  EXPECT_GE(near_box, 20) << "of " << proposal.perceived_points.size() << " perceived points";
}
