// `haptic_weight` ([D] §III-C, Figs. 8-9): the PG70 with tactile arrays
// grasps a cup until each inner array reads at least the grip force, lifts
// it 1 cm, and the readings before and after give d = s - n over the N-S
// pairs (N is up, the lifting direction). The cup is filled step by step with
// steel discs; the least-squares line of d over the weight, and repeats at the
// full weight for the spread.
//
// What the robot knows: [D] moved the gripper "to the specified location of
// a cup on a table"; `cup_location` says where that location comes from, and
// `oracle` (the cup's true position, re-read before every lift) is the
// default, recorded in the trial's `observation`. Whether a lift held the cup
// is the robot's own reading: the finger distance (thesis §5, "bigger than
// zero") and both inner arrays still reading a contact; the cup's true height
// only scores it (`not_lifted_truth`, `held_misread`).
#include <algorithm>
#include <cmath>

#include "experiments/experiments.hpp"
#include "experiments/tactile_rig.hpp"
#include "experiments/told_location.hpp"
#include "harness/typed_params.hpp"
#include "sim/workcell.hpp"

namespace oac::experiments {

namespace {

using tactile::Quadrant;

struct Lift {
  double weight_n = 0;              // the true weight lifted (scoring)
  double d_before = 0, d_after = 0; // mean s - n over the inner elements that read
  double grip_n = 0;                // the arrays' force when the close stopped
  bool held = false;                // sensed: finger distance and both inner arrays after the lift
  bool lifted_truth = false;        // scoring: the cup rose with the gripper
};

// Mean s - n over the elements of both inner arrays that read anything.
double mean_s_minus_n(const std::vector<tactile::ElementReading>& r, const std::vector<int>& elements) {
  double sum = 0;
  int n = 0;
  for (int k : elements)
    if (r[k].element_force() > 0) sum += r[k].force[Quadrant::S] - r[k].force[Quadrant::N], ++n;
  return n ? sum / n : 0.0;
}

// The parameters of a haptic weight run ([D] §III-C gives the grip force,
// the lift and the repeats; the rest is ours).
struct HapticWeightParams {
  MicronavParamGroup micronav;
  double grip_force_n = 0.5;
  double lift_m = 0.01;
  double lift_speed_mm_s = 10.0;
  double hold_s = 0.5;
  double close_speed_mm_s = 2.0;
  double grasp_height_m = 0.065;
  double grasp_jitter_mm = 0.5;
  int fill_steps = 6;
  int repeats_full = 20;
  int samples = 50;
  ObjectLocation cup_location = ObjectLocation::oracle;
  double empty_margin = 0.001;

