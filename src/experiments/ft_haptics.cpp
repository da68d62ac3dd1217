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
// Where each object is, the robot is told (`object_location`: oracle, the true
// pose, by default; or scene), and the planner knows the other objects by
// `scene_knowledge` (oracle by default); the record's `observation` says both.
#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <sstream>

#include "experiments/experiments.hpp"
#include "skills/grasp_exploration.hpp"
#include "skills/grasp_attempt.hpp"
#include "experiments/grasp_params.hpp"
#include "experiments/told_location.hpp"
#include "harness/typed_params.hpp"
#include "robot/planner.hpp"
#include "sim/workcell.hpp"

namespace oac::experiments {

namespace {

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

// What `top_reference` compares the centre's touch with.
enum class TopReference { rim_probe, oracle };
constexpr std::array<Choice<TopReference>, 2> kTopReferenceNames{
    {{"rim_probe", TopReference::rim_probe}, {"oracle", TopReference::oracle}}};

// The parameters of ft_haptics: the grasp attempt's (shared with the grasping
// experiments, declared first), the objects, the weighing and the probing.
struct FtHapticsParams {
  AttemptParams grasping;
  std::string weigh_objects;
  std::string probe_objects;
  double grasp_tcp_height_m = 0.040;
  double weigh_hold_s = 0.5;
  int ft_samples = 500;
  double probe_start_height_m = 0.16;
  double probe_floor_clearance_m = 0.03;
  double probe_depth_m = 0.04;
  double probe_speed_mm_s = 20.0;
  double probe_limit_force_n = 5.0;
  double probe_limit_torque_nm = 0.5;
  double open_depth_mm = 15.0;
  TopReference top_reference = TopReference::rim_probe;
  ObjectLocation object_location = ObjectLocation::oracle;

