// `elasticity` ([D] §III-D, Figs. 10-11): the PG70 with tactile arrays closes
// at constant speed on a plastic cup until the arrays read a force threshold,
// at five heights from the bottom to the top; the force over the decrement of
// the finger distance is Hooke's law, its slope the local stiffness. Then
// repeats at the top and at the bottom: the decrement needed for 5 N forms
// two clusters, which [D] found clearly apart.
#include <algorithm>
#include <cmath>

#include "experiments/experiments.hpp"
#include "experiments/tactile_rig.hpp"
#include "harness/typed_params.hpp"
#include "sim/workcell.hpp"
#include "sim/world.hpp"  // contact_body

namespace oac::experiments {

namespace {

constexpr double kHousingAboveTcp = 0.042;  // the housing's lower face above the TCP

struct Squeeze {
  double height = 0;
  std::vector<double> decrement_mm, force_n;  // from the first reading on
  double decrement_at_threshold_mm = std::nan("");
  tactile::LineFit hooke;                     // force over decrement, N/mm
};

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? std::nan("") : s / v.size();
}

// Half the normal force of every contact between the cup's tree and a body
// other than the world: with the two jaws alone pressing it, their mean.
double grip_from_contacts(const mjModel* m, const mjData* d, int cup_body) {
  const int cup_root = m->body_rootid[cup_body];
  double total = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.exclude) continue;
    const int b0 = sim::contact_body(m, c, 0), b1 = sim::contact_body(m, c, 1);
    if (b0 < 0 || b1 < 0) continue;
    const bool cup0 = m->body_rootid[b0] == cup_root, cup1 = m->body_rootid[b1] == cup_root;
    if (cup0 == cup1 || (cup0 ? b1 : b0) == 0) continue;
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    total += std::abs(f[0]);
  }
  return total / 2;
}

double std_of(const std::vector<double>& v) {
  if (v.size() < 2) return std::nan("");
  const double m = mean_of(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / (v.size() - 1));
}

// Where the grip force that ends the close comes from.
enum class GripForceSource {
  arrays,  // the mean of the two inner tactile arrays: the robot's reading ([D] §III-D)
  oracle,  // half the normal contact force on the cup, from the simulation (a check of the cup model alone)
};
constexpr std::array<Choice<GripForceSource>, 2> kGripForceSourceNames{
    {{"arrays", GripForceSource::arrays}, {"oracle", GripForceSource::oracle}}};

// The parameters of an elasticity run ([D] §III-D gives the threshold, the
// heights and the repeats; the rest is ours).
struct ElasticityParams {
  MicronavParamGroup micronav;
  double force_threshold_n = 5.0;
  double close_speed_mm_s = 5.0;
  int heights = 5;
  double lowest_height_m = 0.028;
  double highest_height_m = 0.058;
  int repeats_top = 11;
  int repeats_bottom = 16;
  double grasp_jitter_mm = 0.05;
  double fit_from_fraction = 0.2;
  double sample_every_s = 0.01;
  GripForceSource grip_force = GripForceSource::arrays;

  template <class Visitor>
  void visit(Visitor& v) {
    micronav.visit(v);
    v("force_threshold_n", force_threshold_n,
      {.unit = "N", .meaning = "the close stops here", .source = "[D] Fig. 11: 5 N", .min = 0.5, .max = 50.0});
    v("close_speed_mm_s", close_speed_mm_s,
      {.unit = "mm/s", .meaning = "closing speed per jaw, constant", .source = "[D]: slowly, constant velocity",
       .min = 0.1, .max = 83.0});
    v("heights", heights,
      {.meaning = "grasp heights from the bottom to the top", .source = "[D]: five", .min = 2.0, .max = 20.0});
    v("lowest_height_m", lowest_height_m,
      {.unit = "m",
       .meaning = "TCP height of the bottom grasp above the table (at least where the housing clears the rim)",
       .source = "ours", .min = 0.02, .max = 0.2});
    v("highest_height_m", highest_height_m,
      {.unit = "m", .meaning = "TCP height of the top grasp (at most 12 mm under the rim)", .source = "ours",
       .min = 0.02, .max = 0.2});
    v("repeats_top", repeats_top, {.meaning = "repeats at the top", .source = "[D]: 11", .min = 0.0, .max = 100.0});
    v("repeats_bottom", repeats_bottom,
      {.meaning = "repeats at the bottom", .source = "[D]: 16", .min = 0.0, .max = 100.0});
    v("grasp_jitter_mm", grasp_jitter_mm,
      {.unit = "mm",
       .meaning = "std of the grasp position from repeat to repeat (the RX60 repeats to 0.02 mm; the cup stays put)",
       .source = "estimate", .min = 0.0, .max = 10.0});
    v("fit_from_fraction", fit_from_fraction,
      {.meaning = "Hooke's line fitted from this fraction of the threshold force up", .source = "ours", .min = 0.0,
       .max = 0.9});
    v("sample_every_s", sample_every_s,
      {.unit = "s", .meaning = "time between samples of force and finger distance", .source = "ours", .min = 0.001,
       .max = 1.0});
    v("grip_force", grip_force,
      {.meaning = "the grip force that ends the close: arrays (the mean of the two inner tactile arrays) or oracle "
                  "(half the normal contact force on the cup from the fingers, read from the simulation: a check "
                  "of the cup model apart from the sensor model)",
       .source = "[D] §III-D (arrays); ours (oracle)"},
      kGripForceSourceNames);
  }
};

