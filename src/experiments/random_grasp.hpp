#pragma once
// The parameters of `random_grasp` (thesis §7.2), in a header because the
// grasp attempt benchmark (bench/bench_grasp_attempt.cpp) runs the
// experiment's trial step by step and reads them as the experiment does.
#include "experiments/grasp_params.hpp"
#include "grasp/random_grasps.hpp"

namespace oac::experiments {

struct RandomGraspExperimentParams {
  ExplorationParams exploring;
  grasp::RandomGraspParams random_grasps;  // the thesis's box; closing_share from the scenario
  int batch_size = 200;                    // random hypotheses drawn at a time

  template <class Visitor>
  void visit(Visitor& v) {
    exploring.visit(v);
    v("closing_share", random_grasps.closing_share,
      {.meaning = "share of closing grasps", .source = "thesis ch. 7: \"majority ... by closing fingers\"; value ours",
       .min = 0.0, .max = 1.0});
    v("batch_size", batch_size,
      {.meaning = "random hypotheses drawn at a time", .source = "ours", .min = 1.0, .max = 100000.0});
  }
};

}  // namespace oac::experiments