  template <class Visitor>
  void visit(Visitor& v) {
    grasping.visit(v);
    v("weigh_objects", weigh_objects, {.meaning = "comma-separated objects to grasp and weigh", .source = "ours"});
    v("probe_objects", probe_objects,
      {.meaning = "comma-separated containers to probe for open or closed", .source = "ours"});
    v("grasp_tcp_height_m", grasp_tcp_height_m,
      {.unit = "m", .meaning = "TCP height above the object's foot for the top grasp", .source = "ours", .min = 0.0,
       .max = 0.3});
    v("weigh_hold_s", weigh_hold_s,
      {.unit = "s", .meaning = "time held still after the lift before the F/T samples", .source = "ours",
       .min = 0.0, .max = 10.0});
    v("ft_samples", ft_samples,
      {.meaning = "F/T samples (1 kHz) averaged per weighing", .source = "ours", .min = 1.0, .max = 100000.0});
    v("probe_start_height_m", probe_start_height_m,
      {.unit = "m",
       .meaning = "height above the floor where each descent starts (above every container of the cell)",
       .source = "ours", .min = 0.05, .max = 0.6});
    v("probe_floor_clearance_m", probe_floor_clearance_m,
      {.unit = "m",
       .meaning = "the rim descent's finger ends stop this far above the floor (the cell's containers are taller)",
       .source = "ours", .min = 0.0, .max = 0.2});
    v("probe_depth_m", probe_depth_m,
      {.unit = "m", .meaning = "how far below the top the centre descent goes", .source = "ours", .min = 0.0,
       .max = 0.2});
    v("probe_speed_mm_s", probe_speed_mm_s,
      {.unit = "mm/s", .meaning = "TCP speed of the guarded descent", .source = "estimate", .min = 1.0,
       .max = 200.0});
    v("probe_limit_force_n", probe_limit_force_n,
      {.unit = "N",
       .meaning = "the detector's force limit while probing (lower than L_force: a touch, not a collision)",
       .source = "ours", .min = 0.5, .max = 300.0});
    v("probe_limit_torque_nm", probe_limit_torque_nm,
      {.unit = "N m", .meaning = "the detector's torque limit while probing", .source = "thesis §6.3", .min = 0.01,
       .max = 15.0});
    v("open_depth_mm", open_depth_mm,
      {.unit = "mm", .meaning = "a centre lower than the top by more than this is open", .source = "ours",
       .min = 0.0, .max = 200.0});
    v("top_reference", top_reference,
      {.meaning = "the top the centre's touch is compared with: rim_probe (a first touch on the rim, F/T only) or "
                  "oracle (the true top height from the scene)",
       .source = "ours"},
      kTopReferenceNames);
    v("object_location", object_location,
      {.meaning = "where the robot is told each object is: oracle (its true position and yaw in the settled "
                  "scene) or scene (the pose the scenario gives it)",
       .source = "ours (the deliverable does not say)"},
      kObjectLocationNames);
  }
};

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

// What the stages of one trial share: the robot, the attempt's settings (its
// detector holds the calibrated dead load, thesis §6.2), the planner's cell,
// and the F/T noise stream, which every stage draws from in turn.
struct HapticsTrial {
  harness::TrialContext& ctx;
  const FtHapticsParams& p;
  skills::RobotSession& robot;
  Rng& sensor_noise;
  const skills::AttemptSettings& settings;
  const robot::CollisionWorld& cell;
  skills::SceneKnowledge knowledge;
};

// Lets the fingers reach their command (or stop on an object), then rest.
void wait_for_fingers(skills::RobotSession& robot, const mjData* d, double seconds) {
  const double t_end = d->time + seconds;
  while (d->time < t_end) {
    robot.step();
    if (std::abs(robot.gripper().setpoint - robot.gripper().target_jaw) < 1e-9 &&
        std::abs(d->qvel[robot.ids().finger_pos_dof]) < 1e-3 && std::abs(d->qvel[robot.ids().finger_neg_dof]) < 1e-3)
      break;
  }
  robot.hold(0.1);
}

// The way home from a plan's approach pose.
std::vector<robot::Joints> approach_to_home(const skills::GraspPlan& plan) {
  return std::vector<robot::Joints>(plan.home_to_approach.rbegin(), plan.home_to_approach.rend());
}

// (a) The top grasp of object i across its width (its y), given like a
// scripted grasp: the object's position and yaw are the robot's knowledge.
skills::GraspPlanStatus plan_top_grasp(const HapticsTrial& t, int i, skills::GraspPlan& plan) {
  const mjData* d = t.ctx.data;
  grasp::GraspHypothesis h;
  const double yaw = told_yaw(t.ctx, i, t.p.object_location) + M_PI / 2;
  h.tcp = fingers_down(told_position(t.ctx, i, t.p.object_location) + Eigen::Vector3d(0, 0, t.p.grasp_tcp_height_m), yaw);
  h.type = grasp::GraspType::closing;
  h.initial_opening = robot::PG70::max_opening;
  h.label = "weigh";
  // The planner's object knowledge as in scripted_grasp (the grasped object left out).
  const auto world = t.knowledge == skills::SceneKnowledge::oracle ? t.cell.with_oracle_objects(d, {t.ctx.workcell.object_body[i]})
                                                           : t.cell.without_objects();
  return skills::plan_grasp(h, world, robot::kHome, t.settings, stream_seed(t.ctx.seed, 10 + i), plan);
}

// (a) Weighs one object: grasp it from above, lift it by the unapproach, hold
// still and read F_d = F_m - F_g along gravity (thesis eqs. 6.1-6.2, the dead
// load's gravity F_g predicted as in §6.2); then put it back and go home.
Weighing weigh_object(HapticsTrial& t, const std::string& name) {
  const mjModel* m = t.ctx.model();
  mjData* d = t.ctx.data;
  skills::RobotSession& robot = t.robot;
  const skills::AttemptSettings& settings = t.settings;
  const int i = object_index(t.ctx.workcell, name);
  Weighing w;
  w.object = name;
  w.true_g = m->body_mass[t.ctx.workcell.object_body[i]] * 1000.0;
  skills::GraspPlan plan;
  const auto status = plan_top_grasp(t, i, plan);
  if (status != skills::GraspPlanStatus::ok) {
    w.status = to_string(status);
    return w;
  }
  robot.gripper().force_limit = settings.grip_force;
  robot.gripper().command(robot::PG70::max_jaw);
  wait_for_fingers(robot, d, settings.finger_settle_s);
  const std::vector<robot::Joints> to_approach(plan.home_to_approach.begin() + 1, plan.home_to_approach.end());
  const std::vector<robot::Joints> to_grasp(plan.approach_to_grasp.begin() + 1, plan.approach_to_grasp.end());
  // Home -> approach -> grasp with the collision detector armed (thesis §6.3).
  robot.reset_detector_trace();
  robot.arm_detector(settings.detector, &t.sensor_noise);
  bool free = robot.guarded_move(to_approach, settings.free_motion) &&
              robot.guarded_move_along(to_grasp, settings.tool_motion, settings.tool_line_speed);
  robot.disarm_detector();
  if (!free) {
    w.status = "collision";
    robot.hold(0.2);
    robot.move({plan.approach}, settings.tool_motion);
    robot.move(approach_to_home(plan), settings.free_motion);
    return w;
  }
  robot.gripper().command(0.0);
  wait_for_fingers(robot, d, settings.finger_settle_s);
  // Lift: the unapproach back to the approach pose, then still.
  const std::vector<robot::Joints> up(plan.approach_to_grasp.rbegin(), plan.approach_to_grasp.rend());
  robot.move_along(up, settings.tool_motion, settings.tool_line_speed);
  robot.hold(t.p.weigh_hold_s);
  const auto reading = skills::average_ft_reading(robot, t.p.ft_samples, t.sensor_noise);
  const double weight_n =
      weight_along_gravity(reading, settings.detector.dead_load, robot::sensor_rotation(d, robot.ids()));
  const double g = -m->opt.gravity[2];
  w.estimate_g = weight_n / g * 1000.0;
  w.status = robot::finger_distance(d, robot.ids()) > settings.empty_margin ? "ok" : "not_held";
  // Put it back where it was and go home.
  robot.move_along(to_grasp, settings.tool_motion, settings.tool_line_speed);
  robot.gripper().command(robot::PG70::max_jaw);
  wait_for_fingers(robot, d, settings.finger_settle_s);
  robot.move_along(up, settings.tool_motion, settings.tool_line_speed);
  robot.move(approach_to_home(plan), settings.free_motion);
  return w;
}

// (b) The guarded descents of the closed gripper: each starts at
// `start_z` and goes straight down with the detector armed at the probe's
// limits (lower than L_force, thesis §6.3: a touch, not a collision).
struct TouchDowns {
  skills::FtCollisionDetector detector;
  double start_z = 0;       // m: the TCP's height where every descent starts
  double lowest_tcp_z = 0;  // m: the rim descent ends this high (every container of the cell is taller)
  robot::CollisionWorld free_world;
  int done = 0;             // descents planned so far (each its own planner seed)
};

TouchDowns touch_downs(const HapticsTrial& t) {
  TouchDowns td{.detector = t.settings.detector,
                .start_z = sim::CellLayout::floor_z + t.p.probe_start_height_m,
                .lowest_tcp_z = sim::CellLayout::floor_z + kTcpAboveFingerEnds + t.p.probe_floor_clearance_m,
                .free_world = t.cell.without_objects()};
  td.detector.limit_force = t.p.probe_limit_force_n;
  td.detector.limit_torque = t.p.probe_limit_torque_nm;
  return td;
}

// (b) Lowers the closed gripper at (x, y) from start_z down to end_z; the
// finger ends' height where the detector fired (NaN: nothing stopped it).
double touch_down(HapticsTrial& t, TouchDowns& td, const Eigen::Vector2d& xy, double yaw, double end_z,
                  double& force, std::string& status) {
  skills::RobotSession& robot = t.robot;
  const skills::AttemptSettings& settings = t.settings;
  // Planned as a grasp whose approach pose is the start of the descent and
  // whose tool line goes straight down to end_z; the objects are unknown to
  // the planner (the fingers are meant to meet one).
  grasp::GraspHypothesis h;
  h.tcp = fingers_down({xy.x(), xy.y(), end_z}, yaw);
  h.type = grasp::GraspType::closing;
  h.initial_opening = 0.0;
  h.label = "probe";
  skills::AttemptSettings probe_settings = settings;
  probe_settings.approach_distance = td.start_z - end_z;
  skills::GraspPlan plan;
  const auto planned =
      skills::plan_grasp(h, td.free_world, robot::kHome, probe_settings, stream_seed(t.ctx.seed, 100 + td.done++), plan);
  if (planned != skills::GraspPlanStatus::ok) {
    status = to_string(planned);
    return std::nan("");
  }
  const std::vector<robot::Joints> to_approach(plan.home_to_approach.begin() + 1, plan.home_to_approach.end());
  const std::vector<robot::Joints> down(plan.approach_to_grasp.begin() + 1, plan.approach_to_grasp.end());
  robot.reset_detector_trace();
  robot.arm_detector(settings.detector, &t.sensor_noise);
  const bool free = robot.guarded_move(to_approach, settings.free_motion);
  robot.disarm_detector();
  if (!free) {
    status = "collision_on_the_way";
    robot.move(approach_to_home(plan), settings.free_motion);
    return std::nan("");
  }
  robot.hold(0.2);
  robot.reset_detector_trace();
  robot.arm_detector(td.detector, &t.sensor_noise);
  const bool reached = robot.guarded_move_along(down, settings.tool_motion, t.p.probe_speed_mm_s / 1000.0);
  robot.disarm_detector();
  force = robot.detector_trace().max_force;
  // Where the arm is when the detector fired: its own kinematics.
  const double tip_z = robot::fk_tcp(robot::arm_qpos(t.ctx.data, robot.ids())).translation().z() - kTcpAboveFingerEnds;
  robot.hold(0.1);
  robot.move({plan.approach}, settings.tool_motion);
  robot.move(approach_to_home(plan), settings.free_motion);
  status = reached ? "reached_end" : "touched";
  return reached ? std::nan("") : tip_z;
}

// (b) Open or closed (deliverable §2): a first touch on the rim gives the top
// (or, with top_reference: oracle, the scene's true top); a centre that lets
// the fingers go more than `open_depth_mm` deeper is an open top.
Probe probe_container(HapticsTrial& t, TouchDowns& td, const std::string& name) {
  const int i = object_index(t.ctx.workcell, name);
  const auto& inst = t.ctx.workcell.objects[i];
  Probe pr;
  pr.object = name;
  pr.type = inst.type;
  pr.truly_open = truly_open(inst.type);
  const Eigen::Vector3d c = told_position(t.ctx, i, t.p.object_location);
  const double yaw = told_yaw(t.ctx, i, t.p.object_location);
  // The container's top as the robot is given it (its place, like a
  // scripted grasp, and its top's half width: what a brim circle of [B]
  // gives): the rim probe lands on the wall, half the fingers' footprint
  // outside it.
  const double half_top = inst.size.count("radius") ? size_or(inst, "radius", 0.03) - size_or(inst, "wall", 0.002) / 2
                                                    : std::min(size_or(inst, "length", 0.1), size_or(inst, "width", 0.05)) / 2 - 0.005;
  double force = 0;
  if (t.p.top_reference == TopReference::oracle) {
    // The true top (scoring geometry): the body origin is the foot.
    pr.reference_z = c.z() + size_or(inst, "height", 0.0);
  } else {
    // On the side toward the robot, where the arm reaches lowest.
    const Eigen::Vector2d rim = c.head<2>() - half_top * c.head<2>().normalized();
    pr.rim_tip_z = touch_down(t, td, rim, yaw, td.lowest_tcp_z, force, pr.rim_status);
    pr.reference_z = pr.rim_tip_z;
  }
  // The centre descent goes `probe_depth_m` below the top; nothing
  // stopping it there is an open top.
  const double centre_end = std::isnan(pr.reference_z)
                                ? td.lowest_tcp_z
                                : std::max(td.lowest_tcp_z, pr.reference_z + kTcpAboveFingerEnds - t.p.probe_depth_m);
  pr.centre_tip_z = touch_down(t, td, c.head<2>(), yaw, centre_end, pr.centre_force_n, pr.centre_status);
  const double centre = std::isnan(pr.centre_tip_z) ? centre_end - kTcpAboveFingerEnds : pr.centre_tip_z;
  pr.depth_mm = (pr.reference_z - centre) * 1000.0;
  pr.decided_open = !(pr.depth_mm <= t.p.open_depth_mm);  // NaN (no rim found) counts as open
  return pr;
}

// The metrics and details of the weighings and the probes.
harness::TrialResult haptics_result(const std::vector<Weighing>& weighings, const std::vector<Probe>& probes,
                                    const robot::DeadLoad& dead_load) {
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
  return r;
}

harness::TrialResult run_ft_haptics(harness::TrialContext& ctx, const FtHapticsParams& p) {
  skills::RobotSession robot(ctx.stepper, robot::kHome);
  Rng sensor_noise(ctx.seed, "ft_noise");
  skills::AttemptSettings settings = p.grasping.attempt;
  prepare_grasping(ctx, robot, p.grasping.setup, settings.detector, sensor_noise);  // the dead load, thesis §6.2
  const robot::CollisionWorld cell = cell_collision_world(ctx, p.grasping.setup);
  HapticsTrial t{ctx, p, robot, sensor_noise, settings, cell, p.grasping.scene_knowledge};

  // (a) Weight from the wrist sensor.
  std::vector<Weighing> weighings;
  for (const auto& name : split_names(p.weigh_objects)) weighings.push_back(weigh_object(t, name));

  // (b) Open or closed, by touching down with the closed gripper.
  robot.gripper().command(0.0);
  wait_for_fingers(robot, ctx.data, settings.finger_settle_s);
  TouchDowns td = touch_downs(t);
  std::vector<Probe> probes;
  for (const auto& name : split_names(p.probe_objects)) probes.push_back(probe_container(t, td, name));
  robot.move({robot::kHome}, settings.free_motion);

  harness::TrialResult r = haptics_result(weighings, probes, settings.detector.dead_load);
  // What the robot was told rather than sensed.
  r.details["observation"] = {{"object_location", choice_name(kObjectLocationNames, p.object_location)},
                              {"scene_knowledge", choice_name(skills::kSceneKnowledgeNames, p.grasping.scene_knowledge)},
                              {"top_reference", choice_name(kTopReferenceNames, p.top_reference)}};
  r.events = robot.events();
  r.sim_time = ctx.data->time;
  return r;
}

}  // namespace

harness::Experiment ft_haptics_experiment() {
  harness::Experiment e;
  e.name = "ft_haptics";
  e.description = "The wrist F/T sensor weighs grasped objects (F_d = F_m - F_g along gravity) and tells open from "
                  "closed containers by where the lowered closed gripper is stopped.";
  e.source = "deliverable section 2; thesis [F] ch. 6 (dead load, collision detector)";
  harness::set_params<FtHapticsParams>(e);
  e.metrics = {
      {"weight_error_g", "g", "mean |estimated - true mass| of the objects weighed, F_d = F_m - F_g along gravity (thesis eqs. 6.1-6.2)"},
      {"weighed", "", "objects grasped, held and weighed"},
      {"not_weighed", "", "objects not weighed: no plan, a collision, or not held"},
      {"open_closed_accuracy", "", "share of the probed containers whose open or closed top was told right (deliverable §2)"},
      {"probed", "", "containers probed"},
      {"dead_load_weight_n", "N", "weight of the calibrated dead load (thesis §6.2, eq. 6.9)"},
  };
  e.run_trial = harness::with_params<FtHapticsParams>(run_ft_haptics);
  return e;
}

}  // namespace oac::experiments