harness::TrialResult run_elasticity(harness::TrialContext& ctx, const ElasticityParams& p) {
  const mjModel* m = ctx.model();
  const tactile::TactileSensors sensors(m, p.micronav.model(), ctx.seed);
  const auto inner_pos = sensors.array("fpos_inner"), inner_neg = sensors.array("fneg_inner");
  if (inner_pos.empty() || inner_neg.empty()) throw std::runtime_error("elasticity needs the tactile fingers (cartesian_pg70_tactile)");
  int cup = -1;
  for (std::size_t i = 0; i < ctx.workcell.objects.size(); ++i)
    if (ctx.workcell.objects[i].type == "elastic_cup") cup = static_cast<int>(i);
  if (cup < 0) throw std::runtime_error("elasticity needs an elastic_cup in the scene");
  const int cup_body = ctx.workcell.object_body[cup];
  const double cup_height = ctx.workcell.objects[cup].size.at("height");
  Rng noise(ctx.seed, "tactile_noise");
  Rng jitter(ctx.seed, "grasp_jitter");

  MountRig rig(ctx);
  mj_forward(m, ctx.data);  // the cup's pose, before anything has stepped
  rig.gripper().speed = p.close_speed_mm_s / 1000.0;
  const double threshold = p.force_threshold_n;
  const double pos_jitter = p.grasp_jitter_mm / 1000.0;
  const int every = std::max(1, static_cast<int>(std::lround(p.sample_every_s / m->opt.timestep)));

  auto squeeze = [&](double height) {
    Squeeze s;
    s.height = height;
    const Eigen::Vector3d c(ctx.data->xpos[3 * cup_body], ctx.data->xpos[3 * cup_body + 1], sim::CellLayout::floor_z);
    const Eigen::Vector3d tcp = c + Eigen::Vector3d(jitter.normal(0, pos_jitter), jitter.normal(0, pos_jitter),
                                                    height + jitter.normal(0, pos_jitter));
    rig.place_open_gripper(tcp);
    rig.hold(0.1);
    rig.gripper().command(0);
    double contact_distance = -1;
    for (int step = 1; step * m->opt.timestep < 20.0; ++step) {
      rig.step();
      if (step % every) continue;
      double f = 0;
      if (p.grip_force == GripForceSource::oracle) {
        f = grip_from_contacts(m, ctx.data, cup_body);
      } else {
        const auto r = sensors.read(ctx.data, &noise);
        // The grip force: the mean of the two fingers' inner arrays.
        f = 0.5 * (tactile::array_force(r, inner_pos) + tactile::array_force(r, inner_neg));
      }
      if (f <= 0) continue;
      if (contact_distance < 0) contact_distance = rig.finger_distance();
      const double dec = (contact_distance - rig.finger_distance()) * 1000;
      s.decrement_mm.push_back(dec);
      s.force_n.push_back(f);
      if (f >= threshold) {
        s.decrement_at_threshold_mm = dec;
        break;
      }
      if (rig.jaw() < 0.001) break;  // closed through: nothing to squeeze
    }
    // Hooke's law on the squeeze, past the first touch (where one row of
    // elements after the other comes into contact on the slightly conical wall).
    std::vector<double> x, y;
    for (std::size_t i = 0; i < s.force_n.size(); ++i)
      if (s.force_n[i] >= p.fit_from_fraction * threshold) x.push_back(s.decrement_mm[i]), y.push_back(s.force_n[i]);
    s.hooke = tactile::fit_line(x, y);
    rig.open_gripper();
    return s;
  };

  const int heights = p.heights;
  // The PG70's fingers are 60 mm long: the housing stands 42 mm above the
  // TCP, so it must clear the rim.
  const double low = std::max(p.lowest_height_m, cup_height - kHousingAboveTcp + 0.003);
  const double high = std::min(p.highest_height_m, cup_height - 0.012);
  std::vector<Squeeze> profile;
  for (int k = 0; k < heights; ++k) profile.push_back(squeeze(low + (high - low) * k / std::max(1, heights - 1)));
  std::vector<double> top, bottom;
  for (int i = 0; i < p.repeats_top; ++i) top.push_back(squeeze(high).decrement_at_threshold_mm);
  for (int i = 0; i < p.repeats_bottom; ++i) bottom.push_back(squeeze(low).decrement_at_threshold_mm);

  harness::TrialResult r;
  nlohmann::json fig10 = nlohmann::json::array();
  int missed = 0;
  for (const auto& s : profile) {
    fig10.push_back({{"height_m", s.height}, {"decrement_mm", s.decrement_mm}, {"force_n", s.force_n},
                     {"stiffness_n_per_mm", s.hooke.slope}, {"hooke_residual_n", s.hooke.residual}});
    if (std::isnan(s.decrement_at_threshold_mm)) ++missed;
  }
  auto drop_nan = [&](std::vector<double>& v) {
    const auto before = v.size();
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
    missed += static_cast<int>(before - v.size());
  };
  drop_nan(top);
  drop_nan(bottom);
  r.metrics["stiffness_top"] = profile.back().hooke.slope;
  r.metrics["stiffness_bottom"] = profile.front().hooke.slope;
  // Hooke's law holds when the line explains the squeeze: residual over the force range.
  double worst = 0;
  for (const auto& s : profile) worst = std::max(worst, s.hooke.residual / threshold);
  r.metrics["hooke_residual_fraction"] = worst;
  // Stiffness rising toward the bottom: the slope of stiffness over height
  // (negative when the bottom is stiffer).
  std::vector<double> hs, ks;
  for (const auto& s : profile) hs.push_back(s.height), ks.push_back(s.hooke.slope);
  r.metrics["stiffness_slope_per_m"] = tactile::fit_line(hs, ks).slope;
  r.metrics["distance_top_mm"] = mean_of(top);
  r.metrics["distance_bottom_mm"] = mean_of(bottom);
  // The gap between the two clusters of Fig. 11 over their spread.
  const double spread = std_of(top) + std_of(bottom);
  r.metrics["separation"] = spread > 0 ? (mean_of(top) - mean_of(bottom)) / spread : std::nan("");
  r.metrics["missed"] = missed;
  r.details["fig10"] = fig10;
  r.details["observation"] = {{"grip_force", choice_name(kGripForceSourceNames, p.grip_force)}};
  r.details["fig11"] = {{"top_mm", top}, {"bottom_mm", bottom}, {"top_height_m", high}, {"bottom_height_m", low}};
  r.sim_time = ctx.data->time;
  return r;
}

}  // namespace

