#include "experiments/poking_arm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/paths.hpp"
#include "robot/ft_sensor.hpp"
#include "robot/kinematics.hpp"
#include "sim/model_builder.hpp"
#include "sim/model_parts.hpp"
#include "sim/workcell.hpp"

namespace oac::experiments {

namespace {

using learning::Pose2;
using learning::Vec2;
using learning::rotate;

constexpr const char* kBundle = "rx60_poking_finger";
// The table block: its near edge 1 cm in front of the pedestal (r 0.12 m), in
// the robot base frame; it fills the rest of the camera's view.
constexpr double kTableNearX = 0.13, kTableFarReach = 0.42, kTableHalfY = 0.45;

// The bundle's robot as a spec of its own, put together as the workcell puts
// its robot (sim::add_robot_chain: each part parsed from its mjcf/ files, or
// built in C++, and attached at the previous part's tool mount) on the
// workcell's start (mjcf/scenes/workcell.xml: the compiler settings, the
// scene's default classes and materials the parts use).
sim::SpecPtr robot_spec(const sim::RobotBundle& bundle) {
  sim::SpecPtr robot = sim::parse_mjcf_file(mjcf_dir() / "scenes/workcell.xml");
  sim::set_string(robot->modelname, bundle.name);
  sim::add_robot_chain(robot.get(), sim::world_body(robot.get()), bundle);
  // The poking finger carries no payload; the mark, if a part left one, only marked a place.
  sim::body_at_frame(robot.get(), sim::kPayloadFrame, true);
  return robot;
}

// The arm's cell around the poking world's object and camera: the RX60 on its
// pedestal with the finger tool, a hard floor, a table block under the
// object. Lighting, colours and the depth range are the free-finger world's,
// so the top view sees the same image of the object; the contact options
// too (pyramidal cones), at the arm controller's 1 ms step. `robot` (from
// robot_spec) is attached: the returned spec owns its parts.
sim::SpecPtr build_arm_poking_spec(const learning::PokingWorldSpec& spec, const learning::Shape& shape, const ArmPokingSpec& arm,
                                   mjSpec* robot) {
  const Eigen::Vector3d origin(arm.table_origin.x(), arm.table_origin.y(), arm.table_z);
  const double floor_z = sim::CellLayout::floor_z;
  const double x_near = kTableNearX, x_far = arm.table_origin.x() + kTableFarReach, half_y = kTableHalfY;
  const double half_h = 0.5 * (arm.table_z - floor_z);
  // The numbers as the MJCF text gave them (nine significant digits), so the
  // model and the pokes stay those measured (learning::add_poking_object).
  const auto text = sim::rounded_as_mjcf_text;
  sim::SpecPtr model = sim::new_spec("poking_arm");
  model->compiler.degree = 0;
  model->compiler.autolimits = 1;
  model->option.timestep = 0.001;
  sim::set3(model->option.gravity, {0, 0, -9.81});
  model->option.cone = mjCONE_PYRAMIDAL;
  model->nconmax = 300;
  model->njmax = 1200;
  learning::set_poking_view(model.get(), spec);
  learning::add_poking_object_meshes(model.get(), spec, shape);

  mjsBody* world = sim::world_body(model.get());
  sim::add_top_light(world, 0.4f);
  mjsGeom* floor = sim::add_geom(world, "floor", mjGEOM_PLANE, {3, 3, 0.1});
  sim::set3(floor->pos, {0, 0, text(floor_z)});
  sim::set_string(floor->material, "hard_floor");
  floor->contype = 1, floor->conaffinity = 1;
  mjsBody* pedestal = sim::add_body(world, "pedestal");
  mjsGeom* column = sim::add_geom(pedestal, "pedestal", mjGEOM_CYLINDER, {0.12, text(-floor_z / 2), 0});
  sim::set3(column->pos, {0, 0, text(floor_z / 2)});
  sim::set_string(column->material, "pedestal");
  column->group = 1;
  mjsBody* table_body = sim::add_body(world, "poking_table", {text(0.5 * (x_near + x_far)), 0, text(floor_z + half_h)});
  mjsGeom* table = sim::add_geom(table_body, "table", mjGEOM_BOX, {text(0.5 * (x_far - x_near)), text(half_y), text(half_h)});
  sim::set_rgba(table->rgba, {0.55f, 0.55f, 0.55f, 1});
  table->contype = 1, table->conaffinity = 1;
  sim::set_friction(table, text(spec.friction));

  // The robot's base body, with its actuators, sensors, classes and
  // materials, at the world's origin.
  mjsBody* robot_base = mjs_asBody(mjs_firstChild(sim::world_body(robot), mjOBJ_BODY, 0));
  if (!robot_base) throw std::logic_error("robot spec has no body");
  mjsFrame* mount = mjs_addFrame(world, nullptr);
  if (!mjs_attach(mount->element, robot_base->element, "", ""))
    throw sim::ModelError(std::string("MuJoCo could not attach the robot: ") + mjs_getError(model.get()));

  learning::add_poking_camera(world, spec, origin, arm.table_yaw);
  learning::add_poking_object(world, spec, shape, origin);
  return model;
}

bool finger_contact(const mjData* d, int finger, int first, int count) {
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.exclude) continue;  // in a gap: found, but pushes nothing
    const int other = con.geom[0] == finger ? con.geom[1] : con.geom[1] == finger ? con.geom[0] : -1;
    if (other >= first && other < first + count) return true;
  }
  return false;
}

}  // namespace

