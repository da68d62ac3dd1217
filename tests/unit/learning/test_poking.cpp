// Learning to poke ([E]): the world's measurement, the physics of a central
// poke, determinism, the learned model against the constant mean, its
// learning curve, the quasi-static reference and the inverse.
#include <gtest/gtest.h>

#include <cmath>

#include "learning/control.hpp"
#include "learning/poke_exploration.hpp"
#include "learning/inverse.hpp"
#include "learning/quasi_static.hpp"

using namespace oac::learning;

namespace {

double normalised_error(const Dataset& test, const PokeModel& model, const Outcome& mean) {
  const auto e = rms_error(test, [&](const Poke& p) { return model.predict(p); });
  const auto c = rms_error(test, [&](const Poke&) { return mean; });
  return (e[0] / c[0] + e[1] / c[1] + e[2] / c[2]) / 3;
}

}  // namespace

TEST(Poking, ImagePoseMatchesTruth) {
  // Tolerance: 1 mm and 0.02 rad (the view has ~1.5 mm pixels; coverage
  // weighting gets the centroid to a fraction of one).
  for (const std::string shape : {"square", "pentagon", "l_shape"}) {
    PokingWorldSpec spec;
    spec.shape = shape;
    PokingWorld world(spec);
    oac::Rng rng(3, "poses");
    for (int i = 0; i < 5; ++i) {
      const Pose2 pose{rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15), rng.uniform(-3, 3)};
      world.reset(pose);
      const Pose2 truth = world.true_pose();
      const Pose2 seen = world.measure_from_image();
      EXPECT_NEAR(seen.x, truth.x, 1e-3) << shape;
      EXPECT_NEAR(seen.y, truth.y, 1e-3) << shape;
      EXPECT_NEAR(wrap_angle(seen.theta - truth.theta), 0.0, 0.02) << shape;
    }
  }
}

TEST(Poking, PerpendicularPokeThroughCentreTranslates) {
  PokingWorldSpec spec;
  PokingWorld world(spec, Measurement::Oracle);
  world.reset({});
  // Edge 0 of the square is y = -0.04, its inward normal +y; s = 0.04 is its
  // middle, in line with the centre of mass.
  const PokeRecord r = world.poke({0.04, 0.0}, world.true_pose());
  EXPECT_TRUE(r.touched);
  EXPECT_GT(r.truth.dy, 0.6 * spec.push_length);
  EXPECT_LT(std::abs(r.truth.dx), 0.1 * r.truth.dy);
  EXPECT_LT(std::abs(r.truth.dtheta), 0.05);
  // An off-centre poke turns it: pushing near the right end of the bottom
  // edge rotates the square counter-clockwise.
  world.reset({});
  const PokeRecord off = world.poke({0.07, 0.0}, world.true_pose());
  EXPECT_GT(off.truth.dtheta, 0.05);
}

TEST(Poking, SameSeedSamePokes) {
  PokingWorldSpec spec;
  spec.shape = "pentagon";
  PokingWorld a(spec, Measurement::Oracle), b(spec, Measurement::Oracle);
  oac::Rng ra(11), rb(11);
  const auto pa = random_pokes(a, 8, 1.0, ra), pb = random_pokes(b, 8, 1.0, rb);
  const Dataset da = collect(a, pa, {}), db = collect(b, pb, {});
  ASSERT_EQ(da.size(), db.size());
  for (std::size_t i = 0; i < da.size(); ++i) {
    EXPECT_EQ(da[i].poke.s, db[i].poke.s);
    EXPECT_EQ(da[i].poke.angle, db[i].poke.angle);
    EXPECT_EQ(da[i].outcome.dx, db[i].outcome.dx);
    EXPECT_EQ(da[i].outcome.dtheta, db[i].outcome.dtheta);
  }
  PokeModel ma(a.perimeter(), 1.0), mb(b.perimeter(), 1.0);
  oac::Rng ta(5), tb(5);
  ma.fit(da, {}, ta);
  mb.fit(db, {}, tb);
  EXPECT_EQ(ma.predict({0.1, 0.2}).dx, mb.predict({0.1, 0.2}).dx);
}

TEST(Poking, LearnedBeatsConstantMeanAndImprovesWithPokes) {
  PokingWorldSpec spec;
  PokingWorld world(spec);  // image-measured outcomes, as the learner sees them
  oac::Rng rng(21, "pokes"), net(21, "networks");
  const Dataset train = collect(world, random_pokes(world, 120, 1.0, rng), {});
  const Dataset test = collect(world, random_pokes(world, 50, 1.0, rng), {});
  const Dataset few(train.begin(), train.begin() + 10);
  PokeModel many_model(world.perimeter(), 1.0), few_model(world.perimeter(), 1.0);
  many_model.fit(train, {}, net);
  few_model.fit(few, {}, net);
  const double many = normalised_error(test, many_model, mean_outcome(train));
  const double some = normalised_error(test, few_model, mean_outcome(train));
  EXPECT_LT(many, 0.5);    // the constant mean scores ~1 by construction
  EXPECT_LT(many, some);   // more pokes, smaller error
}

