#include "learning/inverse.hpp"

#include <cmath>
#include <nlopt.hpp>

namespace oac::learning {

namespace {

struct Problem {
  const std::function<Outcome(const Poke&)>* predict;
  const std::function<bool(const Poke&)>* feasible;
  double angle_max;
  Outcome desired;
  InverseOptions options;
};

double cost_of(const Problem& p, const Poke& poke) {
  const Outcome o = (*p.predict)(poke);
  const double ex = o.dx - p.desired.dx, ey = o.dy - p.desired.dy;
  const double er = p.options.rotation_weight * (o.dtheta - p.desired.dtheta);
  const double st = p.options.stability_weight * (poke.angle / p.angle_max) * (poke.angle / p.angle_max);
  // Infeasible pokes (the finger would start inside the object) cost a lot but
  // smoothly, so the local search can still leave them.
  const double infeasible = (*p.feasible)(poke) ? 0.0 : 1.0;
  return ex * ex + ey * ey + er * er + st * std::abs(st) + infeasible;
}

double objective(unsigned, const double* x, double*, void* data) {
  const auto* p = static_cast<const Problem*>(data);
  return cost_of(*p, Poke{x[0], x[1]});
}

}  // namespace

InverseResult solve_inverse(const std::function<Outcome(const Poke&)>& predict, const std::function<bool(const Poke&)>& feasible,
                            double perimeter, double angle_max, const Outcome& desired, const InverseOptions& options) {
  Problem problem{&predict, &feasible, angle_max, desired, options};
  const std::vector<double> lo{0.0, -angle_max}, hi{perimeter, angle_max};
  std::vector<double> x{0.5 * perimeter, 0.0};
  double best = 0;
  nlopt::opt global(nlopt::GN_DIRECT_L, 2);
  global.set_lower_bounds(lo);
  global.set_upper_bounds(hi);
  global.set_min_objective(objective, &problem);
  global.set_maxeval(options.global_evaluations);
  try {
    global.optimize(x, best);
  } catch (const std::exception&) {
    // NLopt throws on roundoff-limited stops; x holds the best point so far.
  }
  nlopt::opt local(nlopt::LN_BOBYQA, 2);
  local.set_lower_bounds(lo);
  local.set_upper_bounds(hi);
  local.set_min_objective(objective, &problem);
  local.set_maxeval(options.local_evaluations);
  local.set_xtol_abs(1e-5);
  std::vector<double> y = x;
  double best_local = best;
  try {
    local.optimize(y, best_local);
  } catch (const std::exception&) {
  }
  if (best_local < best && feasible(Poke{y[0], y[1]})) x = y;
  const Poke poke{x[0], x[1]};
  return {poke, predict(poke), cost_of(problem, poke)};
}

}  // namespace oac::learning