ArmPokingWorld::ArmPokingWorld(learning::PokingWorldSpec spec, learning::Measurement measurement, ArmPokingSpec arm)
    : spec_(std::move(spec)), arm_(std::move(arm)), shape_(learning::make_shape(spec_.shape)), measurement_(measurement) {
  perimeter_ = learning::perimeter(shape_.outline);
  // The table's top in the table frame (its x axis along the robot's +y):
  // the measurement searches only there.
  const Vec2 lo = rotate(Vec2(kTableNearX, -kTableHalfY) - arm_.table_origin, -arm_.table_yaw);
  const Vec2 hi = rotate(Vec2(arm_.table_origin.x() + kTableFarReach, kTableHalfY) - arm_.table_origin, -arm_.table_yaw);
  spec_.table_min = lo.cwiseMin(hi);
  spec_.table_max = lo.cwiseMax(hi);
  workcell_.spec.robot = kBundle;
  const sim::RobotBundle* bundle = sim::find_robot_bundle(kBundle);
  if (!bundle) throw std::logic_error("robot bundle rx60_poking_finger missing");
  const sim::SpecPtr robot = robot_spec(*bundle);
  const sim::SpecPtr model = build_arm_poking_spec(spec_, shape_, arm_, robot.get());
  workcell_.model = sim::compile_spec(model.get(), "the arm's poking cell");
  workcell_.xml = sim::spec_xml(model.get());
  data_ = sim::make_data(workcell_.model.get());
  const mjModel* m = workcell_.model.get();
  record_every_ = std::max(1, static_cast<int>(std::lround(0.02 / m->opt.timestep)));
  physics_.emplace(m, data_.get());
  const int obj_joint = sim::require_id(m, mjOBJ_JOINT, "object");
  object_qpos_ = m->jnt_qposadr[obj_joint];
  object_dof_ = m->jnt_dofadr[obj_joint];
  finger_geom_ = sim::require_id(m, mjOBJ_GEOM, "poking_finger");
  object_geom_first_ = sim::require_id(m, mjOBJ_GEOM, "piece0");
  object_geom_count_ = static_cast<int>(shape_.pieces.size());
  reset({});
}

ArmPokingWorld::~ArmPokingWorld() = default;

double ArmPokingWorld::simulated_time() const { return simulated_before_ + data_->time; }

