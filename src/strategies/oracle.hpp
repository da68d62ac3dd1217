#pragma once
// The oracle strategy: grasps from the true object poses and boxes
// (Observation::oracle), an oracle mode by name. It is the evaluator's upper
// bound and a check on it: on a single object that fits the PG70, a grasp
// chosen from the truth should succeed nearly always; when it does not, the
// exploration cycle, the planner or the physics is at fault, not perception.
// It proposes, per object, top-down grasps closing across each horizontal
// axis of the object's box that fits the opening (the narrower first), at two
// depths; then [B]'s brim grasps on the object's true brims. An object with
// neither (too wide, no brim) gets no grasp: the PG70 cannot hold it from
// above. A grasp that was tried in the trial and did not succeed is not
// proposed again (from the outcomes it is told), so that an object too heavy
// to hold does not take every attempt. The planner's knowledge is
// the true boxes' surfaces, per object.
#include <vector>

#include "harness/typed_params.hpp"
#include "strategies/strategy.hpp"

namespace oac::strategies {

struct OracleStrategyParams {
  double opening_margin = 0.008;  // m wider than the object's box the fingers open (at most to the full 68 mm)
  double grasp_depth = 0.035;     // m: the finger ends this far below the top (at most 3/4 of the height)
  double knowledge_spacing = 0.01;  // m between the planner's surface points

  template <class Visitor>
  void visit(Visitor& v) {
    v("opening_margin", opening_margin,
      {.unit = "m", .meaning = "the fingers open this much wider than the object's box across its closing axis "
                               "(at most to the PG70's 68 mm; a box within 4 mm of that is grasped fully open)",
       .source = "ours", .min = 0.0, .max = 0.06});
    v("grasp_depth", grasp_depth,
      {.unit = "m", .meaning = "the finger ends this far below the object's top (at most 3/4 of its height)",
       .source = "ours", .min = 0.005, .max = 0.06});
    v("knowledge_spacing", knowledge_spacing,
      {.unit = "m", .meaning = "spacing of the true boxes' surface points the planner knows", .source = "ours",
       .min = 0.002, .max = 0.1});
  }
};

class OracleStrategy : public Strategy {
 public:
  explicit OracleStrategy(OracleStrategyParams p) : p_(p) {}
  StrategyInfo info() const override;
  Proposal propose(const Observation& obs) override;

 private:
  OracleStrategyParams p_;
};

// The oracle's grasps of one true object (base frame), best first.
std::vector<ProposedGrasp> oracle_grasps(const TrueObject& object, int index, const std::vector<TrueCircle>& circles,
                                         const OracleStrategyParams& p);

}  // namespace oac::strategies
