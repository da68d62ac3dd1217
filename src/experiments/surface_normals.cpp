// `surface_normals` ([D] §III-A, Figs. 4-5): the probe's element touches a
// table at every tilt a in {0, pi/32, ..., 6 pi/32} and roll b in {0, pi/6,
// pi/3, pi/2}, six times each; the contact vector P = (n - s, w - e)/|S| is
// recorded per touch. The first half of the repeats is the estimator's
// table (mean P per (a, b)); the second half is estimated from it: roll from
// the direction of P, tilt by interpolating |P| over the tilts of the
// nearest roll, up to the largest tilt where P still tells the tilts apart.
#include <algorithm>
#include <cmath>

#include "core/numeric.hpp"
#include "experiments/experiments.hpp"
#include "experiments/tactile_rig.hpp"
#include "harness/typed_params.hpp"
#include "sim/workcell.hpp"

namespace oac::experiments {

namespace {

struct Touch {
  int tilt_index, roll_index, repeat;
  double tilt, roll;                // as the robot actually held it (the truth, for scoring)
  Eigen::Vector2d p;
  double force;
};

double wrap_angle(double a) { return std::remainder(a, 2.0 * M_PI); }

// The parameters of a surface normals run ([D] §III-A gives the tilt and roll
// grid and the six repeats).
struct SurfaceNormalsParams {
  MicronavParamGroup micronav;
  int tilt_steps = 7;
  int roll_steps = 4;
  int repeats = 6;
  double touch_force_n = 1.5;
  double approach_speed_mm_s = 0.5;
  double press_speed_mm_s = 0.05;
  double pose_jitter_deg = 0.3;
  int samples = 20;

