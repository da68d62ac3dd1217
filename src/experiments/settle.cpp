// `settle`: objects dropped into the workspace come to rest under physics.
// Checks that the cell's contact model gives physically valid scenes before
// any grasping is scored on them.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>
#include <utility>

#include "experiments/experiments.hpp"
#include "skills/session.hpp"
#include "harness/typed_params.hpp"
#include "sim/world.hpp"

namespace oac::experiments {

namespace {

// The parameters of a settle run (defaults: this testbed's own; the source
// has no values for a physics check).
struct SettleParams {
  double rest_linear_speed = 0.005;
  double rest_angular_speed = 0.05;
  double rest_hold_s = 0.25;
  double max_settle_s = 6.0;
  double energy_window_s = 1.0;
  double upright_probability = 0.7;

  template <class Visitor>
  void visit(Visitor& v) {
    v("rest_linear_speed", rest_linear_speed,
      {.unit = "m/s", .meaning = "an object below this speed (and the angular one) is at rest", .source = "ours",
       .min = 0.0, .max = 1.0});
    v("rest_angular_speed", rest_angular_speed,
      {.unit = "rad/s", .meaning = "angular speed below which an object is at rest", .source = "ours", .min = 0.0,
       .max = 10.0});
    v("rest_hold_s", rest_hold_s,
      {.unit = "s", .meaning = "every object must stay at rest this long", .source = "ours", .min = 0.0, .max = 5.0});
    v("max_settle_s", max_settle_s,
      {.unit = "s", .meaning = "give up settling after this much simulated time", .source = "ours", .min = 0.1,
       .max = 60.0});
    v("energy_window_s", energy_window_s,
      {.unit = "s", .meaning = "window after rest over which energy drift and penetration are measured",
       .source = "ours", .min = 0.0, .max = 10.0});
    v("upright_probability", upright_probability,
      {.meaning = "probability that a randomised object is dropped upright", .source = "ours", .min = 0.0,
       .max = 1.0});
  }
};

// Gravitational potential (relative to the floor) plus kinetic energy of the free objects.
double object_energy(const sim::Workcell& wc, const mjData* d) {
  const mjModel* m = wc.model.get();
  const double g = -m->opt.gravity[2];
  double potential = 0;
  for (std::size_t i = 0; i < wc.objects.size(); ++i) {
    if (wc.object_dof[i] < 0) continue;
    const int b = wc.object_body[i];
    potential += m->body_mass[b] * g * (d->xipos[3 * b + 2] - sim::CellLayout::floor_z);
  }
  return potential + sim::object_motion(wc, d).kinetic_energy;
}

bool is_object_body(const sim::Workcell& wc, int body) {
  for (int b : wc.object_body)
    if (b == body) return true;
  return false;
}

// Deepest contact involving an object (m, positive = penetration).
double max_object_penetration(const sim::Workcell& wc, const mjData* d) {
  double deepest = 0;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.exclude) continue;
    const mjModel* m = wc.model.get();
    if (!is_object_body(wc, sim::contact_body(m, con, 0)) && !is_object_body(wc, sim::contact_body(m, con, 1))) continue;
    deepest = std::max(deepest, -con.dist);
  }
  return deepest;
}

// An object's linear and angular speed (m/s, rad/s) from its free joint.
std::pair<double, double> object_speeds(const mjData* d, int dof) {
  const double* v = d->qvel + dof;
  return {std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5])};
}

int objects_at_rest(const sim::Workcell& wc, const mjData* d, double v_rest, double w_rest) {
  int n = 0;
  for (std::size_t i = 0; i < wc.objects.size(); ++i) {
    if (wc.object_dof[i] < 0) continue;
    const auto [lin, ang] = object_speeds(d, wc.object_dof[i]);
    if (lin < v_rest && ang < w_rest) ++n;
  }
  return n;
}

// The bodies an object touches now (by name, each once, the floor as its
// geom's name): what a still-moving object rocks or rolls on.
nlohmann::json touching(const mjModel* m, const mjData* d, int body) {
  std::vector<std::string> names;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.exclude) continue;  // in a gap: found, but pushes nothing
    for (int side = 0; side < 2; ++side) {
      if (sim::contact_body(m, con, side) != body) continue;
      const int other_geom = con.geom[1 - side];
      const int other = sim::contact_body(m, con, 1 - side);
      const char* name = other == 0 && other_geom >= 0 ? mj_id2name(m, mjOBJ_GEOM, other_geom)
                                                       : mj_id2name(m, mjOBJ_BODY, other);
      const std::string text = name ? name : "body " + std::to_string(other);
      if (std::find(names.begin(), names.end(), text) == names.end()) names.push_back(text);
    }
  }
  return names;
}

