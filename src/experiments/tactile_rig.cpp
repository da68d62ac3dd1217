#include "experiments/tactile_rig.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/workcell.hpp"
#include "sim/world.hpp"

namespace oac::experiments {

namespace {

// The mount's home orientation: tool axis (z) down, as in the MJCF.
const Eigen::Quaterniond kHome(0, 1, 0, 0);

// The PG70's TCP site on the tool axis beyond the mount (grippers/pg70.xml).
constexpr double kPg70TcpOnTool = 0.135;

}  // namespace

MountRig::MountRig(harness::TrialContext& ctx) : ctx_(ctx) {
  const mjModel* m = ctx.model();
  const int target = mj_name2id(m, mjOBJ_BODY, "mount_target");
  const int joint = mj_name2id(m, mjOBJ_JOINT, "mount_free");
  if (target < 0 || joint < 0) throw std::runtime_error("the robot has no Cartesian mount (mount_target, mount_free)");
  mocap_ = m->body_mocapid[target];
  mount_qpos_ = m->jnt_qposadr[joint];
  mount_dof_ = m->jnt_dofadr[joint];
  const int drive = mj_name2id(m, mjOBJ_ACTUATOR, "pg70_drive");
  if (drive >= 0) {
    ids_.gripper_actuator = drive;
    const int fp = mj_name2id(m, mjOBJ_JOINT, "pg70_finger_pos");
    const int fn = mj_name2id(m, mjOBJ_JOINT, "pg70_finger_neg");
    ids_.finger_pos_qpos = m->jnt_qposadr[fp];
    ids_.finger_neg_qpos = m->jnt_qposadr[fn];
    ids_.finger_pos_dof = m->jnt_dofadr[fp];
    ids_.finger_neg_dof = m->jnt_dofadr[fn];
    gripper_.setpoint = gripper_.target_jaw = ctx.data->qpos[ids_.finger_pos_qpos];
  }
}

void MountRig::place(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  mjData* d = ctx_.data;
  for (int i = 0; i < 3; ++i) d->mocap_pos[3 * mocap_ + i] = p[i];
  d->mocap_quat[4 * mocap_ + 0] = q.w();
  d->mocap_quat[4 * mocap_ + 1] = q.x();
  d->mocap_quat[4 * mocap_ + 2] = q.y();
  d->mocap_quat[4 * mocap_ + 3] = q.z();
  for (int i = 0; i < 3; ++i) d->qpos[mount_qpos_ + i] = p[i];
  d->qpos[mount_qpos_ + 3] = q.w();
  d->qpos[mount_qpos_ + 4] = q.x();
  d->qpos[mount_qpos_ + 5] = q.y();
  d->qpos[mount_qpos_ + 6] = q.z();
  for (int i = 0; i < 6; ++i) d->qvel[mount_dof_ + i] = 0;
  mj_forward(ctx_.model(), d);
}

Eigen::Vector3d MountRig::position() const {
  const mjtNum* p = ctx_.data->mocap_pos + 3 * mocap_;
  return {p[0], p[1], p[2]};
}

Eigen::Quaterniond MountRig::orientation() const {
  const mjtNum* q = ctx_.data->mocap_quat + 4 * mocap_;
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

void MountRig::step() {
  if (has_gripper()) gripper_.apply(ctx_.model(), ctx_.data, ids_, ctx_.model()->opt.timestep);
  ctx_.step();
}

void MountRig::hold(double seconds) {
  const int n = static_cast<int>(std::lround(seconds / ctx_.model()->opt.timestep));
  for (int i = 0; i < n; ++i) step();
}

bool MountRig::move_by(const Eigen::Vector3d& delta, double speed, const std::function<bool()>& stop) {
  const double dt = ctx_.model()->opt.timestep;
  const int n = std::max(1, static_cast<int>(std::ceil(delta.norm() / (speed * dt))));
  const Eigen::Vector3d start = position();
  for (int i = 1; i <= n; ++i) {
    const Eigen::Vector3d p = start + delta * (static_cast<double>(i) / n);
    for (int k = 0; k < 3; ++k) ctx_.data->mocap_pos[3 * mocap_ + k] = p[k];
    step();
    if (stop && stop()) return true;
  }
  return false;
}

void MountRig::set_jaw(double jaw) {
  mjData* d = ctx_.data;
  d->qpos[ids_.finger_pos_qpos] = d->qpos[ids_.finger_neg_qpos] = jaw;
  d->qvel[ids_.finger_pos_dof] = d->qvel[ids_.finger_neg_dof] = 0;
  gripper_.setpoint = gripper_.target_jaw = jaw;
  mj_forward(ctx_.model(), d);
}

double MountRig::jaw() const { return ctx_.data->qpos[ids_.finger_pos_qpos]; }

double MountRig::finger_distance() const {
  // The tactile fingers' inner tips stand where the plain finger's face is,
  // so the PG70's finger distance holds for both.
  return has_gripper() ? robot::finger_distance(ctx_.data, ids_) : 0.0;
}

void MountRig::place_open_gripper(const Eigen::Vector3d& tcp) {
  set_jaw(robot::PG70::max_jaw);
  place(tcp + Eigen::Vector3d(0, 0, kPg70TcpOnTool), tilted_tool(0, 0));
}

void MountRig::open_gripper() {
  gripper_.command(robot::PG70::max_jaw);
  const double dt = ctx_.model()->opt.timestep;
  for (double t = 0; t < 3.0 && jaw() < robot::PG70::max_jaw - 0.0005; t += dt) step();
  hold(0.2);
}

Eigen::Quaterniond tilted_tool(double tilt, double roll) {
  // In the element (= tool) frame the surface lies along d; the home pose has
  // d = z. Turning the tool by Q with Q d = z brings the surface to d.
  const Eigen::Vector3d axis(-std::sin(roll), std::cos(roll), 0.0);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(-tilt, axis));
  return (kHome * q).normalized();
}

bool press(MountRig& rig, const Eigen::Vector3d& direction, double distance, double approach_speed, double press_speed,
           const std::function<bool()>& touching, const std::function<bool()>& done) {
  const Eigen::Vector3d unit = direction.normalized();
  const Eigen::Vector3d start = rig.position();
  if (!rig.move_by(unit * distance, approach_speed, touching)) return false;
  const double left = distance - (rig.position() - start).norm();
  return rig.move_by(unit * left, press_speed, done);
}

void place_tip_above_floor(MountRig& rig, const tactile::Element& element, double gap, const Eigen::Quaterniond& q) {
  auto& ctx = rig.context();
  const Eigen::Vector3d guess(0.45, 0.0, 0.0);
  rig.place(guess, q);
  const double low = tactile::tip_lowest_z(ctx.model(), ctx.data, element);
  rig.place(guess + Eigen::Vector3d(0, 0, sim::CellLayout::floor_z + gap - low), q);
}

std::vector<tactile::ElementReading> average_readings(MountRig& rig, const tactile::TactileSensors& sensors,
                                                      int samples, Rng& noise) {
  std::vector<tactile::ElementReading> mean(sensors.elements().size());
  for (int s = 0; s < samples; ++s) {
    rig.step();
    const auto r = sensors.read(rig.context().data, &noise);
    for (std::size_t k = 0; k < r.size(); ++k)
      for (int q = 0; q < 4; ++q) {
        mean[k].conductance[q] += r[k].conductance[q] / samples;
        mean[k].force[q] += r[k].force[q] / samples;
      }
  }
  return mean;
}

}  // namespace oac::experiments
