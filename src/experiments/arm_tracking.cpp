// `arm_tracking`: the RX60 follows a commanded joint trajectory through random
// waypoints at nominal speed with a payload; the TCP error against the
// commanded trajectory is measured (the real arm: +-0.02 mm repeatability;
// issue 2 asks for 1 mm at nominal speed with 1 kg).
#include <cmath>
#include <stdexcept>

#include "experiments/experiments.hpp"
#include "skills/session.hpp"
#include "harness/typed_params.hpp"

namespace oac::experiments {

namespace {

using robot::deg;

// The parameters of an arm tracking run; the trajectory limits are the robot
// library's own, bound by name (its defaults are the declared ones).
struct ArmTrackingParams {
  double payload_kg = 1.0;
  int waypoints = 6;
  robot::TrajectoryLimits limits;  // speed_fraction, max_acceleration

  template <class Visitor>
  void visit(Visitor& v) {
    v("payload_kg", payload_kg,
      {.unit = "kg", .meaning = "mass held rigidly at the TCP", .source = "ours", .min = 0.0, .max = 10.0});
    v("waypoints", waypoints,
      {.meaning = "random waypoints per trajectory", .source = "ours", .min = 1.0, .max = 100.0});
    v("speed_fraction", limits.speed_fraction,
      {.meaning = "fraction of the nominal joint speeds", .source = "ours", .min = 0.01, .max = 1.0});
    v("max_acceleration", limits.max_acceleration,
      {.unit = "rad/s^2", .meaning = "acceleration limit of every joint", .source = "estimate", .min = 0.1,
       .max = 200.0});
  }
};

// Waypoints stay in front of the robot and above the floor.
constexpr robot::Joints kWaypointMin = {deg(-80), deg(-45), deg(60), deg(-90), deg(30), deg(-120)};
constexpr robot::Joints kWaypointMax = {deg(80), deg(15), deg(125), deg(90), deg(110), deg(120)};

// True when the robot touches anything (itself, the floor, the cell) at q.
bool robot_in_contact(const mjModel* m, mjData* scratch, const robot::Rx60Ids& ids, const robot::Joints& q) {
  for (int i = 0; i < 6; ++i) scratch->qpos[ids.qpos[i]] = q[i];
  mj_forward(m, scratch);
  const int base = m->body_rootid[ids.ft_body];
  for (int c = 0; c < scratch->ncon; ++c) {
    const mjContact& con = scratch->contact[c];
    if (con.exclude) continue;  // in a gap: found, but pushes nothing
    if (m->body_rootid[m->geom_bodyid[con.geom[0]]] == base || m->body_rootid[m->geom_bodyid[con.geom[1]]] == base)
      return true;
  }
  return false;
}

// A segment is taken when 50 configurations along it are free of contact.
bool segment_free(const mjModel* m, mjData* scratch, const robot::Rx60Ids& ids, const robot::Joints& a,
                  const robot::Joints& b) {
  for (int k = 0; k <= 50; ++k) {
    robot::Joints q;
    for (int i = 0; i < 6; ++i) q[i] = a[i] + (b[i] - a[i]) * k / 50.0;
    if (robot_in_contact(m, scratch, ids, q)) return false;
  }
  return true;
}

harness::TrialResult run_arm_tracking(harness::TrialContext& ctx, const ArmTrackingParams& p) {
  const int n_waypoints = p.waypoints;
  Rng rng(ctx.seed, "waypoints");
  const mjModel* m = ctx.model();
  const auto ids = robot::find_rx60(m);
  sim::DataPtr scratch = sim::make_data(m);
  std::vector<robot::Joints> waypoints;
  robot::Joints previous = robot::kHome;
  for (int attempts = 0; static_cast<int>(waypoints.size()) < n_waypoints; ++attempts) {
    if (attempts > 10000) throw std::runtime_error("no collision-free random waypoint found");
    robot::Joints q;
    for (int i = 0; i < 6; ++i) q[i] = rng.uniform(kWaypointMin[i], kWaypointMax[i]);
    const robot::Joints next_home = robot::kHome;
    const bool last = static_cast<int>(waypoints.size()) == n_waypoints - 1;
    if (!segment_free(m, scratch.get(), ids, previous, q)) continue;
    if (last && !segment_free(m, scratch.get(), ids, q, next_home)) continue;
    waypoints.push_back(q);
    previous = q;
  }
  waypoints.push_back(robot::kHome);

  skills::RobotSession robot(ctx.stepper, robot::kHome);
  robot.hold(0.2);
  robot.start_move(waypoints, p.limits);

  // The commanded TCP comes from the same kinematic model in a scratch state.
  sim::DataPtr reference_state = sim::make_data(m);
  double max_err = 0, sum_sq = 0, peak_speed_fraction = 0;
  long samples = 0;
  while (robot.moving()) {
    // After mj_step, positions such as site_xpos belong to the state at the
    // start of the step; compare them with the reference of that instant.
    const auto ref = robot.reference();
    robot.step();
    for (int i = 0; i < 6; ++i) {
      reference_state->qpos[ids.qpos[i]] = ref.q[i];
      peak_speed_fraction = std::max(peak_speed_fraction, std::abs(ref.qd[i]) / robot::kNominalSpeed[i]);
    }
    mj_kinematics(m, reference_state.get());
    const double* want = reference_state->site_xpos + 3 * ids.tcp_site;
    const double* have = ctx.data->site_xpos + 3 * ids.tcp_site;
    const double err = std::sqrt((want[0] - have[0]) * (want[0] - have[0]) + (want[1] - have[1]) * (want[1] - have[1]) +
                                 (want[2] - have[2]) * (want[2] - have[2]));
    max_err = std::max(max_err, err);
    sum_sq += err * err;
    ++samples;
  }
  robot.hold(0.2);

  harness::TrialResult r;
  r.metrics["max_tcp_error_mm"] = max_err * 1000.0;
  r.metrics["rms_tcp_error_mm"] = std::sqrt(sum_sq / std::max<long>(samples, 1)) * 1000.0;
  r.metrics["peak_speed_fraction"] = peak_speed_fraction;
  r.metrics["trajectory_s"] = robot.trajectory().end() - robot.trajectory().start();
  r.metrics["ft_overloads"] = static_cast<double>(robot.events().size());
  r.events = robot.events();
  return r;
}

}  // namespace

harness::Experiment arm_tracking_experiment() {
  harness::Experiment e;
  e.name = "arm_tracking";
  e.description = "TCP tracking error of the RX60 on random joint trajectories at nominal speed with a payload.";
  e.source = "Staubli RX60 data (repeatability +-0.02 mm, nominal joint speeds)";
  harness::set_params<ArmTrackingParams>(e);
  e.metrics = {
      {"max_tcp_error_mm", "mm", "largest distance of the TCP from the commanded trajectory's TCP over the motion (the real RX60 repeats to 0.02 mm)"},
      {"rms_tcp_error_mm", "mm", "root mean square of that distance over the physics steps of the motion"},
      {"peak_speed_fraction", "", "largest commanded joint speed as a share of that joint's nominal speed (Stäubli RX60 data)"},
      {"trajectory_s", "s", "duration of the commanded trajectory through the random waypoints and back home"},
      {"ft_overloads", "", "F/T sensor overload events (an axis beyond the FTACL 50-80 limits, thesis Table 6.1) during the run"},
  };
  e.prepare_workcell = harness::prepare_with_params<ArmTrackingParams>(
      [](sim::WorkcellSpec& spec, const ArmTrackingParams& p) { spec.tool_payload_kg = p.payload_kg; });
  e.run_trial = harness::with_params<ArmTrackingParams>(run_arm_tracking);
  return e;
}

}  // namespace oac::experiments
