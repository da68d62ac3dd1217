// `tactile_calibration` ([D] §II, Fig. 3): one MicroNav element on the probe
// is pressed perpendicular onto a force-measuring plate at rising force; the
// plate's force and the four sub-sensors' conductances are sampled, and a
// least-squares line of conductance over force is fitted below 4 N per
// quadrant. Every trial is a new element (its own part-to-part spread).
//
// [D]'s footnote to Fig. 3: its W sub-sensor grew "clearly faster" than the
// other three, from "a tangential force component acting upon the sensor
// tip, which in turn leads to a torque applied to the sensing area". With
// `tip_drag_mm_s` > 0 the tool moves sideways toward E while it presses, the
// plate's friction pulls the tip toward W, and the footnote's effect shows in
// `w_slope_ratio` and `we_imbalance` (docs/tactile.md).
#include <algorithm>
#include <cmath>

#include "core/numeric.hpp"
#include "experiments/experiments.hpp"
#include "experiments/tactile_rig.hpp"
#include "harness/typed_params.hpp"
#include "sim/workcell.hpp"

namespace oac::experiments {

namespace {

using tactile::Quadrant;

constexpr const char* kQuadrantNames[4] = {"n", "s", "w", "e"};

// 0, not core's NaN, when there is no sample: the value these metrics have
// always had then (the fits above need five samples per quadrant, so it does
// not arise in a finished press).
double median_or_zero(const std::vector<double>& v) { return v.empty() ? 0.0 : median(v); }

// The element's y axis (toward W) in the world frame.
Eigen::Vector3d element_y_world(harness::TrialContext& ctx, const tactile::Element& element) {
  const mjtNum* r = ctx.data->site_xmat + 9 * element.site;
  return {r[1], r[4], r[7]};
}

// The parameters of a tactile calibration run ([D] §II gives the 4 N fit
// range; the speeds are ours, for the stiffly carried tool).
struct TactileCalibrationParams {
  MicronavParamGroup micronav;
  double max_force_n = 6.0;
  double fit_max_force_n = 4.0;
  double approach_speed_mm_s = 0.1;
  double press_speed_mm_s = 0.02;
  double tip_drag_mm_s = 0.0;
  double sample_every_s = 0.001;
  int noslip_iterations = 0;