Eigen::Vector3d ArmPokingWorld::to_world(const Vec2& p, double height_above_table) const {
  const Vec2 w = arm_.table_origin + rotate(p, arm_.table_yaw);
  return {w.x(), w.y(), arm_.table_z + height_above_table};
}

Vec2 ArmPokingWorld::to_table(const Eigen::Vector3d& world) const {
  return rotate(Vec2(world.x(), world.y()) - arm_.table_origin, -arm_.table_yaw);
}

Eigen::Isometry3d ArmPokingWorld::tool_pose(const Eigen::Vector3d& tip) const {
  // Tool Z straight down; its X axis pointing back at the robot's axis, as at
  // home (the finger is round: the yaw only keeps J4 and J6 near zero).
  const double yaw = std::atan2(tip.y(), tip.x()) + M_PI;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY())).toRotationMatrix();
  T.translation() = tip;
  return T;
}

std::optional<robot::Joints> ArmPokingWorld::solve(const Eigen::Vector3d& tip, const robot::Joints& reference) const {
  const auto solutions = robot::with_turn_equivalents(robot::ik_tcp(tool_pose(tip), robot::poking_finger_tool(), reference[3]));
  return robot::choose_closest(solutions, reference);
}

std::vector<nlohmann::json> ArmPokingWorld::events() const {
  std::vector<nlohmann::json> all = events_;
  if (robot_) all.insert(all.end(), robot_->events().begin(), robot_->events().end());
  return all;
}

bool ArmPokingWorld::feasible(const learning::Poke& poke) const { return learning::poke_feasible(spec_, shape_, poke); }

bool ArmPokingWorld::feasible_from(const learning::Poke& poke, const Pose2& believed) const {
  if (!feasible(poke)) return false;
  const learning::PokeLine line = learning::poke_line(spec_, shape_, poke, believed);
  const Vec2 end = line.start + line.direction * (spec_.approach + spec_.push_length);
  const Vec2 back = end - line.direction * spec_.retract;
  const double low = arm_.tip_clearance, high = spec_.height + arm_.hover;
  robot::Joints reference = robot::kHome;
  for (const auto& [p, h] : {std::pair{line.start, high}, std::pair{line.start, low}, std::pair{end, low}, std::pair{back, high}}) {
    const Eigen::Vector3d tip = to_world(p, h);
    reference[0] = std::atan2(tip.y(), tip.x());
    if (!solve(tip, reference)) return false;
  }
  return true;
}

void ArmPokingWorld::new_session(const robot::Joints& q) {
  if (robot_) events_.insert(events_.end(), robot_->events().begin(), robot_->events().end());
  robot_ = std::make_unique<skills::RobotSession>(*physics_, q);
}

void ArmPokingWorld::reset(const Pose2& pose) {
  const mjModel* m = workcell_.model.get();
  mjData* d = data_.get();
  simulated_before_ += d->time;
  mj_resetData(m, d);
  auto place = [&] {
    double* q = d->qpos + object_qpos_;
    const Eigen::Vector3d w = to_world(Vec2(pose.x, pose.y), 0.0);
    const double yaw = pose.theta + arm_.table_yaw;
    q[0] = w.x(); q[1] = w.y();
    q[3] = std::cos(yaw / 2); q[4] = 0; q[5] = 0; q[6] = std::sin(yaw / 2);
  };
  place();
  d->qpos[object_qpos_ + 2] = arm_.table_z;
  new_session(arm_.park);
  parked_ = true;
  // Let the object settle on its supports (the arm holds its park).
  robot_->hold(0.05);
  place();
  for (int k = 0; k < 6; ++k) d->qvel[object_dof_ + k] = 0;
  mj_forward(m, d);
}

Pose2 ArmPokingWorld::true_pose() const {
  const double* q = data_->qpos + object_qpos_;
  const double yaw = std::atan2(2 * (q[3] * q[6] + q[4] * q[5]), 1 - 2 * (q[5] * q[5] + q[6] * q[6]));
  const Vec2 p = to_table(Eigen::Vector3d(q[0], q[1], q[2]));
  return {p.x(), p.y(), learning::wrap_angle(yaw - arm_.table_yaw)};
}

