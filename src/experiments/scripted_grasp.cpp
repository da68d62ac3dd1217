// `scripted_grasp`: one grasp given in the scenario file (the TCP pose in a
// named object's frame, the grasp type and the initial opening), planned and
// executed like any other. For testing a hand-made grasp.
#include <cmath>

#include "experiments/experiments.hpp"
#include "experiments/grasp_params.hpp"

namespace oac::experiments {

namespace {

using harness::ParamKind;

harness::TrialResult run_scripted_grasp(harness::TrialContext& ctx) {
  const auto& p = ctx.params;
  RobotSession robot(ctx.stepper, robot::kHome);
  Rng sensor_noise(ctx.seed, "ft_noise");
  AttemptSettings settings = attempt_settings(p);
  settings.detector = prepare_grasping(ctx, robot, p, sensor_noise);

  // The grasp in the object's frame, placed where the object rests now.
  const auto& wc = ctx.workcell;
  int body = -1;
  for (std::size_t i = 0; i < wc.objects.size(); ++i)
    if (wc.objects[i].name == p.str("object")) body = wc.object_body[i];
  if (body < 0) throw std::runtime_error("scripted_grasp: no object named '" + p.str("object") + "' in the scene");
  mj_forward(ctx.model(), ctx.data);
  const Eigen::Isometry3d object = body_pose(ctx.data, body);
  // The grasp's position is in the object frame; its orientation is given
  // in the robot base frame (fingers down is roll 180), turned with the
  // object's yaw so a grasp follows the object it names.
  const double yaw = std::atan2(object.linear()(1, 0), object.linear()(0, 0));
  using robot::deg;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw + deg(p.num("yaw_deg")), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                            Eigen::AngleAxisd(deg(p.num("pitch_deg")), Eigen::Vector3d::UnitY()).toRotationMatrix() *
                            Eigen::AngleAxisd(deg(p.num("roll_deg")), Eigen::Vector3d::UnitX()).toRotationMatrix();
  grasp::GraspHypothesis g;
  g.tcp = Eigen::Isometry3d::Identity();
  g.tcp.linear() = R;
  g.tcp.translation() = object * Eigen::Vector3d(p.num("x"), p.num("y"), p.num("z"));
  g.type = p.str("grasp_type") == "opening" ? grasp::GraspType::opening : grasp::GraspType::closing;
  g.initial_opening = p.num("opening");
  g.label = "scripted";
  g.side_contact_expected = p.flag("side_contact_expected");
  g.approach_until_touch = p.flag("approach_until_touch");

  const robot::CollisionWorld cell = cell_collision_world(ctx, p);
  const auto knowledge = scene_knowledge_from(p.str("scene_knowledge"));
  const auto world = knowledge == SceneKnowledge::oracle ? cell.with_oracle_objects(ctx.data, {body}) : cell.without_objects();
  // The grasped object itself is left out of the checks: the fingers are
  // meant to touch it.
  GraspPlan plan;
  const auto status = plan_grasp(g, world, robot::kHome, settings, stream_seed(ctx.seed, 1), plan);

  harness::TrialResult r;
  for (const char* k : {"successful", "unstable", "collisions", "unsuccessful", "unreachable", "in_collision", "no_path"})
    r.metrics[k] = 0;
  r.details["plan_status"] = to_string(status);
  if (status != GraspPlanStatus::ok) {
    r.metrics[to_string(status)] = 1;
    r.details["attempt"] = {{"outcome", status == GraspPlanStatus::no_path ? "no_path" : "unreachable"}};
  } else {
    const auto a = execute_grasp(ctx, robot, plan, g, settings, sensor_noise);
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
        std::find(a.lifted_truth.begin(), a.lifted_truth.end(), p.str("object")) != a.lifted_truth.end() ? 1.0 : 0.0;
  }
  // The arm must have backed off: the TCP ends at home, above the floor.
  r.metrics["final_tcp_height_m"] = ctx.data->site_xpos[3 * robot.ids().tcp_site + 2] - sim::CellLayout::floor_z;
  r.events = robot.events();
  r.images = save_trial_images(ctx, "after");
  return r;
}

}  // namespace

harness::Experiment scripted_grasp_experiment() {
  harness::Experiment e;
  e.name = "scripted_grasp";
  e.description = "One grasp given in the scenario (TCP pose in an object's frame), planned and executed in physics.";
  e.source = "grasp procedure of thesis [F] §5.2";
  e.params = attempt_param_decls();
  e.params.push_back({"object", ParamKind::String, std::string(""),
                      "", "name of the object the grasp is relative to",
                      "ours", std::nullopt, std::nullopt, {}});
  e.params.push_back({"x", ParamKind::Number, 0.0, "m", "TCP position in the object frame", "ours", -1.0, 1.0, {}});
  e.params.push_back({"y", ParamKind::Number, 0.0, "m", "TCP position in the object frame", "ours", -1.0, 1.0, {}});
  e.params.push_back({"z", ParamKind::Number, 0.0, "m", "TCP position in the object frame", "ours", -1.0, 1.0, {}});
  e.params.push_back({"roll_deg", ParamKind::Number, 180.0,
                      "deg", "TCP orientation (base frame, turned with the object's yaw): roll",
                      "ours", -360.0, 360.0, {}});
  e.params.push_back({"pitch_deg", ParamKind::Number, 0.0, "deg", "TCP orientation: pitch", "ours", -360.0, 360.0, {}});
  e.params.push_back({"yaw_deg", ParamKind::Number, 0.0,
                      "deg", "TCP orientation: yaw relative to the object's yaw",
                      "ours", -360.0, 360.0, {}});
  e.params.push_back({"grasp_type", ParamKind::String, std::string("closing"),
                      "", "closing or opening",
                      "ours", std::nullopt, std::nullopt, {"closing", "opening"}});
  e.params.push_back({"opening", ParamKind::Number, 0.068,
                      "m", "finger distance before the grasp",
                      "ours", 0.0, 0.068, {}});
  e.params.push_back({"side_contact_expected", ParamKind::Bool, false,
                      "", "the fingers' sides should touch after opening, as [A]'s EGA4: on a robot with side tactile "
                      "arrays (rx60_pg70_tactile) no reading there is the early failure R_fc",
                      "ours",
                      std::nullopt, std::nullopt, {}});
  e.params.push_back({"approach_until_touch", ParamKind::Bool, false,
                      "", "the straight approach stops at the first touch the F/T sensor feels and the grasp is made "
                      "there, backed off (the brim grasp's depth by touch, docs/circles.md)",
                      "ours",
                      std::nullopt, std::nullopt, {}});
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
  e.run_trial = run_scripted_grasp;
  e.default_camera = grasping_camera_rig();
  e.diagnose = diagnose_scripted_run;
  return e;
}

}  // namespace oac::experiments
