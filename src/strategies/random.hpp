#pragma once
// The random baseline of thesis §7.2 as a strategy: random TCP poses in the
// thesis's box, orientation uniform on SO(3), mostly closing grasps. The
// grasps are blind to the scene; the planner's knowledge is not: the thesis
// chose its 30 random grasps so "that they fulfil the same reachability and
// collisionfree requirements as in the case of grasping reflex" (§7.2), so
// the strategy hands the cycle the 3D contour points of the early vision
// representation of the pair, as the reflex does (thesis Fig. 5.7).
#include "grasp/random_grasps.hpp"
#include "strategies/strategy.hpp"

namespace oac::strategies {

struct RandomStrategyParams {
  grasp::RandomGraspParams random_grasps;  // the thesis's box; closing_share from the scenario
  int batch_size = 200;                    // random hypotheses drawn at a time

  template <class Visitor>
  void visit(Visitor& v) {
    v("closing_share", random_grasps.closing_share,
      {.meaning = "share of closing grasps", .source = "thesis ch. 7: \"majority ... by closing fingers\"; value ours",
       .min = 0.0, .max = 1.0});
    v("batch_size", batch_size,
      {.meaning = "random hypotheses drawn at a time", .source = "ours", .min = 1.0, .max = 100000.0});
  }
};

class RandomStrategy : public Strategy {
 public:
  explicit RandomStrategy(RandomStrategyParams p) : p_(std::move(p)) {}
  StrategyInfo info() const override;
  void begin_trial(const TrialStart& start) override;
  Proposal propose(const Observation& obs) override;

 private:
  RandomStrategyParams p_;
  Rng rng_{0};
};

}  // namespace oac::strategies