  template <class Visitor>
  void visit(Visitor& v) {
    micronav.visit(v);
    v("cup_location", cup_location,
      {.meaning = "where the gripper grasps: oracle (the cup's true position before each lift) or scene (the "
                  "position the scenario gives it)",
       .source = "[D] §III-C: \"the specified location of a cup on a table\""},
      kObjectLocationNames);
    v("empty_margin", empty_margin,
      {.unit = "m", .meaning = "a lift held the cup when the finger distance after it is bigger than this",
       .source = "thesis §5: \"bigger than zero\"; tolerance as the grasp attempt's", .min = 0.0, .max = 0.02});
    v("grip_force_n", grip_force_n,
      {.unit = "N", .meaning = "force each inner array must read before lifting", .source = "[D] §III-C: 0.5 N",
       .min = 0.05, .max = 50.0});
    v("lift_m", lift_m, {.unit = "m", .meaning = "lift height", .source = "[D]: 1 cm", .min = 0.001, .max = 0.1});
    v("lift_speed_mm_s", lift_speed_mm_s,
      {.unit = "mm/s", .meaning = "lift speed", .source = "[D]: slowly; value ours", .min = 0.1, .max = 100.0});
    v("hold_s", hold_s,
      {.unit = "s", .meaning = "wait after the lift for the tips to settle",
       .source = "[D]: until equilibrium; value ours", .min = 0.0, .max = 10.0});
    v("close_speed_mm_s", close_speed_mm_s,
      {.unit = "mm/s", .meaning = "closing speed per jaw", .source = "[D]: slowly; value ours", .min = 0.1,
       .max = 83.0});
    v("grasp_height_m", grasp_height_m,
      {.unit = "m", .meaning = "TCP height above the table (the housing, 42 mm above the TCP, must clear the rim)",
       .source = "ours", .min = 0.02, .max = 0.2});
    v("grasp_jitter_mm", grasp_jitter_mm,
      {.unit = "mm", .meaning = "std of the grasp position from repeat to repeat", .source = "estimate", .min = 0.0,
       .max = 10.0});
    v("fill_steps", fill_steps,
      {.meaning = "discs added one by one (each a measurement)", .source = "ours", .min = 0.0, .max = 50.0});
    v("repeats_full", repeats_full,
      {.meaning = "repeats at the full weight", .source = "[D]: 20 at 400 g", .min = 0.0, .max = 200.0});
    v("samples", samples,
      {.meaning = "readings (1 kHz) averaged before and after lifting", .source = "ours", .min = 1.0,
       .max = 10000.0});
  }
};

harness::TrialResult run_haptic_weight(harness::TrialContext& ctx, const HapticWeightParams& p) {
  const mjModel* m = ctx.model();
  const tactile::TactileSensors sensors(m, p.micronav.model(), ctx.seed);
  const auto inner_pos = sensors.array("fpos_inner"), inner_neg = sensors.array("fneg_inner");
  if (inner_pos.empty() || inner_neg.empty()) throw std::runtime_error("haptic_weight needs the tactile fingers (cartesian_pg70_tactile)");
  std::vector<int> inner = inner_pos;
  inner.insert(inner.end(), inner_neg.begin(), inner_neg.end());
  Rng noise(ctx.seed, "tactile_noise");
  Rng jitter(ctx.seed, "grasp_jitter");

  // The cup is the scene's first object that is not a disc; the discs fill it.
  int cup = -1;
  std::vector<int> discs;
  for (std::size_t i = 0; i < ctx.workcell.objects.size(); ++i) {
    if (ctx.workcell.objects[i].type == "weight_disc")
      discs.push_back(static_cast<int>(i));
    else if (cup < 0)
      cup = static_cast<int>(i);
  }
  if (cup < 0) throw std::runtime_error("haptic_weight needs a cup in the scene");
  const auto& cup_inst = ctx.workcell.objects[cup];
  const int cup_body = ctx.workcell.object_body[cup];
  const double bottom = cup_inst.size.count("bottom") ? cup_inst.size.at("bottom") : 0.005;

  MountRig rig(ctx);
  const double grip = p.grip_force_n;
  const double lift = p.lift_m;
  const double grasp_height = p.grasp_height_m;
  const double pos_jitter = p.grasp_jitter_mm / 1000.0;
  rig.gripper().speed = p.close_speed_mm_s / 1000.0;

  auto grasp_and_lift = [&](double weight_n) {
    Lift out;
    out.weight_n = weight_n;
    Eigen::Vector3d c = told_position(ctx, cup, p.cup_location);
    c.z() = sim::CellLayout::floor_z;
    const Eigen::Vector3d tcp = c + Eigen::Vector3d(jitter.normal(0, pos_jitter), jitter.normal(0, pos_jitter),
                                                    grasp_height + jitter.normal(0, pos_jitter));
    rig.place_open_gripper(tcp);
    rig.hold(0.1);
    // Close slowly until each inner array reads the grip force ([D]: 0.5 N).
    rig.gripper().command(0);
    const double dt = m->opt.timestep;
    for (double t = 0; t < 10.0; t += dt) {
      rig.step();
      const auto r = sensors.read(ctx.data, &noise);
      if (tactile::array_force(r, inner_pos) >= grip && tactile::array_force(r, inner_neg) >= grip) {
        out.grip_n = 0.5 * (tactile::array_force(r, inner_pos) + tactile::array_force(r, inner_neg));
        break;
      }
    }
    // The PG70 holds a grasp by its force limit: it keeps closing with the
    // force the arrays read when the close stopped. The limit is the sum over
    // both jaws (Schunk's definition): each finger presses with half of it.
    const double limit = rig.gripper().force_limit;
    rig.gripper().force_limit = 2.0 * std::max(out.grip_n, grip);
    rig.hold(0.1);
    const int samples = p.samples;
    out.d_before = mean_s_minus_n(average_readings(rig, sensors, samples, noise), inner);
    const double z0 = ctx.data->xpos[3 * cup_body + 2];
    rig.move_by({0, 0, lift}, p.lift_speed_mm_s / 1000.0);
    rig.hold(p.hold_s);
    const auto after = average_readings(rig, sensors, samples, noise);
    out.d_after = mean_s_minus_n(after, inner);
    out.held = rig.finger_distance() > p.empty_margin && tactile::array_force(after, inner_pos) > 0 &&
               tactile::array_force(after, inner_neg) > 0;
    out.lifted_truth = ctx.data->xpos[3 * cup_body + 2] - z0 > 0.5 * lift;
    // Put it back down and let go.
    rig.move_by({0, 0, -lift}, p.lift_speed_mm_s / 1000.0);
    rig.gripper().force_limit = limit;
    rig.open_gripper();
    rig.move_by({0, 0, 0.06}, 0.05);
    return out;
  };

  const double g = -m->opt.gravity[2];
  double weight = m->body_mass[cup_body] * g;
  // The discs wait where the scene put them, away from the cup.
  rig.place(Eigen::Vector3d(0.45, 0, 0.3), tilted_tool(0, 0));
  rig.hold(0.2);

  std::vector<Lift> sweep, repeats;
  double stack = bottom;
  const int fill = std::min<int>(p.fill_steps, static_cast<int>(discs.size()));
  for (int k = 0; k <= fill; ++k) {
    if (k > 0) {
      const auto& disc = ctx.workcell.objects[discs[k - 1]];
      const int q = ctx.workcell.object_qpos[discs[k - 1]];
      ctx.data->qpos[q] = ctx.data->xpos[3 * cup_body];
      ctx.data->qpos[q + 1] = ctx.data->xpos[3 * cup_body + 1];
      ctx.data->qpos[q + 2] = sim::CellLayout::floor_z + stack + 0.001;
      for (int i = 0; i < 4; ++i) ctx.data->qpos[q + 3 + i] = i == 0 ? 1 : 0;
      for (int i = 0; i < 6; ++i) ctx.data->qvel[ctx.workcell.object_dof[discs[k - 1]] + i] = 0;
      mj_forward(m, ctx.data);
      stack += disc.size.at("thickness");
      weight += m->body_mass[ctx.workcell.object_body[discs[k - 1]]] * g;
      rig.hold(0.5);
    }
    sweep.push_back(grasp_and_lift(weight));
  }
  for (int i = 0; i < p.repeats_full; ++i) repeats.push_back(grasp_and_lift(weight));

  harness::TrialResult r;
  std::vector<double> w, d;
  nlohmann::json fig9 = nlohmann::json::array();
  int dropped = 0, not_lifted = 0, misread = 0;
  for (const auto* lifts : {&sweep, &repeats})
    for (const auto& l : *lifts) {
      not_lifted += !l.lifted_truth;
      misread += l.held != l.lifted_truth;
    }
  nlohmann::json repeats_held = nlohmann::json::array();
  for (const auto& l : repeats) repeats_held.push_back({{"held", l.held}, {"lifted_truth", l.lifted_truth}});
  for (const auto& l : sweep) {
    fig9.push_back({{"weight_n", l.weight_n}, {"d_n", l.d_after - l.d_before}, {"d_after_n", l.d_after},
                    {"grip_n", l.grip_n}, {"held", l.held}, {"lifted_truth", l.lifted_truth}});
    if (!l.held) {
      ++dropped;
      continue;
    }
    w.push_back(l.weight_n);
    d.push_back(l.d_after - l.d_before);
  }
  std::vector<double> full;
  for (const auto& l : repeats) {
    if (!l.held) ++dropped;
    else full.push_back(l.d_after - l.d_before);
  }
  const tactile::LineFit fit = tactile::fit_line(w, d);
  double mean = 0, var = 0;
  for (double x : full) mean += x / full.size();
  for (double x : full) var += (x - mean) * (x - mean);
  r.metrics["slope"] = fit.slope;
  r.metrics["offset_n"] = fit.offset;
  r.metrics["residual"] = fit.residual;
  r.metrics["std_at_full_n"] = full.size() > 1 ? std::sqrt(var / (full.size() - 1)) : std::nan("");
  r.metrics["mean_at_full_n"] = mean;
  r.metrics["full_weight_g"] = weight / g * 1000;
  r.metrics["dropped"] = dropped;
  r.metrics["not_lifted_truth"] = not_lifted;
  r.metrics["held_misread"] = misread;
  r.details["fig9"] = fig9;
  r.details["repeats_held"] = repeats_held;
  r.details["observation"] = {{"cup_location", choice_name(kObjectLocationNames, p.cup_location)}};
  r.details["repeats_d_n"] = full;
  r.sim_time = ctx.data->time;
  return r;
}

}  // namespace

harness::Experiment haptic_weight_experiment() {
  harness::Experiment e;
  e.name = "haptic_weight";
  e.description = "Grasp a cup with the tactile arrays, lift it 1 cm, d = s - n over the N-S pairs; the cup filled step by step; the line of d over weight and the spread of repeats at the full weight.";
  e.source = "[D] section III-C, Figs. 8-9";
  e.robots = {"cartesian_pg70_tactile"};
  harness::set_params<HapticWeightParams>(e);
  e.metrics = {
      {"slope", "", "d = s - n (N, after minus before the lift) per newton of weight: the least-squares line over the held fill steps ([D] §III-C, Fig. 9)"},
      {"offset_n", "N", "that line's d at zero weight"},
      {"residual", "N", "RMS residual of d about the line"},
      {"std_at_full_n", "N", "standard deviation of d over the repeats at the full weight ([D]: 20 repeats at 400 g)"},
      {"mean_at_full_n", "N", "mean d over the repeats at the full weight"},
      {"full_weight_g", "g", "true mass of the cup with every disc in it (truth)"},
      {"dropped", "", "lifts, fill steps and repeats, that the robot read as not holding the cup (finger distance, inner arrays); left out of the line and the spread"},
      {"not_lifted_truth", "", "lifts in which the cup did not rise with the gripper (truth, scoring only)"},
      {"held_misread", "", "lifts whose sensed hold disagrees with the truth (scoring only)"},
  };
  e.run_trial = harness::with_params<HapticWeightParams>(run_haptic_weight);
  return e;
}

}  // namespace oac::experiments