cv::Mat ArmPokingWorld::top_view(cv::Mat* depth) {
  if (!renderer_)
    renderer_ = std::make_unique<learning::TopViewRenderer>(workcell_.model.get(), learning::poking_camera_name(), spec_.image_size,
                                                            spec_.image_size);
  mj_forward(workcell_.model.get(), data_.get());
  renderer_->render(data_.get(), last_view_, last_depth_);
  if (depth) *depth = last_depth_;
  return last_view_;
}

Pose2 ArmPokingWorld::measure_from_image() {
  top_view();
  return learning::pose_from_top_view(last_view_, last_depth_, spec_, shape_);
}

Pose2 ArmPokingWorld::measure() {
  if (measurement_ == learning::Measurement::Oracle) return true_pose();
  if (!parked_) {
    // Out of the camera's way first.
    robot::TrajectoryLimits transit;
    transit.speed_fraction = arm_.transit_speed_fraction;
    robot_->move({arm_.park}, transit);
    parked_ = true;
  }
  return measure_from_image();
}

learning::PokeRecord ArmPokingWorld::execute(const learning::Poke& poke, const Pose2& believed, bool measure_end) {
  mjData* d = data_.get();
  const robot::Rx60Ids& ids = robot_->ids();
  const Eigen::Isometry3d tool = robot::poking_finger_tool();
  learning::PokeRecord rec;
  rec.poke = poke;
  rec.start_true = true_pose();
  rec.start_measured = believed;
  last_ = {};
  auto not_executed = [&] {
    rec.blocked = true;
    rec.end_true = rec.start_true;
    rec.end_measured = measure_end ? measure() : rec.end_true;
    rec.measured = learning::relative_motion(rec.start_measured, rec.end_measured);
    stats_.push_back(last_);
    return rec;
  };
  const learning::PokeLine line = learning::poke_line(spec_, shape_, poke, believed);
  // As the free finger: coming down on the object would land on its top face.
  if (learning::lands_on_object(spec_, shape_, rec.start_true, line.start)) return not_executed();
  const Vec2 start = line.start, dir = line.direction;
  const Vec2 end = start + dir * (spec_.approach + spec_.push_length);
  const Vec2 back = end - dir * spec_.retract;
  const double low = arm_.tip_clearance, high = spec_.height + arm_.hover;

  // Every configuration before moving: the hover above the start (the
  // elbow-up branch nearest a home-like pose turned towards it), then the
  // straight tool lines, each IK solution nearest the one before.
  const Eigen::Vector3d hover_start = to_world(start, high);
  robot::Joints towards = robot::kHome;
  towards[0] = std::atan2(hover_start.y(), hover_start.x());
  std::optional<robot::Joints> q_hover = solve(hover_start, towards);
  if (!q_hover) {
    last_.reachable = false;
    return not_executed();
  }
  auto line_to = [&](const robot::Joints& from, const Eigen::Vector3d& tip, std::vector<robot::Joints>& out) {
    const Eigen::Vector3d p0 = robot::fk_tcp(from, tool).translation();
    const int n = std::max(1, static_cast<int>(std::ceil((tip - p0).norm() / arm_.line_step)));
    robot::Joints prev = from;
    for (int i = 1; i <= n; ++i) {
      const auto q = solve(p0 + (tip - p0) * (static_cast<double>(i) / n), prev);
      if (!q) return false;
      for (int j = 0; j < 6; ++j)
        if (std::abs((*q)[j] - prev[j]) > robot::deg(10)) return false;  // a branch jump (wrist singularity)
      out.push_back(*q);
      prev = *q;
    }
    return true;
  };
  // From the park a joint move; from the last (blind) poke's lifted tool a
  // straight line at the hover height, which cannot dip onto the object.
  std::vector<robot::Joints> across;
  if (!parked_) {
    if (!line_to(robot_->reference().q, hover_start, across)) {
      last_.reachable = false;
      return not_executed();
    }
    q_hover = across.back();
  }
  std::vector<robot::Joints> down, push, retreat, up;
  const bool ok = line_to(*q_hover, to_world(start, low), down) && line_to(down.back(), to_world(end, low), push) &&
                  line_to(push.back(), to_world(back, low), retreat) && line_to(retreat.back(), to_world(back, high), up);
  if (!ok) {
    last_.reachable = false;
    return not_executed();
  }

  const double t_cycle = d->time;
  robot::TrajectoryLimits transit;
  transit.speed_fraction = arm_.transit_speed_fraction;
  const robot::TrajectoryLimits tool_limits{};
  double record_until = std::numeric_limits<double>::infinity();
  int counter = 0;
  // Steps the current motion to its end; while `recording`, samples the
  // finger (TCP) and object every 20 ms, and while `pushing` the push's
  // diagnostics. Kinematics lag one step behind mj_step (docs/architecture.md),
  // so the TCP is compared with the reference of the step's start.
  auto run = [&](bool recording, bool pushing) {
    while (robot_->moving()) {
      const robot::JointSample ref = robot_->reference();
      robot_->step();
      if (!rec.touched && finger_contact(d, finger_geom_, object_geom_first_, object_geom_count_)) rec.touched = true;
      const Eigen::Vector3d tcp(d->site_xpos + 3 * ids.tcp_site);
      if (pushing) {
        const Eigen::Vector3d tcp_ref = robot::fk_tcp(ref.q, tool).translation();
        last_.tcp_tracking_error_max = std::max(last_.tcp_tracking_error_max, (tcp - tcp_ref).norm());
        const Vec2 rel = to_table(tcp) - start;
        last_.line_deviation_max = std::max(last_.line_deviation_max, std::abs(rel.x() * dir.y() - rel.y() * dir.x()));
        const robot::FtReading ft = robot::read_ft(d, ids);
        last_.push_force_max = std::max(last_.push_force_max, std::hypot(ft.force.x(), ft.force.y()));
      }
      if (recording && d->time <= record_until && counter++ % record_every_ == 0) {
        rec.finger_path.push_back(to_table(tcp));
        const Pose2 p = true_pose();
        rec.object_path.emplace_back(p.x, p.y);
      }
    }
  };
  if (parked_) {
    robot_->start_move({*q_hover}, transit);
  } else {
    robot_->start_path(across, tool_limits, arm_.transit_speed);
  }
  run(false, false);
  robot_->start_path(down, tool_limits, arm_.vertical_speed);
  run(false, false);
  const double t_push = d->time;
  robot_->start_path(push, tool_limits, spec_.push_speed);
  run(true, true);
  const Eigen::Vector3d tcp_end(d->site_xpos + 3 * ids.tcp_site);
  last_.push_speed_mean = (to_table(tcp_end) - start).norm() / std::max(1e-9, d->time - t_push);
  robot_->start_path(retreat, tool_limits, spec_.push_speed);
  run(true, false);
  // The free finger rests settle_time after backing off; the arm lifts
  // meanwhile: the samples of that time belong to the poke.
  record_until = d->time + spec_.settle_time;
  robot_->start_path(up, tool_limits, arm_.vertical_speed);
  run(true, false);
  // Out of the camera's way before it looks; blind, nothing looks.
  parked_ = measure_end;
  if (parked_) {
    robot_->start_move({arm_.park}, transit);
    run(false, false);
  }
  last_.cycle_seconds = d->time - t_cycle;
  rec.end_true = true_pose();
  rec.end_measured = measure_end && measurement_ == learning::Measurement::Image ? measure_from_image() : rec.end_true;
  rec.truth = learning::relative_motion(rec.start_true, rec.end_true);
  rec.measured = learning::relative_motion(rec.start_measured, rec.end_measured);
  stats_.push_back(last_);
  return rec;
}

}  // namespace oac::experiments
