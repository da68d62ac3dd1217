#include "experiments/grasp_params.hpp"

#include <cmath>
#include <map>

#include "render/calibration.hpp"
#include "experiments/strategy_scoring.hpp"
#include "scoring/object_truth.hpp"
#include "vision/draw.hpp"

namespace oac::experiments {

std::vector<harness::MetricDecl> exploration_metric_names() {
  return {
      {"attempts", "", "grasp attempts executed in physics, at most the `attempts` parameter (thesis Tables 7.4-7.21: number of grasping attempts)"},
      {"attempted", "", "1 when the trial made at least one grasp attempt, else 0: its mean is the share of trials that attempted"},
      {"successful", "", "attempts still holding at home: fingers not closed (EGA2: not fully open) after the lift (thesis §5.2: successful)"},
      {"unstable", "", "attempts that held after closing but lost the object on the way home (thesis §5.2: unstable)"},
      {"collisions", "", "attempts stopped by the F/T collision detector on home -> approach -> grasp (thesis §5.2, ch. 6: collision detected)"},
      {"unsuccessful", "", "attempts whose fingers closed (EGA2: opened) fully on nothing (thesis §5.2: unsuccessful)"},
      {"unreachable", "", "hypotheses processed without an IK solution for the approach and grasp poses (thesis Table 7.1: unreachable GHs)"},
      {"in_collision", "", "hypotheses processed for which every IK pair's approach, grasp or tool line collides in the planner's world (thesis Table 7.1: GHs in collision)"},
      {"no_path", "", "hypotheses processed for which RRT-Connect found no path home -> approach (thesis Table 7.1: no path found)"},
      {"invalid_grasps", "", "proposed grasps that cannot be tried at all (a number not finite, a rotation not orthonormal, an opening outside the PG70's range, a TCP outside the workspace), summed over the cycles (docs/strategies.md)"},
      {"cycles", "", "exploration cycles: perceive, generate, rank, try (thesis §3.3; Tables 7.4-7.16: number of exploration cycles)"},
      {"hypotheses_generated", "", "grasp hypotheses generated, summed over the cycles (thesis Table 7.1: number of GHs)"},
      {"hypotheses_processed", "", "hypotheses checked for reachability, collision and path, summed over the cycles (thesis Table 7.1: processed GHs)"},
      {"accepted", "", "hypotheses found executable, summed over the cycles (thesis Table 7.1: accepted GHs)"},
      {"detector_force_margin_n", "N", "L_force minus the largest |F_d| the armed detector saw on an attempt without a collision, the smallest over those attempts (thesis eq. 6.3); none when every attempt collided"},
      {"detector_torque_margin_nm", "N m", "L_torque minus the largest |T_d| on an attempt without a collision, the smallest over those attempts (thesis eq. 6.3)"},
      {"objects_in_storage_truth", "", "objects lying in the storage box at the end (truth, scoring only)"},
      {"objects_lifted_truth", "", "objects whose centre of mass ends more than 3 cm above where it was before the first attempt (truth, scoring only)"},
      {"early_failure_R_fe", "", "attempts with [A] §5's reinforcement R_fe: an early failure, a contact before the target pose (here every collision)"},
      {"early_failure_R_fl", "", "attempts with R_fl ([A] §5): a closing grasp whose gripper closed completely"},
      {"early_failure_R_ft", "", "attempts with R_ft ([A] §5): a pinch grasp that stopped wider than Delta_min (`pinch_delta_min`)"},
      {"early_failure_R_fh", "", "attempts with R_fh ([A] §5): an opening grasp (EGA2) whose gripper opened fully"},
      {"early_failure_R_fc", "", "attempts with R_fc ([A] §5): a grasp that expects side contact with no reading on the side tactile arrays (robots with them only)"},
  };
}

sim::StereoCameraSpec grasping_camera_rig() {
  sim::StereoCameraSpec rig;
  rig.lens = "43deg";
  rig.position = {1.05, -0.30, 0.45};
  rig.look_at = {0.45, 0.0, -0.22};
  return rig;
}

namespace {

// The metrics that count executed attempts or follow from them: an
// expectation on one of them fails for the same reason as `attempts`.
const std::vector<std::string> kAttemptMetrics = {"attempts", "successful", "unstable", "collisions", "unsuccessful",
                                                  "accepted", "success_rate", "objects_in_storage_truth",
                                                  "objects_lifted_truth", "object_lifted_truth"};

double metric_of(const nlohmann::json& trial, const char* name) {
  if (!trial.contains("metrics") || !trial["metrics"].contains(name)) return 0.0;
  const auto& v = trial["metrics"][name];
  return v.is_number() ? v.get<double>() : 0.0;
}

std::string count_of(int n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// "the trial made no grasp attempt", "all 3 trials ...", "2 of 3 trials ...".
std::string trials_that(int matching, int ok, const std::string& what) {
  if (matching == ok) return (ok == 1 ? "the trial " : "all " + std::to_string(ok) + " trials ") + what;
  return std::to_string(matching) + " of " + std::to_string(ok) + " trials " + what;
}

// Why cycles ended with nothing to execute, from their counts.
std::string rejection_cause(const skills::CycleCounts& c, int cycles) {
  if (cycles == 0) return "no exploration cycle ran";
  if (c.generated == 0)
    return "the strategy generated no grasp hypothesis (" + count_of(cycles, "cycle", "cycles") + ")";
  std::vector<std::string> parts;
  if (c.unreachable) parts.push_back(std::to_string(c.unreachable) + " unreachable");
  if (c.in_collision) parts.push_back(std::to_string(c.in_collision) + " in collision");
  if (c.no_path) parts.push_back(std::to_string(c.no_path) + " without a collision-free path");
  if (c.invalid) parts.push_back(std::to_string(c.invalid) + " invalid (not a grasp the robot can try)");
  if (parts.empty()) return count_of(c.generated, "hypothesis", "hypotheses") + " generated, none accepted";
  std::string list;
  for (std::size_t i = 0; i < parts.size(); ++i) list += (i ? ", " : "") + parts[i];
  const std::string checked = c.processed == c.generated
                                  ? "all " + count_of(c.generated, "hypothesis", "hypotheses")
                                  : std::to_string(c.processed) + " of " + count_of(c.generated, "hypothesis", "hypotheses") +
                                        " checked";
  return checked + " rejected (" + list + ")";
}

}  // namespace

harness::RunDiagnosis diagnose_exploration_run(const std::vector<nlohmann::json>& trials) {
  harness::RunDiagnosis d;
  d.totals = {{"attempts", 0.0}, {"successful", 0.0}};
  int ok = 0, idle = 0, cycles = 0;
  skills::CycleCounts idle_counts;  // summed over the trials without an attempt
  for (const auto& t : trials) {
    if (t.value("status", "") != "ok") continue;
    ++ok;
    d.totals["attempts"] += metric_of(t, "attempts");
    d.totals["successful"] += metric_of(t, "successful");
    if (metric_of(t, "attempts") > 0) continue;
    ++idle;
    if (!t.contains("details") || !t["details"].contains("cycles")) continue;
    for (const auto& c : t["details"]["cycles"]) {
      ++cycles;
      idle_counts.generated += c.value("generated", 0);
      idle_counts.processed += c.value("processed", 0);
      idle_counts.unreachable += c.value("unreachable", 0);
      idle_counts.in_collision += c.value("in_collision", 0);
      idle_counts.no_path += c.value("no_path", 0);
      idle_counts.invalid += c.value("invalid", 0);
    }
  }
  if (idle > 0)
    d.warnings.push_back({trials_that(idle, ok, "made no grasp attempt") + ": " + rejection_cause(idle_counts, cycles),
                          kAttemptMetrics});
  return d;
}

harness::RunDiagnosis diagnose_scripted_run(const std::vector<nlohmann::json>& trials) {
  harness::RunDiagnosis d;
  d.totals = {{"attempts", 0.0}, {"successful", 0.0}};
  int ok = 0, idle = 0;
  std::map<std::string, int> plan_failures;  // plan status -> trials
  for (const auto& t : trials) {
    if (t.value("status", "") != "ok") continue;
    ++ok;
    d.totals["successful"] += metric_of(t, "successful");
    const std::string status = t.contains("details") ? t["details"].value("plan_status", "") : "";
    if (status == "ok") {
      d.totals["attempts"] += 1;
      continue;
    }
    ++idle;
    ++plan_failures[status];
  }
  if (idle > 0) {
    std::string list;
    for (const auto& [status, n] : plan_failures)
      list += (list.empty() ? "" : ", ") + std::string(status == "in_collision" ? "in collision" : status == "no_path"
                                                                                     ? "without a collision-free path"
                                                                                     : status) +
              " in " + count_of(n, "trial", "trials");
    d.warnings.push_back({trials_that(idle, ok, "did not execute the scripted grasp") + ": its plan failed (" + list + ")",
                          kAttemptMetrics});
  }
  return d;
}

robot::CollisionWorld cell_collision_world(const harness::TrialContext& ctx, const GraspingSetup& setup) {
  robot::CollisionOptions options;
  options.floor_lowering = setup.floor_lowering;
  return robot::CollisionWorld(ctx.model(), options);
}

void prepare_grasping(harness::TrialContext& ctx, skills::RobotSession& robot, const GraspingSetup& setup,
                      skills::FtCollisionDetector& detector, Rng& sensor_noise) {
  skills::settle_scene(ctx, robot);
  detector.dead_load = skills::calibrate_ft(robot, setup.ft_calibration_samples, sensor_noise);
}

harness::TrialResult explore_trial(harness::TrialContext& ctx, const ExplorationParams& exploring,
                                   strategies::Strategy& strategy) {
  skills::RobotSession robot(ctx.stepper, robot::kHome);
  Rng sensor_noise(ctx.seed, "ft_noise");
  skills::ExplorationSettings settings = exploring.exploration;
  prepare_grasping(ctx, robot, exploring.setup, settings.attempt.detector, sensor_noise);
  ScoringBeside scoring(strategy);
  const robot::CollisionWorld cell = cell_collision_world(ctx, exploring.setup);
  const auto before = scoring::object_heights(ctx.workcell, ctx.data);
  const auto result = skills::explore(ctx, robot, strategy, settings, cell, sensor_noise, scoring.scorer());
  harness::TrialResult r = exploration_trial_result(ctx, robot, result, before);
  scoring.score(result, r);
  return r;
}

harness::TrialResult exploration_trial_result(harness::TrialContext& ctx, const skills::RobotSession& robot,
                                              const skills::ExplorationResult& result, const std::vector<double>& heights_before,
                                              const std::vector<std::string>& cycle_images) {
  harness::TrialResult r;
  r.metrics = result.metrics();
  r.metrics["objects_in_storage_truth"] = scoring::objects_in_storage(ctx.workcell, ctx.data);
  r.metrics["objects_lifted_truth"] = static_cast<double>(scoring::lifted_objects(ctx.workcell, heights_before, ctx.data).size());
  // [A] §5's reinforcements per class, over the executed attempts.
  for (const char* reinforcement : {"R_fe", "R_fl", "R_ft", "R_fh", "R_fc"})
    r.metrics[std::string("early_failure_") + reinforcement] = static_cast<double>(
        std::count_if(result.attempts.begin(), result.attempts.end(),
                      [&](const skills::AttemptResult& a) { return a.early_failure == reinforcement; }));
  for (const auto& [name, value] : result.report.metrics) r.metrics[name] = value;
  r.details = result.to_json();
  if (!result.report.details.empty()) r.details["strategy_details"] = result.report.details;
  r.events = robot.events();
  r.images = cycle_images;
  r.images.insert(r.images.end(), result.images.begin(), result.images.end());
  // A strategy that misbehaved ends the trial: its attempts so far stay in
  // the record, its metrics do not count in the summary.
  if (!result.strategy_error.empty()) {
    r.status = harness::TrialStatus::strategy_error;
    r.message = result.strategy_error;
  }
  const auto after = skills::save_trial_images(ctx, "after");
  r.images.insert(r.images.end(), after.begin(), after.end());
  return r;
}

}  // namespace oac::experiments