TEST(Poking, QuasiStaticCentralPushTranslatesByThePushLength) {
  PokingWorldSpec spec;
  PokingWorld world(spec, Measurement::Oracle);
  QuasiStaticSetup qs;
  qs.shape = &world.shape();
  qs.supports = world.support_loads();
  double total = 0;
  for (const auto& s : qs.supports) total += s.normal_force;
  EXPECT_NEAR(total, spec.mass * 9.81, 0.05 * spec.mass * 9.81);
  const Outcome o = quasi_static_poke(qs, {0.04, 0.0});
  EXPECT_NEAR(o.dy, spec.push_length, 2e-3);
  EXPECT_NEAR(o.dx, 0.0, 1e-4);
  EXPECT_NEAR(o.dtheta, 0.0, 1e-3);
  // Off centre it rotates the same way as the simulation.
  EXPECT_GT(quasi_static_poke(qs, {0.07, 0.0}).dtheta, 0.05);
}

TEST(Poking, InverseFindsAPokeForTheDesiredMotion) {
  PokingWorldSpec spec;
  PokingWorld world(spec, Measurement::Oracle);
  oac::Rng rng(2), net(3);
  const Dataset train = collect(world, random_pokes(world, 120, 1.0, rng), {});
  PokeModel model(world.perimeter(), 1.0);
  model.fit(train, {}, net);
  const Outcome want{0.02, 0.0, 0.0};  // +x: a poke on the left edge (x = -0.04)
  const InverseResult inv = solve_inverse([&](const Poke& p) { return model.predict(p); },
                                          [&](const Poke& p) { return world.feasible(p); }, world.perimeter(), 1.0, want, {});
  // A poke moves the square about a push length, so only the direction is
  // reachable exactly ([E]: "only the direction is important").
  EXPECT_GT(inv.predicted.dx, 0.015);
  EXPECT_LT(std::abs(inv.predicted.dy), 0.2 * inv.predicted.dx);
  // Executed, it moves the object mostly along +x.
  world.reset({});
  const PokeRecord r = world.poke(inv.poke, world.true_pose());
  EXPECT_GT(r.truth.dx, 0.01);
  EXPECT_LT(std::abs(r.truth.dy), 0.5 * r.truth.dx);
}

TEST(Poking, ExplorationCoversTheWholeAngleRange) {
  // A convex square hides no pokes: the grid keeps almost all its cells and
  // random pokes reach the largest angles (the finger arrives tangent to the
  // outline, so oblique pokes are as executable as perpendicular ones).
  PokingWorldSpec spec;
  PokingWorld world(spec, Measurement::Oracle);
  const auto grid = systematic_pokes(world, 100, 1.0);
  EXPECT_GE(grid.size(), 90u);
  oac::Rng rng(4);
  int steep = 0;
  for (const auto& p : random_pokes(world, 200, 1.0, rng)) steep += std::abs(p.angle) > 0.8 ? 1 : 0;
  EXPECT_GT(steep, 20);  // ~20 % of a uniform draw in [-1, 1]
  // The L-shape's inner corner does hide some.
  PokingWorldSpec l = spec;
  l.shape = "l_shape";
  PokingWorld lw(l, Measurement::Oracle);
  EXPECT_LT(systematic_pokes(lw, 100, 1.0).size(), grid.size());
}

TEST(Poking, DemonstrationIsPerpendicularPokesOnEveryEdge) {
  PokingWorld world(PokingWorldSpec{}, Measurement::Oracle);
  const auto demo = demonstration_pokes(world);
  ASSERT_EQ(demo.size(), 12u);  // three per edge of the square
  for (const auto& p : demo) EXPECT_EQ(p.angle, 0.0);
  oac::Rng rng(1);
  const auto mixed = exploration_pokes(PokeExploration::demonstration, world, 20, 1.0, rng);
  ASSERT_EQ(mixed.size(), 20u);
  EXPECT_EQ(mixed[5].s, demo[5].s);
}

// The names a scenario writes pick their own generator and measurement: the
// shipped scenarios all explore at random and measure from the image, so a
// swapped table entry would show nowhere else.
TEST(Poking, ScenarioNamesPickTheirExplorationAndMeasurement) {
  PokingWorld world(PokingWorldSpec{}, Measurement::Oracle);
  const auto same = [](const std::vector<Poke>& a, const std::vector<Poke>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a[i].s != b[i].s || a[i].angle != b[i].angle) return false;
    return true;
  };
  const auto by_name = [&](const char* name) {
    const auto strategy = oac::choice_value(kPokeExplorationNames, name);
    EXPECT_TRUE(strategy.has_value()) << name;
    oac::Rng rng(4);
    return strategy ? exploration_pokes(*strategy, world, 30, 1.0, rng) : std::vector<Poke>{};
  };
  oac::Rng rng(4);
  EXPECT_TRUE(same(by_name("random"), random_pokes(world, 30, 1.0, rng)));
  EXPECT_TRUE(same(by_name("systematic"), systematic_pokes(world, 30, 1.0)));
  const auto demo = demonstration_pokes(world);
  const auto demonstration = by_name("demonstration");
  ASSERT_EQ(demonstration.size(), 30u);
  EXPECT_TRUE(same({demonstration.begin(), demonstration.begin() + demo.size()}, demo));
  EXPECT_EQ(oac::choice_value(kMeasurementNames, "image"), Measurement::Image);
  EXPECT_EQ(oac::choice_value(kMeasurementNames, "oracle"), Measurement::Oracle);
}
