// `ft_haptics` (deliverable §2: "weight measurements as well as information
// about openness and closedness of objects can be detected haptically" with
// the wrist F/T sensor of the SDU cell):
//   (a) weight: the dead load is calibrated (thesis §6.2), each object is
//       grasped from above, lifted by the unapproach, held still, and its
//       weight is F_d = F_m - F_g (thesis eqs. 6.1-6.2) along gravity;
//   (b) open or closed: the closed gripper is lowered onto the container with
//       the F/T collision detector armed (thesis §6.3), once on the rim and
//       once on the centre of the top; a closed top stops the fingers at the
//       rim's height, an open one lets them go deeper.
// The F/T sensor is the only measurement; the objects' masses, types and
// heights only score (and, in `top_reference: oracle`, give the top height).
#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "experiments/experiments.hpp"
#include "experiments/exploration.hpp"
#include "experiments/grasp_attempt.hpp"
#include "experiments/grasp_params.hpp"
#include "robot/planner.hpp"
#include "sim/workcell.hpp"

namespace oac::experiments {

namespace {

using harness::ParamKind;

// The PG70's TCP stands this far above the finger ends (grippers/pg70.xml).
constexpr double kTcpAboveFingerEnds = 0.018;

std::vector<std::string> split_names(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ','))
    if (const auto b = name.find_first_not_of(' '); b != std::string::npos)
      out.push_back(name.substr(b, name.find_last_not_of(' ') - b + 1));
  return out;
}

int object_index(const sim::Workcell& wc, const std::string& name) {
  for (std::size_t i = 0; i < wc.objects.size(); ++i)
    if (wc.objects[i].name == name) return static_cast<int>(i);
  throw std::runtime_error("ft_haptics: no object named '" + name + "' in the scene");
}

double size_or(const sim::ObjectInstance& o, const char* name, double fallback) {
  const auto it = o.size.find(name);
  return it == o.size.end() ? fallback : it->second;
}

// Scoring only: which object types are open at the top.
bool truly_open(const std::string& type) {
  static const std::set<std::string> open = {"tin", "cup", "mug", "glass", "bowl", "large_bowl", "vase", "pan", "elastic_cup"};
  return open.count(type) > 0;
}

Eigen::Vector3d object_position(const harness::TrialContext& ctx, int i) {
  const int b = ctx.workcell.object_body[i];
  return {ctx.data->xpos[3 * b], ctx.data->xpos[3 * b + 1], ctx.data->xpos[3 * b + 2]};
}

double object_yaw(const harness::TrialContext& ctx, int i) {
  const mjtNum* R = ctx.data->xmat + 9 * ctx.workcell.object_body[i];
  return std::atan2(R[3], R[0]);
}

// The TCP pose with the fingers down, the closing axis along `yaw`.
Eigen::Isometry3d fingers_down(const Eigen::Vector3d& at, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())).toRotationMatrix();
  T.translation() = at;
  return T;
}

// The weight the F/T sensor reads beyond the dead load's, along gravity (N).
double weight_along_gravity(const robot::FtReading& measured, const robot::DeadLoad& dead_load, const Eigen::Matrix3d& sensor) {
  const robot::FtReading gravity = robot::predict_gravity(dead_load, sensor);
  const Eigen::Vector3d down_in_sensor = sensor.transpose() * Eigen::Vector3d(0, 0, -1);
  return (measured.force - gravity.force).dot(down_in_sensor);
}

struct Weighing {
  std::string object;
  double true_g = 0, estimate_g = 0;
  std::string status;               // ok | not_held | <plan status> | collision
};

struct Probe {
  std::string object, type;
  bool truly_open = false;
  double rim_tip_z = std::nan(""), centre_tip_z = std::nan("");  // m: the finger ends where the detector fired
  double reference_z = std::nan("");                              // m: the top the centre is compared with
  double depth_mm = std::nan("");
  bool decided_open = false;
  double centre_force_n = 0;
  std::string rim_status = "none", centre_status;  // touched | reached_end | no_ik | no_line_<step>
};

}  // namespace

