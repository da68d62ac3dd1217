// The poking finger as a tool on the RX60 (issue 8, docs/poking.md
// "Execution on the RX60"): the table region is reachable with the tool
// vertical, the tool's kinematics agree with its MJCF, the top view measures
// the object with the robot parked, an arm poke moves the object as the free
// finger's poke does, and feedback on the arm beats blind execution.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "experiments/poking_arm.hpp"
#include "learning/control.hpp"
#include "learning/poke_exploration.hpp"
#include "robot/kinematics.hpp"

using namespace oac;
using namespace oac::learning;
using oac::experiments::ArmPokingWorld;

TEST(PokingArm, TableRegionReachableWithTheToolVertical) {
  ArmPokingWorld arm(PokingWorldSpec{}, Measurement::Oracle);
  // The finger's reach during control: object centroids on the 30 cm paths
  // (x in [-0.15, 0.15], the S-curve's 4 cm swing and 2 cm of cross-track
  // error) plus 8 cm for the finger around the object, at the push height and
  // at the hover height.
  int points = 0;
  for (double x = -0.23; x <= 0.2301; x += 0.01)
    for (double y = -0.14; y <= 0.1401; y += 0.01)
      for (double h : {arm.arm().tip_clearance, arm.spec().height + arm.arm().hover}) {
        ++points;
        const auto q = arm.solve(arm.to_world(Vec2(x, y), h), robot::kHome);
        ASSERT_TRUE(q.has_value()) << x << " " << y << " " << h;
        EXPECT_TRUE(robot::within_limits(*q));
        // The tool's transform is its MJCF's: the `tcp` site where the kinematics puts it.
        if (points % 97 == 0) {
          const robot::Rx60Ids ids = robot::find_rx60(arm.model());
          robot::set_configuration(arm.model(), arm.data(), ids, *q);
          const Eigen::Vector3d site(arm.data()->site_xpos + 3 * ids.tcp_site);
          EXPECT_LT((site - robot::fk_tcp(*q, robot::poking_finger_tool()).translation()).norm(), 1e-6);
          EXPECT_FALSE(ids.has_gripper());
        }
      }
  EXPECT_GT(points, 2000);
  arm.reset({});
}

TEST(PokingArm, ImagePoseMatchesTruthWithTheArmParked) {
  // The robot's base and the parked arm are in the camera's view but not
  // over the table region: the same 1 mm / 0.02 rad as the free world.
  ArmPokingWorld arm(PokingWorldSpec{}, Measurement::Image);
  Rng rng(3, "poses");
  for (int i = 0; i < 5; ++i) {
    const Pose2 pose{rng.uniform(-0.15, 0.15), rng.uniform(-0.1, 0.1), rng.uniform(-3, 3)};
    arm.reset(pose);
    const Pose2 truth = arm.true_pose();
    EXPECT_NEAR(truth.x, pose.x, 1e-3);
    const Pose2 seen = arm.measure_from_image();
    EXPECT_NEAR(seen.x, truth.x, 1e-3);
    EXPECT_NEAR(seen.y, truth.y, 1e-3);
    EXPECT_NEAR(wrap_angle(seen.theta - truth.theta), 0.0, 0.02);
  }
}

