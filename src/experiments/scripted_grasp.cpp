// `scripted_grasp`: one grasp given in the scenario file (the TCP pose in a
// named object's frame, the grasp type and the initial opening), planned and
// executed like any other. For testing a hand-made grasp.
#include <cmath>
#include <string>

#include "experiments/experiments.hpp"
#include "experiments/grasp_params.hpp"

namespace oac::experiments {

namespace {

// The grasp the scenario gives, and the attempt group (defaults: ours, a
// grasp from above with the fingers fully open).
struct ScriptedGraspParams {
  AttemptParams grasping;
  std::string object;
  double x = 0.0, y = 0.0, z = 0.0;
  double roll_deg = 180.0, pitch_deg = 0.0, yaw_deg = 0.0;
  grasp::GraspType grasp_type = grasp::GraspType::closing;
  double opening = 0.068;
  bool side_contact_expected = false;
  bool approach_until_touch = false;

  template <class Visitor>
  void visit(Visitor& v) {
    grasping.visit(v);
    v("object", object, {.meaning = "name of the object the grasp is relative to", .source = "ours"});
    v("x", x, {.unit = "m", .meaning = "TCP position in the object frame", .source = "ours", .min = -1.0, .max = 1.0});
    v("y", y, {.unit = "m", .meaning = "TCP position in the object frame", .source = "ours", .min = -1.0, .max = 1.0});
    v("z", z, {.unit = "m", .meaning = "TCP position in the object frame", .source = "ours", .min = -1.0, .max = 1.0});
    v("roll_deg", roll_deg,
      {.unit = "deg", .meaning = "TCP orientation (base frame, turned with the object's yaw): roll", .source = "ours",
       .min = -360.0, .max = 360.0});
    v("pitch_deg", pitch_deg,
      {.unit = "deg", .meaning = "TCP orientation: pitch", .source = "ours", .min = -360.0, .max = 360.0});
    v("yaw_deg", yaw_deg,
      {.unit = "deg", .meaning = "TCP orientation: yaw relative to the object's yaw", .source = "ours", .min = -360.0,
       .max = 360.0});
    v("grasp_type", grasp_type, {.meaning = "closing or opening", .source = "ours"}, grasp::kGraspTypeNames);
    v("opening", opening,
      {.unit = "m", .meaning = "finger distance before the grasp", .source = "ours", .min = 0.0, .max = 0.068});
    v("side_contact_expected", side_contact_expected,
      {.meaning = "the fingers' sides should touch after opening, as [A]'s EGA4: on a robot with side tactile "
                  "arrays (rx60_pg70_tactile) no reading there is the early failure R_fc",
       .source = "ours"});
    v("approach_until_touch", approach_until_touch,
      {.meaning = "the straight approach stops at the first touch the F/T sensor feels and the grasp is made "
                  "there, backed off (the brim grasp's depth by touch, docs/circles.md)",
       .source = "ours"});
  }
};

harness::TrialResult run_scripted_grasp(harness::TrialContext& ctx, const ScriptedGraspParams& p) {
  skills::RobotSession robot(ctx.stepper, robot::kHome);
  Rng sensor_noise(ctx.seed, "ft_noise");
  skills::AttemptSettings settings = p.grasping.attempt;
  prepare_grasping(ctx, robot, p.grasping.setup, settings.detector, sensor_noise);

  // The grasp in the object's frame, placed where the object rests now.
  const auto& wc = ctx.workcell;
  int body = -1;
  for (std::size_t i = 0; i < wc.objects.size(); ++i)
    if (wc.objects[i].name == p.object) body = wc.object_body[i];
  if (body < 0) throw std::runtime_error("scripted_grasp: no object named '" + p.object + "' in the scene");
  mj_forward(ctx.model(), ctx.data);
  const Eigen::Isometry3d object = skills::body_pose(ctx.data, body);
  // The grasp's position is in the object frame; its orientation is given
  // in the robot base frame (fingers down is roll 180), turned with the
  // object's yaw so a grasp follows the object it names.
  const double yaw = std::atan2(object.linear()(1, 0), object.linear()(0, 0));
  using robot::deg;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw + deg(p.yaw_deg), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                            Eigen::AngleAxisd(deg(p.pitch_deg), Eigen::Vector3d::UnitY()).toRotationMatrix() *
                            Eigen::AngleAxisd(deg(p.roll_deg), Eigen::Vector3d::UnitX()).toRotationMatrix();
  grasp::GraspHypothesis g;
  g.tcp = Eigen::Isometry3d::Identity();
  g.tcp.linear() = R;
  g.tcp.translation() = object * Eigen::Vector3d(p.x, p.y, p.z);
  g.type = p.grasp_type;
  g.initial_opening = p.opening;
  g.label = "scripted";
  g.side_contact_expected = p.side_contact_expected;
  g.approach_until_touch = p.approach_until_touch;

  const robot::CollisionWorld cell = cell_collision_world(ctx, p.grasping.setup);
  const auto world = p.grasping.scene_knowledge == skills::SceneKnowledge::oracle ? cell.with_oracle_objects(ctx.data, {body}) : cell.without_objects();
  // The grasped object itself is left out of the checks: the fingers are
  // meant to touch it.
  skills::GraspPlan plan;
  const auto status = skills::plan_grasp(g, world, robot::kHome, settings, stream_seed(ctx.seed, 1), plan);

  harness::TrialResult r;
  for (const char* k : {"successful", "unstable", "collisions", "unsuccessful", "unreachable", "in_collision", "no_path"})
    r.metrics[k] = 0;
  r.details["plan_status"] = to_string(status);
  if (status != skills::GraspPlanStatus::ok) {
    r.metrics[to_string(status)] = 1;
    r.details["attempt"] = {{"outcome", status == skills::GraspPlanStatus::no_path ? "no_path" : "unreachable"}};
  } else {
    const auto a = skills::execute_grasp(ctx, robot, plan, g, settings, sensor_noise);
    r.details["attempt"] = a.to_json();
    const std::map<std::string, const char*> metric_of = {{"success", "successful"}, {"unstable", "unstable"},
                                                          {"collision", "collisions"}, {"unsuccessful", "unsuccessful"}};
    r.metrics[metric_of.at(a.outcome)] = 1;
    r.metrics["detector_max_force_n"] = a.detector_max_force;
    r.metrics["finger_home_mm"] = a.finger_home * 1000.0;
    if (a.side_contact) {
      r.metrics["side_contact"] = *a.side_contact ? 1.0 : 0.0;
      r.metrics["side_force_n"] = a.side_force;
    }
    r.metrics["early_failure_R_fc"] = a.early_failure == "R_fc" ? 1.0 : 0.0;
    if (g.approach_until_touch) {
      r.metrics["stopped_at_touch"] = a.stopped_at_touch ? 1.0 : 0.0;
      r.metrics["touch_short_of_grasp_mm"] = a.touch_short_of_grasp * 1000.0;
    }
    r.metrics["object_lifted_truth"] =
        std::find(a.lifted_truth.begin(), a.lifted_truth.end(), p.object) != a.lifted_truth.end() ? 1.0 : 0.0;
  }
  // The arm must have backed off: the TCP ends at home, above the floor.
  r.metrics["final_tcp_height_m"] = ctx.data->site_xpos[3 * robot.ids().tcp_site + 2] - sim::CellLayout::floor_z;
  r.events = robot.events();
  r.images = skills::save_trial_images(ctx, "after");
  return r;
}

}  // namespace

harness::Experiment scripted_grasp_experiment() {
  harness::Experiment e;
  e.name = "scripted_grasp";
  e.description = "One grasp given in the scenario (TCP pose in an object's frame), planned and executed in physics.";
  e.source = "grasp procedure of thesis [F] §5.2";
  harness::set_params<ScriptedGraspParams>(e);
  e.metrics = {
      {"successful", "", "1 when the grasp still held at home after the lift (thesis §5.2: successful), else 0"},
      {"unstable", "", "1 when it held after closing but lost the object on the way home (thesis §5.2: unstable)"},
      {"collisions", "", "1 when the F/T collision detector stopped the arm on home -> approach -> grasp (thesis §5.2, ch. 6)"},
      {"unsuccessful", "", "1 when the fingers closed (an opening grasp: opened) fully on nothing (thesis §5.2: unsuccessful)"},
      {"unreachable", "", "1 when no IK solution pair for approach and grasp exists (thesis Table 7.1: unreachable)"},
      {"in_collision", "", "1 when every IK pair's approach, grasp or tool line collides in the planner's world (thesis Table 7.1: in collision)"},
      {"no_path", "", "1 when RRT-Connect found no path home -> approach (thesis Table 7.1: no path found)"},
      {"detector_max_force_n", "N", "largest |F_d| the armed collision detector saw (thesis eq. 6.3; L_force is the limit)"},
      {"finger_home_mm", "mm", "finger distance back at home: above 0 for a closing grasp that held"},
      {"object_lifted_truth", "", "1 when the named object's centre of mass rose more than 3 cm (truth, scoring only)"},
      {"final_tcp_height_m", "m", "TCP height above the floor at the end: the arm backed off home"},
      {"side_contact", "", "1 when a side tactile array read a force after opening ([A] §5, EGA4); only for `side_contact_expected` on rx60_pg70_tactile"},
      {"side_force_n", "N", "summed force of the side tactile arrays after opening (with side_contact)"},
      {"early_failure_R_fc", "", "1 when the grasp ended in [A] §5's R_fc: side contact expected and none read"},
      {"stopped_at_touch", "", "1 when the approach-until-touch tool line was stopped by a touch felt at the F/T sensor (`approach_until_touch`)"},
      {"touch_short_of_grasp_mm", "mm", "how far short of the planned grasp (along Z_TCP) the touch stopped the tool, the back-off included"},
  };
  e.run_trial = harness::with_params<ScriptedGraspParams>(run_scripted_grasp);
  e.default_camera = grasping_camera_rig();
  e.diagnose = diagnose_scripted_run;
  return e;
}

}  // namespace oac::experiments