namespace {

harness::TrialResult run_ft_haptics(harness::TrialContext& ctx) {
  const auto& p = ctx.params;
  const mjModel* m = ctx.model();
  mjData* d = ctx.data;
  const double g = -m->opt.gravity[2];
  RobotSession robot(ctx.stepper, robot::kHome);
  Rng sensor_noise(ctx.seed, "ft_noise");
  AttemptSettings settings = attempt_settings(p);
  settings.detector = prepare_grasping(ctx, robot, p, sensor_noise);
  const robot::DeadLoad dead_load = settings.detector.dead_load;
  const robot::CollisionWorld cell = cell_collision_world(ctx, p);
  const int samples = p.integer("ft_samples");

  auto wait_fingers = [&](double seconds) {
    const double t_end = d->time + seconds;
    while (d->time < t_end) {
      robot.step();
      if (std::abs(robot.gripper().setpoint - robot.gripper().target_jaw) < 1e-9 &&
          std::abs(d->qvel[robot.ids().finger_pos_dof]) < 1e-3 && std::abs(d->qvel[robot.ids().finger_neg_dof]) < 1e-3)
        break;
    }
    robot.hold(0.1);
  };

  // (a) Weight from the wrist sensor.
  std::vector<Weighing> weighings;
  for (const auto& name : split_names(p.str("weigh_objects"))) {
    const int i = object_index(ctx.workcell, name);
    Weighing w;
    w.object = name;
    w.true_g = m->body_mass[ctx.workcell.object_body[i]] * 1000.0;
    grasp::GraspHypothesis h;
    // A top grasp across the object's width (its y), given like a scripted
    // grasp: the object's position and yaw are the robot's knowledge.
    const double yaw = object_yaw(ctx, i) + M_PI / 2;
    h.tcp = fingers_down(object_position(ctx, i) + Eigen::Vector3d(0, 0, p.num("grasp_tcp_height_m")), yaw);
    h.type = grasp::GraspType::closing;
    h.initial_opening = robot::PG70::max_opening;
    h.label = "weigh";
    GraspPlan plan;
    // The planner's object knowledge as in scripted_grasp (the grasped object left out).
    const auto world = scene_knowledge_from(p.str("scene_knowledge")) == SceneKnowledge::oracle
                           ? cell.with_oracle_objects(d, {ctx.workcell.object_body[i]})
                           : cell.without_objects();
    const auto status = plan_grasp(h, world, robot::kHome, settings, stream_seed(ctx.seed, 10 + i), plan);
    if (status != GraspPlanStatus::ok) {
      w.status = to_string(status);
      weighings.push_back(w);
      continue;
    }
    robot.gripper().force_limit = settings.grip_force;
    robot.gripper().command(robot::PG70::max_jaw);
    wait_fingers(settings.finger_settle_s);
    const std::vector<robot::Joints> to_approach(plan.home_to_approach.begin() + 1, plan.home_to_approach.end());
    const std::vector<robot::Joints> to_grasp(plan.approach_to_grasp.begin() + 1, plan.approach_to_grasp.end());
    robot.reset_detector_trace();
    robot.arm_detector(settings.detector, &sensor_noise);
    bool free = robot.guarded_move(to_approach, settings.free_motion) &&
                robot.guarded_move_along(to_grasp, settings.tool_motion, settings.tool_line_speed);
    robot.disarm_detector();
    if (!free) {
      w.status = "collision";
      robot.hold(0.2);
      robot.move({plan.approach}, settings.tool_motion);
      robot.move(std::vector<robot::Joints>(plan.home_to_approach.rbegin(), plan.home_to_approach.rend()), settings.free_motion);
      weighings.push_back(w);
      continue;
    }
    robot.gripper().command(0.0);
    wait_fingers(settings.finger_settle_s);
    // Lift: the unapproach back to the approach pose, then still.
    const std::vector<robot::Joints> up(plan.approach_to_grasp.rbegin(), plan.approach_to_grasp.rend());
    robot.move_along(up, settings.tool_motion, settings.tool_line_speed);
    robot.hold(p.num("weigh_hold_s"));
    const auto reading = average_ft_reading(robot, samples, sensor_noise);
    const double weight_n = weight_along_gravity(reading, dead_load, robot::sensor_rotation(d, robot.ids()));
    w.estimate_g = weight_n / g * 1000.0;
    w.status = robot::finger_distance(d, robot.ids()) > settings.empty_margin ? "ok" : "not_held";
    // Put it back where it was and go home.
    robot.move_along(to_grasp, settings.tool_motion, settings.tool_line_speed);
    robot.gripper().command(robot::PG70::max_jaw);
    wait_fingers(settings.finger_settle_s);
    robot.move_along(up, settings.tool_motion, settings.tool_line_speed);
    robot.move(std::vector<robot::Joints>(plan.home_to_approach.rbegin(), plan.home_to_approach.rend()), settings.free_motion);
    weighings.push_back(w);
  }

  // (b) Open or closed, by touching down with the closed gripper.
  robot.gripper().command(0.0);
  wait_fingers(settings.finger_settle_s);
  CollisionDetector probe_detector = settings.detector;
  probe_detector.limit_force = p.num("probe_limit_force_n");
  probe_detector.limit_torque = p.num("probe_limit_torque_nm");
  const double start_z = sim::CellLayout::floor_z + p.num("probe_start_height_m");
  // The rim descent ends this high (every container of the cell is taller).
  const double lowest_tcp_z = sim::CellLayout::floor_z + kTcpAboveFingerEnds + p.num("probe_floor_clearance_m");
  const bool oracle = p.str("top_reference") == "oracle";
  int probes_done = 0;
  const auto free_world = cell.without_objects();
  // Lowers the closed gripper at (x, y) from start_z; the finger ends' height
  // where the detector fired (NaN: nothing stopped it down to end_z).
  auto touch_down = [&](const Eigen::Vector2d& xy, double yaw, double end_z, double& force, std::string& status) {
    // Planned as a grasp whose approach pose is the start of the descent and
    // whose tool line goes straight down to the floor clearance; the
    // objects are unknown to the planner (the fingers are meant to meet one).
    grasp::GraspHypothesis h;
    h.tcp = fingers_down({xy.x(), xy.y(), end_z}, yaw);
    h.type = grasp::GraspType::closing;
    h.initial_opening = 0.0;
    h.label = "probe";
    AttemptSettings probe_settings = settings;
    probe_settings.approach_distance = start_z - end_z;
    GraspPlan plan;
    const auto planned = plan_grasp(h, free_world, robot::kHome, probe_settings, stream_seed(ctx.seed, 100 + probes_done++), plan);
    if (planned != GraspPlanStatus::ok) {
      status = to_string(planned);
      return std::nan("");
    }
    const std::vector<robot::Joints> to_approach(plan.home_to_approach.begin() + 1, plan.home_to_approach.end());
    const std::vector<robot::Joints> down(plan.approach_to_grasp.begin() + 1, plan.approach_to_grasp.end());
    robot.reset_detector_trace();
    robot.arm_detector(settings.detector, &sensor_noise);
    const bool free = robot.guarded_move(to_approach, settings.free_motion);
    robot.disarm_detector();
    if (!free) {
      status = "collision_on_the_way";
      robot.move(std::vector<robot::Joints>(plan.home_to_approach.rbegin(), plan.home_to_approach.rend()), settings.free_motion);
      return std::nan("");
    }
    robot.hold(0.2);
    robot.reset_detector_trace();
    robot.arm_detector(probe_detector, &sensor_noise);
    const bool reached = robot.guarded_move_along(down, settings.tool_motion, p.num("probe_speed_mm_s") / 1000.0);
    robot.disarm_detector();
    force = robot.detector_trace().max_force;
    // Where the arm is when the detector fired: its own kinematics.
    const double tip_z = robot::fk_tcp(robot::arm_qpos(d, robot.ids())).translation().z() - kTcpAboveFingerEnds;
    robot.hold(0.1);
    robot.move({plan.approach}, settings.tool_motion);
    robot.move(std::vector<robot::Joints>(plan.home_to_approach.rbegin(), plan.home_to_approach.rend()), settings.free_motion);
    status = reached ? "reached_end" : "touched";
    return reached ? std::nan("") : tip_z;
  };

  std::vector<Probe> probes;
  for (const auto& name : split_names(p.str("probe_objects"))) {
    const int i = object_index(ctx.workcell, name);
    const auto& inst = ctx.workcell.objects[i];
    Probe pr;
    pr.object = name;
    pr.type = inst.type;
    pr.truly_open = truly_open(inst.type);
    const Eigen::Vector3d c = object_position(ctx, i);
    const double yaw = object_yaw(ctx, i);
    // The container's top as the robot is given it (its place, like a
    // scripted grasp, and its top's half width: what a brim circle of [B]
    // gives): the rim probe lands on the wall, half the fingers' footprint
    // outside it.
    const double half_top = inst.size.count("radius") ? size_or(inst, "radius", 0.03) - size_or(inst, "wall", 0.002) / 2
                                                      : std::min(size_or(inst, "length", 0.1), size_or(inst, "width", 0.05)) / 2 - 0.005;
    double force = 0;
    if (oracle) {
      // The true top (scoring geometry): the body origin is the foot.
      pr.reference_z = c.z() + size_or(inst, "height", 0.0);
    } else {
      // On the side toward the robot, where the arm reaches lowest.
      const Eigen::Vector2d rim = c.head<2>() - half_top * c.head<2>().normalized();
      pr.rim_tip_z = touch_down(rim, yaw, lowest_tcp_z, force, pr.rim_status);
      pr.reference_z = pr.rim_tip_z;
    }
    // The centre descent goes `probe_depth_m` below the top; nothing
    // stopping it there is an open top.
    const double centre_end = std::isnan(pr.reference_z) ? lowest_tcp_z
                                                         : std::max(lowest_tcp_z, pr.reference_z + kTcpAboveFingerEnds - p.num("probe_depth_m"));
    pr.centre_tip_z = touch_down(c.head<2>(), yaw, centre_end, pr.centre_force_n, pr.centre_status);
    const double centre = std::isnan(pr.centre_tip_z) ? centre_end - kTcpAboveFingerEnds : pr.centre_tip_z;
    pr.depth_mm = (pr.reference_z - centre) * 1000.0;
    pr.decided_open = !(pr.depth_mm <= p.num("open_depth_mm"));  // NaN (no rim found) counts as open
    probes.push_back(pr);
  }
  robot.move({robot::kHome}, settings.free_motion);

  harness::TrialResult r;
  double abs_error = 0;
  int weighed = 0, not_weighed = 0;
  nlohmann::json wj = nlohmann::json::array();
  for (const auto& w : weighings) {
    wj.push_back({{"object", w.object}, {"true_g", w.true_g}, {"estimate_g", w.estimate_g}, {"status", w.status}});
    if (w.status == "ok") abs_error += std::abs(w.estimate_g - w.true_g), ++weighed;
    else ++not_weighed;
  }
  int correct = 0;
  nlohmann::json pj = nlohmann::json::array();
  for (const auto& pr : probes) {
    correct += pr.decided_open == pr.truly_open;
    auto num = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
    pj.push_back({{"object", pr.object}, {"type", pr.type}, {"truly_open", pr.truly_open}, {"decided_open", pr.decided_open},
                  {"rim_tip_z_m", num(pr.rim_tip_z)}, {"centre_tip_z_m", num(pr.centre_tip_z)},
                  {"reference_z_m", num(pr.reference_z)}, {"depth_mm", num(pr.depth_mm)},
                  {"centre_force_n", pr.centre_force_n}, {"rim_status", pr.rim_status}, {"centre_status", pr.centre_status}});
  }
  r.metrics["weight_error_g"] = weighed ? abs_error / weighed : std::nan("");
  r.metrics["weighed"] = weighed;
  r.metrics["not_weighed"] = not_weighed;
  r.metrics["open_closed_accuracy"] = probes.empty() ? std::nan("") : static_cast<double>(correct) / probes.size();
  r.metrics["probed"] = static_cast<double>(probes.size());
  r.metrics["dead_load_weight_n"] = dead_load.weight;
  r.details["weighings"] = wj;
  r.details["probes"] = pj;
  r.events = robot.events();
  r.sim_time = d->time;
  return r;
}

}  // namespace