// The free objects above either rest speed, with their speeds and what they touch.
nlohmann::json moving_objects(const sim::Workcell& wc, const mjModel* m, const mjData* d, double v_rest,
                              double w_rest) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < wc.objects.size(); ++i) {
    if (wc.object_dof[i] < 0) continue;
    const auto [lin, ang] = object_speeds(d, wc.object_dof[i]);
    if (lin >= v_rest || ang >= w_rest)
      out.push_back({{"object", wc.objects[i].name},
                     {"linear_speed", lin},
                     {"angular_speed", ang},
                     {"touching", touching(m, d, wc.object_body[i])}});
  }
  return out;
}

harness::TrialResult run_settle(harness::TrialContext& ctx, const SettleParams& p) {
  const double v_rest = p.rest_linear_speed;
  const double w_rest = p.rest_angular_speed;
  const double rest_hold = p.rest_hold_s;
  const double max_settle = p.max_settle_s;
  const double window = p.energy_window_s;
  const sim::Workcell& wc = ctx.workcell;
  const mjModel* m = ctx.model();

  skills::RobotSession robot(ctx.stepper, robot::kHome);
  Rng layout = skills::scene_layout_rng(ctx);
  sim::place_random_objects(wc, ctx.data, layout, p.upright_probability);
  mj_forward(m, ctx.data);
  const double e_start = object_energy(wc, ctx.data);

  int n_free = 0;
  for (int dof : wc.object_dof) n_free += dof >= 0;

  // Settled when every object has stayed below the rest speeds for rest_hold_s.
  double rest_since = -1;
  double time_to_rest = max_settle;
  bool settled = false;
  const int check_every = std::max(1, static_cast<int>(std::lround(0.01 / m->opt.timestep)));
  while (ctx.data->time < max_settle) {
    for (int k = 0; k < check_every; ++k) robot.step();
    const bool still = objects_at_rest(wc, ctx.data, v_rest, w_rest) == n_free;
    if (!still) {
      rest_since = -1;
      continue;
    }
    if (rest_since < 0) rest_since = ctx.data->time;
    if (ctx.data->time - rest_since >= rest_hold) {
      time_to_rest = rest_since;
      settled = true;
      break;
    }
  }

  harness::TrialResult r;
  // Which objects kept the scene from settling, and how fast they went when
  // the time ran out: the first thing to look at when `settled` is 0.
  if (!settled) {
    r.details["still_moving"] = moving_objects(wc, ctx.model(), ctx.data, v_rest, w_rest);
    // All at rest at the end but not yet for rest_hold_s: since when.
    if (rest_since >= 0) r.details["at_rest_since_s"] = rest_since;
  }

  // A resting scene must stay put: energy drift and penetration over a window.
  const double e_rest = object_energy(wc, ctx.data);
  double penetration = max_object_penetration(wc, ctx.data);
  const double t_window_end = ctx.data->time + window;
  while (ctx.data->time < t_window_end) {
    for (int k = 0; k < check_every; ++k) robot.step();
    penetration = std::max(penetration, max_object_penetration(wc, ctx.data));
  }
  const double e_end = object_energy(wc, ctx.data);
  const double released = std::max(e_start - e_rest, 1e-9);

  r.metrics["objects"] = n_free;
  r.metrics["settled"] = settled ? 1.0 : 0.0;
  r.metrics["at_rest_fraction"] = n_free ? static_cast<double>(objects_at_rest(wc, ctx.data, v_rest, w_rest)) / n_free : 1.0;
  r.metrics["time_to_rest_s"] = time_to_rest;
  r.metrics["max_penetration_mm"] = penetration * 1000.0;
  r.metrics["energy_drift"] = (e_end - e_rest) / released;
  if (r.metrics["at_rest_fraction"] < 1.0) r.details["moving_after_window"] = moving_objects(wc, ctx.model(), ctx.data, v_rest, w_rest);
  r.events = robot.events();
  r.images = skills::save_trial_images(ctx, "settled");
  return r;
}

}  // namespace

harness::Experiment settle_experiment() {
  harness::Experiment e;
  e.name = "settle";
  e.description = "Drop objects into the workspace and let physics settle them; checks rest, penetration and energy.";
  e.source = "the testbed's physics check; scenes as thesis [F] section 7.2";
  harness::set_params<SettleParams>(e);
  e.metrics = {
      {"objects", "", "free objects dropped into the workspace"},
      {"settled", "", "1 when every object stayed below both rest speeds for `rest_hold_s` within `max_settle_s`, else 0"},
      {"at_rest_fraction", "", "share of the objects below both rest speeds at the end of the energy window"},
      {"time_to_rest_s", "s", "simulated time at which every object came to rest and then stayed so for `rest_hold_s` (`max_settle_s` when they did not)"},
      {"max_penetration_mm", "mm", "deepest contact penetration involving an object, from rest to the end of the energy window"},
      {"energy_drift", "", "change of the objects' potential plus kinetic energy over the window after rest, over the energy released while settling (0: a resting scene keeps its energy)"},
  };
  e.run_trial = harness::with_params<SettleParams>(run_settle);
  return e;
}

}  // namespace oac::experiments