TEST(PokingArm, ArmPokeMovesTheObjectAsTheFreeFingerDoes) {
  PokingWorldSpec spec;
  PokingWorld free_world(spec, Measurement::Oracle);
  ArmPokingWorld arm(spec, Measurement::Oracle);
  // Central, off-centre and oblique pokes on different edges of the square.
  for (const Poke poke : {Poke{0.04, 0.0}, Poke{0.07, 0.0}, Poke{0.12, 0.5}, Poke{0.20, -0.7}, Poke{0.29, 0.3}}) {
    free_world.reset({});
    arm.reset({});
    const PokeRecord f = free_world.poke(poke, free_world.true_pose());
    const PokeRecord a = arm.execute(poke, arm.true_pose(), true);
    ASSERT_FALSE(a.blocked) << poke.s;
    EXPECT_TRUE(a.touched) << poke.s;
    const Vec2 tf(f.truth.dx, f.truth.dy), ta(a.truth.dx, a.truth.dy);
    ASSERT_GT(tf.norm(), 0.01);
    // Tolerances (measured first, docs/poking.md: over 60 held-out pokes the
    // direction differs by 2.8-3.4 deg on average, the distance by -12 to
    // +11 %, the rotation by 0.026-0.031 rad RMS): direction within 10 deg,
    // distance within 20 %, rotation within 0.1 rad.
    const double angle = std::abs(std::remainder(std::atan2(ta.y(), ta.x()) - std::atan2(tf.y(), tf.x()), 2 * M_PI));
    EXPECT_LT(angle, 10.0 * M_PI / 180.0) << poke.s << " " << poke.angle;
    EXPECT_NEAR(ta.norm(), tf.norm(), 0.2 * tf.norm()) << poke.s;
    EXPECT_NEAR(a.truth.dtheta, f.truth.dtheta, 0.1) << poke.s;
    // The tool line is tracked: the TCP stays within a millimetre of its reference.
    EXPECT_LT(arm.last_stats().tcp_tracking_error_max, 1e-3);
  }
  EXPECT_TRUE(arm.events().empty());  // no F/T overload
}

TEST(PokingArm, FeedbackOnTheArmBeatsNoFeedback) {
  // The model is learned with the free finger and transferred to the arm.
  PokingWorldSpec spec;
  PokingWorld free_world(spec, Measurement::Oracle);
  Rng rng(21, "pokes"), net(21, "networks");
  const Dataset train = collect(free_world, random_pokes(free_world, 120, 1.0, rng), {});
  PokeModel model(free_world.perimeter(), 1.0);
  model.fit(train, {}, net);
  ArmPokingWorld arm(spec, Measurement::Image);
  const Path path = make_path("line");
  FollowOptions options;
  options.max_pokes = 25;
  const Pose2 start{path.points.front().x(), path.points.front().y(), 0.0};
  auto follow = [&](bool feedback) {
    FollowOptions o = options;
    o.feedback = feedback;
    Dataset data = train;
    PokeModel m = model;
    Rng online(1);
    arm.reset(start);
    return follow_path(arm, m, data, path, o, online);
  };
  const FollowResult fb = follow(true), blind = follow(false);
  std::printf("arm, feedback: mean %.4f m, final %.4f m, %zu pokes; blind: mean %.4f m, final %.4f m\n", fb.tracking_error_mean,
              fb.final_error, fb.pokes.size(), blind.tracking_error_mean, blind.final_error);
  EXPECT_FALSE(fb.lost);
  // Measured (2026-12-17): feedback 6.8 mm mean, 2.8 mm final, 14 pokes;
  // blind 44 mm mean, 20 cm final.
  EXPECT_LT(fb.tracking_error_mean, 0.02);              // issue 8's acceptance, on the arm
  EXPECT_LT(fb.final_error, 0.03);
  EXPECT_LT(fb.tracking_error_mean, 0.5 * blind.tracking_error_mean);
}


TEST(PokingArm, SamePokeSameOutcome) {
  // Determinism: two worlds, the same poke sequence, bit-identical outcomes
  // (each trial builds its own world, so --jobs cannot change them).
  ArmPokingWorld a(PokingWorldSpec{}, Measurement::Image), b(PokingWorldSpec{}, Measurement::Image);
  for (ArmPokingWorld* w : {&a, &b}) w->reset({0.05, -0.02, 0.3});
  for (const Poke poke : {Poke{0.10, 0.4}, Poke{0.25, -0.2}}) {
    const PokeRecord ra = a.execute(poke, a.measure(), true), rb = b.execute(poke, b.measure(), true);
    EXPECT_EQ(ra.truth.dx, rb.truth.dx);
    EXPECT_EQ(ra.truth.dtheta, rb.truth.dtheta);
    EXPECT_EQ(ra.measured.dy, rb.measured.dy);
    EXPECT_EQ(ra.object_path.size(), rb.object_path.size());
  }
}