  template <class Visitor>
  void visit(Visitor& v) {
    micronav.visit(v);
    v("max_force_n", max_force_n,
      {.unit = "N", .meaning = "the press stops here (beyond the fit range, to show the bend)", .source = "ours",
       .min = 0.5, .max = 30.0});
    v("fit_max_force_n", fit_max_force_n,
      {.unit = "N", .meaning = "samples up to this force are fitted", .source = "[D] §II: above 4 N disregarded",
       .min = 0.3, .max = 30.0});
    v("approach_speed_mm_s", approach_speed_mm_s,
      {.unit = "mm/s", .meaning = "the probe's speed toward the plate (from 0.3 mm) until it touches",
       .source = "ours", .min = 0.001, .max = 50.0});
    v("press_speed_mm_s", press_speed_mm_s,
      {.unit = "mm/s", .meaning = "the press from the first touch (the force rises about 700 N per mm)",
       .source = "ours", .min = 0.001, .max = 50.0});
    v("tip_drag_mm_s", tip_drag_mm_s,
      {.unit = "mm/s",
       .meaning = "the tool's sideways speed toward E while it presses, so that the plate's friction pulls the tip "
       "toward W (0: [D]'s perpendicular press)", .source = "ours ([D] §II footnote)", .min = 0.0, .max = 50.0});
    v("sample_every_s", sample_every_s,
      {.unit = "s", .meaning = "time between samples of force and conductance", .source = "ours", .min = 0.001,
       .max = 1.0});
    v("noslip_iterations", noslip_iterations,
      {.meaning = "MuJoCo's noslip iterations: with them a stuck tip holds on the plate and the dragged mount's "
       "weld shears it, so the push grows with the press; without them stuck friction creeps and the push is set by "
       "the drag speed (docs/tactile.md)", .source = "ours", .min = 0.0, .max = 100.0});
  }
};

harness::TrialResult run_tactile_calibration(harness::TrialContext& ctx, const TactileCalibrationParams& p) {
  const tactile::MicronavParams model = p.micronav.model();
  const tactile::TactileSensors sensors(ctx.model(), model, ctx.seed);
  const int probe = sensors.find("tac_probe_0");
  if (probe < 0) throw std::runtime_error("tactile_calibration needs the tactile_probe robot");
  const auto& element = sensors.elements()[probe];
  Rng noise(ctx.seed, "tactile_noise");

  MountRig rig(ctx);
  // Start with the tip 2 mm above the plate (the floor).
  place_tip_above_floor(rig, element, 0.0003, tilted_tool(0, 0));
  rig.hold(0.2);

  // The plate measures the force it takes from the tip (the digital scale of
  // [D]); its tangential push on the tip toward W (element frame) scores the
  // footnote's effect and is not a reading.
  auto tip_force = [&] {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (const auto& c : tactile::tip_contacts(ctx.model(), ctx.data, element)) f += c.force;
    return f;
  };
  auto plate_force = [&] { return -tip_force().z(); };
  const double speed = p.press_speed_mm_s / 1000.0;
  const double max_force = p.max_force_n;
  const int every = std::max(1, static_cast<int>(std::lround(p.sample_every_s / ctx.model()->opt.timestep)));
  // The sideways motion toward E (world frame: the element's y, W, is the
  // tool's y, at home the world's -y), per metre of the 2 mm press path.
  const double drag = p.tip_drag_mm_s / 1000.0;
  const Eigen::Vector3d toward_e = -Eigen::Vector3d(element_y_world(ctx, element));
  auto path = [&](double down, double speed) {
    return std::pair<Eigen::Vector3d, double>(Eigen::Vector3d(0, 0, -down) + toward_e * (down * drag / speed),
                                              std::hypot(speed, drag));
  };
  std::vector<double> force, tangential;
  std::array<std::vector<double>, 4> conductance;
  double break_force = -1, last_silent = 0;
  int step = 0;
  // Down to the plate, then the press: the tool is carried stiffly, so the
  // force rises by about 700 N per mm and the press is slow.
  const auto approach = path(0.003, p.approach_speed_mm_s / 1000.0);
  rig.move_by(approach.first, approach.second, [&] { return plate_force() > 0.01; });
  const auto pressing = path(0.002, speed);
  rig.move_by(pressing.first, pressing.second, [&] {
    if (++step % every) return false;
    const Eigen::Vector3d on_tip = tip_force();
    const double f = -on_tip.z();
    const auto r = tactile::read_element(model, element.part, sensors.calibration(),
                                         tactile::tip_contacts(ctx.model(), ctx.data, element), &noise);
    const bool reads = std::any_of(r.conductance.begin(), r.conductance.end(), [](double g) { return g > 0; });
    if (!reads) last_silent = f;
    if (reads && break_force < 0) break_force = 0.5 * (last_silent + f);
    force.push_back(f);
    tangential.push_back(on_tip.y());
    for (int q = 0; q < 4; ++q) conductance[q].push_back(r.conductance[q]);
    return f >= max_force;
  });

  harness::TrialResult r;
  const double fit_max = p.fit_max_force_n;
  std::array<tactile::LineFit, 4> fits;
  double slope_sum = 0, offset_sum = 0, residual_max = 0, bend_sum = 0;
  int fitted = 0;
  for (int q = 0; q < 4; ++q) {
    std::vector<double> x, y;
    for (std::size_t i = 0; i < force.size(); ++i)
      if (conductance[q][i] > 0 && force[i] <= fit_max) x.push_back(force[i]), y.push_back(conductance[q][i]);
    fits[q] = tactile::fit_line(x, y);
    if (fits[q].n < 5) continue;
    ++fitted;
    slope_sum += fits[q].slope;
    offset_sum += fits[q].offset;
    residual_max = std::max(residual_max, fits[q].residual);
    // How far the highest sample falls below the line's extension.
    if (!force.empty()) bend_sum += conductance[q].back() / (fits[q].slope * force.back() + fits[q].offset);
    r.details["fit_" + std::string(kQuadrantNames[q])] = {{"slope", fits[q].slope}, {"offset", fits[q].offset},
                                                          {"residual", fits[q].residual}, {"n", fits[q].n}};
  }
  if (fitted < 4 || force.empty() || force.back() < max_force * 0.95) {
    r.status = harness::TrialStatus::failed;
    r.message = "the press did not reach " + std::to_string(max_force) + " N with every quadrant reading";
    return r;
  }
  const double mean_slope = slope_sum / 4;
  r.metrics["slope"] = mean_slope;
  r.metrics["offset"] = offset_sum / 4;
  r.metrics["residual"] = residual_max;
  r.metrics["break_force_n"] = break_force;
  r.metrics["line_zero_force_n"] = -(offset_sum / 4) / mean_slope;
  r.metrics["w_slope_ratio"] = fits[Quadrant::W].slope / ((fits[Quadrant::N].slope + fits[Quadrant::S].slope + fits[Quadrant::E].slope) / 3);
  // The footnote's effect: how far W and E part, (w - e) / (w + e) of the
  // conductances, and the tangential push toward W per newton of normal
  // force that causes it, both as medians over the fitted samples.
  std::vector<double> imbalance, push;
  for (std::size_t i = 0; i < force.size(); ++i) {
    const double w = conductance[Quadrant::W][i], e_ = conductance[Quadrant::E][i];
    if (force[i] > fit_max || w + e_ <= 0) continue;
    imbalance.push_back((w - e_) / (w + e_));
    push.push_back(tangential[i] / force[i]);
  }
  r.metrics["we_imbalance"] = median_or_zero(imbalance);
  r.metrics["tangential_ratio"] = median_or_zero(push);
  r.metrics["bend_at_max_force"] = bend_sum / 4;
  r.metrics["max_force_n"] = force.back();
  // Fig. 3: conductance of every sub-sensor over force.
  nlohmann::json series = nlohmann::json::object();
  series["force_n"] = force;
  series["tangential_w_n"] = tangential;
  for (int q = 0; q < 4; ++q) series[std::string("conductance_") + kQuadrantNames[q] + "_us"] = conductance[q];
  r.details["fig3"] = series;
  r.sim_time = ctx.data->time;
  return r;
}

}  // namespace

harness::Experiment tactile_calibration_experiment() {
  harness::Experiment e;
  e.name = "tactile_calibration";
  e.description = "One MicroNav element pressed perpendicular onto a force plate at rising force; the line of conductance over force below 4 N per quadrant.";
  e.source = "[D] section II, Fig. 3";
  e.robots = {"tactile_probe"};
  harness::set_params<TactileCalibrationParams>(e);
  e.metrics = {
      {"slope", "µS/N", "conductance per newton of the least-squares line below `fit_max_force_n`, mean of the four quadrants ([D] §II, Fig. 3)"},
      {"offset", "µS", "that line's conductance at 0 N, mean of the four quadrants"},
      {"residual", "µS", "largest RMS residual of the four quadrants' lines"},
      {"break_force_n", "N", "plate force at which the element first read anything, midway from the last silent sample ([D] §II: break force, about 0.2 N)"},
      {"line_zero_force_n", "N", "force at which the mean line crosses zero conductance (-offset / slope)"},
      {"w_slope_ratio", "", "W's slope over the mean slope of N, S and E: above 1 is [D] §II's footnote, W growing faster"},
      {"we_imbalance", "", "median (w - e) / (w + e) of the conductances over the fitted samples: the footnote's effect"},
      {"tangential_ratio", "", "median tangential push on the tip toward W per newton of normal force over the fitted samples: the footnote's cause"},
      {"bend_at_max_force", "", "the last sample's conductance over the line's extension there, mean of the quadrants: below 1 where the response bends"},
      {"max_force_n", "N", "plate force at the last sample (the press stops at `max_force_n`)"},
  };
  e.prepare_workcell = harness::prepare_with_params<TactileCalibrationParams>(
      [](sim::WorkcellSpec& spec, const TactileCalibrationParams& p) { spec.noslip_iterations = p.noslip_iterations; });
  e.run_trial = harness::with_params<TactileCalibrationParams>(run_tactile_calibration);
  return e;
}

}  // namespace oac::experiments