harness::Experiment elasticity_experiment() {
  harness::Experiment e;
  e.name = "elasticity";
  e.description = "Squeeze a plastic cup at constant speed to a force threshold at five heights (Hooke's law per height), then repeats at the top and the bottom to 5 N.";
  e.source = "[D] section III-D, Figs. 10-11";
  e.robots = {"cartesian_pg70_tactile"};
  harness::set_params<ElasticityParams>(e);
  e.metrics = {
      {"stiffness_top", "N/mm", "slope of Hooke's line, grip force over the finger distance's decrement, at the highest grasp ([D] §III-D, Fig. 10)"},
      {"stiffness_bottom", "N/mm", "the same at the lowest grasp"},
      {"hooke_residual_fraction", "", "largest RMS residual of Hooke's line over the threshold force, across the heights: small where Hooke's law holds"},
      {"stiffness_slope_per_m", "N/mm/m", "slope of the stiffness over the grasp height: negative when the bottom is stiffer"},
      {"distance_top_mm", "mm", "mean decrement of the finger distance that reached the threshold force at the top, over the repeats ([D] Fig. 11)"},
      {"distance_bottom_mm", "mm", "the same at the bottom"},
      {"separation", "", "gap between the top and bottom clusters of [D] Fig. 11 over the sum of their standard deviations ([D]: clearly apart)"},
      {"missed", "", "squeezes, profile and repeats, that never reached the threshold force"},
  };
  e.run_trial = harness::with_params<ElasticityParams>(run_elasticity);
  return e;
}

}  // namespace oac::experiments