harness::Experiment ft_haptics_experiment() {
  harness::Experiment e;
  e.name = "ft_haptics";
  e.description = "The wrist F/T sensor weighs grasped objects (F_d = F_m - F_g along gravity) and tells open from "
                  "closed containers by where the lowered closed gripper is stopped.";
  e.source = "deliverable section 2; thesis [F] ch. 6 (dead load, collision detector)";
  e.params = attempt_param_decls();
  e.params.push_back({"weigh_objects", ParamKind::String, std::string(""),
                      "", "comma-separated objects to grasp and weigh",
                      "ours", std::nullopt, std::nullopt, {}});
  e.params.push_back({"probe_objects", ParamKind::String, std::string(""),
                      "", "comma-separated containers to probe for open or closed",
                      "ours", std::nullopt, std::nullopt, {}});
  e.params.push_back({"grasp_tcp_height_m", ParamKind::Number, 0.040,
                      "m", "TCP height above the object's foot for the top grasp",
                      "ours", 0.0, 0.3, {}});
  e.params.push_back({"weigh_hold_s", ParamKind::Number, 0.5,
                      "s", "time held still after the lift before the F/T samples",
                      "ours", 0.0, 10.0, {}});
  e.params.push_back({"ft_samples", ParamKind::Integer, 500.0,
                      "", "F/T samples (1 kHz) averaged per weighing",
                      "ours", 1.0, 100000.0, {}});
  e.params.push_back({"probe_start_height_m", ParamKind::Number, 0.16,
                      "m", "height above the floor where each descent starts (above every container of the cell)",
                      "ours", 0.05, 0.6, {}});
  e.params.push_back({"probe_floor_clearance_m", ParamKind::Number, 0.03,
                      "m", "the rim descent's finger ends stop this far above the floor (the cell's containers are "
                      "taller)",
                      "ours", 0.0, 0.2, {}});
  e.params.push_back({"probe_depth_m", ParamKind::Number, 0.04,
                      "m", "how far below the top the centre descent goes",
                      "ours", 0.0, 0.2, {}});
  e.params.push_back({"probe_speed_mm_s", ParamKind::Number, 20.0,
                      "mm/s", "TCP speed of the guarded descent",
                      "estimate", 1.0, 200.0, {}});
  e.params.push_back({"probe_limit_force_n", ParamKind::Number, 5.0,
                      "N", "the detector's force limit while probing (lower than L_force: a touch, not a collision)",
                      "ours", 0.5, 300.0, {}});
  e.params.push_back({"probe_limit_torque_nm", ParamKind::Number, 0.5,
                      "N m", "the detector's torque limit while probing",
                      "thesis §6.3", 0.01, 15.0, {}});
  e.params.push_back({"open_depth_mm", ParamKind::Number, 15.0,
                      "mm", "a centre lower than the top by more than this is open",
                      "ours", 0.0, 200.0, {}});
  e.params.push_back({"top_reference", ParamKind::String, std::string("rim_probe"),
                      "", "the top the centre's touch is compared with: rim_probe (a first touch on the rim, F/T only) "
                      "or oracle (the true top height from the scene)",
                      "ours",
                      std::nullopt, std::nullopt, {"rim_probe", "oracle"}});
  e.metrics = {
      {"weight_error_g", "g", "mean |estimated - true mass| of the objects weighed, F_d = F_m - F_g along gravity (thesis eqs. 6.1-6.2)"},
      {"weighed", "", "objects grasped, held and weighed"},
      {"not_weighed", "", "objects not weighed: no plan, a collision, or not held"},
      {"open_closed_accuracy", "", "share of the probed containers whose open or closed top was told right (deliverable §2)"},
      {"probed", "", "containers probed"},
      {"dead_load_weight_n", "N", "weight of the calibrated dead load (thesis §6.2, eq. 6.9)"},
  };
  e.run_trial = run_ft_haptics;
  return e;
}

}  // namespace oac::experiments
