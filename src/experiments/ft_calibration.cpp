// `ft_calibration` (thesis section 6.2): the empty gripper is held in three
// orientations, the F/T sensor is read many times in each, and the dead load's
// weight (eq. 6.9) and centre of mass (eq. 6.10, least squares) are estimated.
// Scored against the model's true subtree mass and centre of mass.
#include <cmath>

#include "experiments/experiments.hpp"
#include "skills/session.hpp"
#include "harness/typed_params.hpp"

namespace oac::experiments {

namespace {

using robot::deg;

// The parameters of an F/T calibration run (thesis §6.2 gives the
// orientations, not these values).
struct FtCalibrationParams {
  int samples_per_orientation = 200;
  double settle_s = 0.5;
  double orientation_jitter_deg = 5.0;
  robot::FtNoise noise;  // its defaults are the declared ones (docs/models.md)
  double speed_fraction = 0.5;

  template <class Visitor>
  void visit(Visitor& v) {
    v("samples_per_orientation", samples_per_orientation,
      {.meaning = "F/T samples (1 kHz) averaged per orientation", .source = "ours", .min = 1.0, .max = 100000.0});
    v("settle_s", settle_s,
      {.unit = "s", .meaning = "wait after each move before sampling", .source = "ours", .min = 0.0, .max = 10.0});
    v("orientation_jitter_deg", orientation_jitter_deg,
      {.unit = "deg", .meaning = "random offset of the wrist joints per trial", .source = "ours", .min = 0.0,
       .max = 30.0});
    v("force_noise_std_n", noise.force_std,
      {.unit = "N", .meaning = "sensor force noise per sample", .source = "estimate", .min = 0.0, .max = 10.0});
    v("torque_noise_std_nm", noise.torque_std,
      {.unit = "N m", .meaning = "sensor torque noise per sample", .source = "estimate", .min = 0.0, .max = 1.0});
    v("speed_fraction", speed_fraction,
      {.meaning = "fraction of the nominal joint speeds for the moves", .source = "ours", .min = 0.01, .max = 1.0});
  }
};

// A fourth orientation, not used for fitting, checks the calibrated model.
constexpr robot::Joints kCheck = {deg(20), deg(-10), deg(100), deg(30), deg(50), deg(-60)};

harness::TrialResult run_ft_calibration(harness::TrialContext& ctx, const FtCalibrationParams& p) {
  const int samples = p.samples_per_orientation;
  const double settle = p.settle_s;
  const double jitter = deg(p.orientation_jitter_deg);
  const robot::FtNoise& noise_model = p.noise;
  Rng noise(ctx.seed, "ft_noise");
  Rng jitter_rng(ctx.seed, "orientation_jitter");

  skills::RobotSession robot(ctx.stepper, robot::kHome);
  std::vector<robot::FtReading> readings;
  for (const auto& nominal : skills::kFtCalibrationOrientations) {
    robot::Joints q = nominal;
    for (int i = 3; i < 6; ++i) q[i] += jitter_rng.uniform(-jitter, jitter);
    robot.move({q}, {p.speed_fraction, 20.0});
    robot.hold(settle);
    readings.push_back(skills::average_ft_reading(robot, samples, noise, noise_model));
  }
  const robot::DeadLoad estimate = robot::calibrate_dead_load(readings);
  const robot::DeadLoad truth = robot::true_dead_load(ctx.model(), ctx.data, robot.ids());

  // The calibrated gravity model at an orientation it was not fitted on: what
  // is left is what the collision detector of thesis eq. 6.3 would see at rest.
  robot.move({kCheck}, {p.speed_fraction, 20.0});
  robot.hold(settle);
  const auto measured = skills::average_ft_reading(robot, samples, noise, noise_model);
  const auto predicted = robot::predict_gravity(estimate, robot::sensor_rotation(ctx.data, robot.ids()));

  harness::TrialResult r;
  r.metrics["weight_n"] = estimate.weight;
  r.metrics["weight_true_n"] = truth.weight;
  r.metrics["weight_error_n"] = std::abs(estimate.weight - truth.weight);
  r.metrics["com_error_mm"] = (estimate.com - truth.com).norm() * 1000.0;
  r.metrics["residual_force_n"] = (measured.force - predicted.force).norm();
  r.metrics["residual_torque_nm"] = (measured.torque - predicted.torque).norm();
  r.details["com_estimate_m"] = {estimate.com.x(), estimate.com.y(), estimate.com.z()};
  r.details["com_true_m"] = {truth.com.x(), truth.com.y(), truth.com.z()};
  r.events = robot.events();
  return r;
}

}  // namespace

harness::Experiment ft_calibration_experiment() {
  harness::Experiment e;
  e.name = "ft_calibration";
  e.description = "Dead-load weight and centre of mass of the gripper from the wrist F/T sensor in three orientations.";
  e.source = "thesis [F] section 6.2, eqs. 6.7-6.10, Fig. 6.2";
  harness::set_params<FtCalibrationParams>(e);
  e.metrics = {
      {"weight_n", "N", "weight of the dead load (gripper below the sensor) estimated from the three orientations (thesis eq. 6.9)"},
      {"weight_true_n", "N", "the model's true weight below the F/T sensor (truth, scoring only)"},
      {"weight_error_n", "N", "|weight_n - weight_true_n|"},
      {"com_error_mm", "mm", "distance of the least-squares centre of mass (thesis eq. 6.10) from the model's true one"},
      {"residual_force_n", "N", "|measured - predicted gravity force| at a fourth orientation not used in the fit: what the collision detector of thesis eq. 6.3 sees at rest"},
      {"residual_torque_nm", "N m", "|measured - predicted gravity torque| at that orientation"},
  };
  e.run_trial = harness::with_params<FtCalibrationParams>(run_ft_calibration);
  return e;
}

}  // namespace oac::experiments