  template <class Visitor>
  void visit(Visitor& v) {
    micronav.visit(v);
    v("tilt_steps", tilt_steps,
      {.meaning = "tilts 0, pi/32, ...", .source = "[D]: 7, up to 6 pi/32", .min = 2.0, .max = 16.0});
    v("roll_steps", roll_steps,
      {.meaning = "rolls 0, pi/6, ...", .source = "[D]: 4, up to pi/2", .min = 1.0, .max = 12.0});
    v("repeats", repeats,
      {.meaning = "touches per (tilt, roll); the first half build the estimator", .source = "[D]: 6", .min = 2.0,
       .max = 50.0});
    v("touch_force_n", touch_force_n,
      {.unit = "N", .meaning = "the element's force at which a touch is read", .source = "estimate ([D] gives none)",
       .min = 0.3, .max = 10.0});
    v("approach_speed_mm_s", approach_speed_mm_s,
      {.unit = "mm/s", .meaning = "approach along the table's normal (from 0.5 mm) until the tip touches",
       .source = "ours", .min = 0.01, .max = 100.0});
    v("press_speed_mm_s", press_speed_mm_s,
      {.unit = "mm/s", .meaning = "press speed from the touch until the touch force", .source = "ours", .min = 0.001,
       .max = 10.0});
    v("pose_jitter_deg", pose_jitter_deg,
      {.unit = "deg", .meaning = "the robot's orientation repeatability per touch", .source = "estimate", .min = 0.0,
       .max = 10.0});
    v("samples", samples,
      {.meaning = "readings (1 kHz) averaged per touch", .source = "ours", .min = 1.0, .max = 10000.0});
  }
};

harness::TrialResult run_surface_normals(harness::TrialContext& ctx, const SurfaceNormalsParams& p) {
  const tactile::MicronavParams model = p.micronav.model();
  const tactile::TactileSensors sensors(ctx.model(), model, ctx.seed);
  const int probe = sensors.find("tac_probe_0");
  if (probe < 0) throw std::runtime_error("surface_normals needs the tactile_probe robot");
  const auto& element = sensors.elements()[probe];
  Rng noise(ctx.seed, "tactile_noise");
  Rng jitter(ctx.seed, "touch_jitter");

  const int tilts = p.tilt_steps;
  const int rolls = p.roll_steps;
  const int repeats = p.repeats;
  const double tilt_step = M_PI / 32, roll_step = M_PI / 6;  // [D] §III-A
  const double press_force = p.touch_force_n;
  const double speed = p.approach_speed_mm_s / 1000.0;
  const double pose_jitter = p.pose_jitter_deg * M_PI / 180;
  const int samples = p.samples;

  MountRig rig(ctx);
  std::vector<Touch> touches;
  int failed = 0;
  for (int rep = 0; rep < repeats; ++rep)
    for (int bi = 0; bi < rolls; ++bi)
      for (int ai = 0; ai < tilts; ++ai) {
        // The robot's pose repeats to within its accuracy, not exactly.
        const double a = ai * tilt_step + jitter.normal(0, pose_jitter);
        const double b = bi * roll_step + jitter.normal(0, pose_jitter);
        place_tip_above_floor(rig, element, 0.0005, tilted_tool(a, b));
        rig.hold(0.05);
        // Approach along the table's normal until the element reads anything
        // (it reads nothing under its break force, [D] §II), then press slowly
        // until it reads the touch force: both stops are the sensor's, not the
        // simulation's contact list.
        const bool touched = experiments::press(
            rig, Eigen::Vector3d(0, 0, -1), 0.003, speed, p.press_speed_mm_s / 1000.0,
            [&] { return sensors.read(ctx.data, &noise)[probe].element_force() > 0; },
            [&] { return sensors.read(ctx.data, &noise)[probe].element_force() >= press_force; });
        if (!touched) {
          ++failed;
          continue;
        }
        const auto reading = average_readings(rig, sensors, samples, noise)[probe];
        touches.push_back({ai, bi, rep, a, b, reading.contact_vector(), reading.element_force()});
      }

  // The estimator's table: mean P per (tilt, roll) over the first half.
  const int train = std::max(1, repeats / 2);
  std::vector<std::vector<Eigen::Vector2d>> mean(rolls, std::vector<Eigen::Vector2d>(tilts, Eigen::Vector2d::Zero()));
  std::vector<std::vector<int>> count(rolls, std::vector<int>(tilts, 0));
  // And over all repeats, with the spread, for the ambiguity and Fig. 5.
  std::vector<std::vector<std::vector<double>>> mag(rolls, std::vector<std::vector<double>>(tilts));
  for (const auto& t : touches) {
    mag[t.roll_index][t.tilt_index].push_back(t.p.norm());
    if (t.repeat >= train) continue;
    mean[t.roll_index][t.tilt_index] += t.p;
    ++count[t.roll_index][t.tilt_index];
  }
  for (int bi = 0; bi < rolls; ++bi)
    for (int ai = 0; ai < tilts; ++ai)
      if (count[bi][ai]) mean[bi][ai] /= count[bi][ai];

  // Where P stops telling the tilts apart: the first step of tilt whose rise
  // in |P| is not more than twice the touches' spread.
  auto mean_std = [](const std::vector<double>& v) {
    double m = 0, s = 0;
    for (double x : v) m += x;
    m /= std::max<std::size_t>(1, v.size());
    for (double x : v) s += (x - m) * (x - m);
    return std::pair{m, v.size() > 1 ? std::sqrt(s / (v.size() - 1)) : 0.0};
  };
  std::vector<int> last_unambiguous(rolls, tilts - 1);
  double unambiguous = tilts - 1;
  nlohmann::json fig5 = nlohmann::json::array();
  for (int bi = 0; bi < rolls; ++bi) {
    nlohmann::json curve = {{"roll_rad", bi * roll_step}, {"tilt_rad", nlohmann::json::array()},
                            {"p1_mean", nlohmann::json::array()}, {"p2_mean", nlohmann::json::array()},
                            {"p_norm_mean", nlohmann::json::array()}, {"p_norm_std", nlohmann::json::array()}};
    for (int ai = 0; ai < tilts; ++ai) {
      Eigen::Vector2d all = Eigen::Vector2d::Zero();
      int n = 0;
      for (const auto& t : touches)
        if (t.roll_index == bi && t.tilt_index == ai) all += t.p, ++n;
      if (n) all /= n;
      const auto [m, s] = mean_std(mag[bi][ai]);
      curve["tilt_rad"].push_back(ai * tilt_step);
      curve["p1_mean"].push_back(all.x());
      curve["p2_mean"].push_back(all.y());
      curve["p_norm_mean"].push_back(m);
      curve["p_norm_std"].push_back(s);
    }
    fig5.push_back(curve);
    for (int ai = 0; ai + 1 < tilts; ++ai) {
      const auto [m0, s0] = mean_std(mag[bi][ai]);
      const auto [m1, s1] = mean_std(mag[bi][ai + 1]);
      if (m1 - m0 <= 2.0 * std::max(s0, s1)) {
        last_unambiguous[bi] = ai;
        break;
      }
    }
    unambiguous = std::min<double>(unambiguous, last_unambiguous[bi]);
  }

  // Estimate the held-out touches.
  std::vector<double> tilt_errors, roll_errors;
  for (const auto& t : touches) {
    if (t.repeat < train) continue;
    const double roll_hat = std::atan2(t.p.y(), t.p.x());
    // The nearest roll of the table by angle.
    int bi = 0;
    double best = 1e9;
    for (int k = 0; k < rolls; ++k)
      if (const double d = std::abs(wrap_angle(roll_hat - k * roll_step)); d < best) best = d, bi = k;
    const double r = t.p.norm();
    const int top = last_unambiguous[bi];
    double tilt_hat = 0;
    if (r <= mean[bi][0].norm()) {
      tilt_hat = 0;
    } else if (r >= mean[bi][top].norm()) {
      tilt_hat = top * tilt_step;
    } else {
      for (int ai = 0; ai < top; ++ai) {
        const double r0 = mean[bi][ai].norm(), r1 = mean[bi][ai + 1].norm();
        if (r >= r0 && r <= r1) {
          tilt_hat = (ai + (r1 > r0 ? (r - r0) / (r1 - r0) : 0.0)) * tilt_step;
          break;
        }
      }
    }
    // A tilt jittered below zero is the same surface at the opposite roll.
    if (t.tilt_index <= last_unambiguous[t.roll_index])
      tilt_errors.push_back(std::abs(tilt_hat - std::abs(t.tilt)) * 180 / M_PI);
    // Roll has no meaning without tilt.
    if (t.tilt_index >= 1 && t.tilt_index <= last_unambiguous[t.roll_index])
      roll_errors.push_back(std::abs(wrap_angle(roll_hat - t.roll)) * 180 / M_PI);
  }

  harness::TrialResult res;
  res.metrics["tilt_error_deg"] = median(tilt_errors);
  res.metrics["roll_error_deg"] = median(roll_errors);
  res.metrics["tilt_unambiguous_rad"] = unambiguous * tilt_step;
  res.metrics["touches"] = static_cast<double>(touches.size());
  res.metrics["failed_touches"] = failed;
  res.details["fig5"] = fig5;
  res.details["last_unambiguous_tilt_rad_per_roll"] = nlohmann::json::array();
  for (int bi = 0; bi < rolls; ++bi) res.details["last_unambiguous_tilt_rad_per_roll"].push_back(last_unambiguous[bi] * tilt_step);
  res.sim_time = ctx.data->time;
  return res;
}

}  // namespace

harness::Experiment surface_normals_experiment() {
  harness::Experiment e;
  e.name = "surface_normals";
  e.description = "The probe's element touches a table at every tilt and roll of [D] §III-A, six times each; P against tilt per roll, and tilt and roll estimated from P.";
  e.source = "[D] section III-A, Figs. 4-5";
  e.robots = {"tactile_probe"};
  harness::set_params<SurfaceNormalsParams>(e);
  e.metrics = {
      {"tilt_error_deg", "deg", "median |estimated - held tilt| of the held-out touches, up to the unambiguous tilt ([D] §III-A, Fig. 5)"},
      {"roll_error_deg", "deg", "median |estimated - held roll| of the held-out touches with a tilt (without one roll means nothing)"},
      {"tilt_unambiguous_rad", "rad", "largest tilt whose next step still raises |P| by more than twice the touches' spread, the smallest over the rolls ([D] Fig. 5)"},
      {"touches", "", "touches that reached the touch force and were recorded"},
      {"failed_touches", "", "touches whose approach never reached the touch force"},
  };
  e.run_trial = harness::with_params<SurfaceNormalsParams>(run_surface_normals);
  return e;
}

}  // namespace oac::experiments
