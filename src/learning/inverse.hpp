#pragma once
// The inverse of the learned forward model ([E]): the (point, angle) whose
// predicted motion is nearest the desired one. The inverse is underdetermined,
// so [E] minimises the norm of the error between predicted and desired motion,
// optionally ignoring rotation or preferring stable pushes. NLopt: DIRECT-L
// over the whole (s, angle) box, then BOBYQA from its best point.
#include <functional>

#include "learning/poking_world.hpp"

namespace oac::learning {

struct InverseOptions {
  double rotation_weight = 0.02;            // m per rad: weight of (dθ - desired dθ); 0 ignores rotation ([E])
  double stability_weight = 0.0;            // m: penalty (angle/angle_max)² · w, prefers perpendicular pokes ([E])
  int global_evaluations = 300;
  int local_evaluations = 80;
};

struct InverseResult {
  Poke poke;
  Outcome predicted;
  double cost = 0;
};

// `predict` is the forward model, `feasible` the world's check; the desired
// motion is in the object frame.
InverseResult solve_inverse(const std::function<Outcome(const Poke&)>& predict, const std::function<bool(const Poke&)>& feasible,
                            double perimeter, double angle_max, const Outcome& desired, const InverseOptions& options);

}  // namespace oac::learning
