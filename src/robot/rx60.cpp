#include "robot/rx60.hpp"

#include <string>

#include "sim/world.hpp"

namespace oac::robot {

Rx60Ids find_rx60(const mjModel* m) {
  Rx60Ids ids;
  for (int i = 0; i < 6; ++i) {
    const int jnt = sim::require_id(m, mjOBJ_JOINT, "rx60_j" + std::to_string(i + 1));
    ids.qpos[i] = m->jnt_qposadr[jnt];
    ids.dof[i] = m->jnt_dofadr[jnt];
    ids.actuator[i] = sim::require_id(m, mjOBJ_ACTUATOR, "rx60_m" + std::to_string(i + 1));
  }
  // A tool without jaws (the poking finger) has no PG70 at all; a PG70 must
  // have its drive and both jaws.
  if (mj_name2id(m, mjOBJ_BODY, "pg70") >= 0) {
    ids.gripper_actuator = sim::require_id(m, mjOBJ_ACTUATOR, "pg70_drive");
    const int fp = sim::require_id(m, mjOBJ_JOINT, "pg70_finger_pos");
    const int fn = sim::require_id(m, mjOBJ_JOINT, "pg70_finger_neg");
    ids.finger_pos_qpos = m->jnt_qposadr[fp];
    ids.finger_neg_qpos = m->jnt_qposadr[fn];
    ids.finger_pos_dof = m->jnt_dofadr[fp];
    ids.finger_neg_dof = m->jnt_dofadr[fn];
  }
  ids.tcp_site = sim::require_id(m, mjOBJ_SITE, "tcp");
  ids.ft_site = sim::require_id(m, mjOBJ_SITE, "ftacl_frame");
  ids.ft_body = sim::require_id(m, mjOBJ_BODY, "ftacl_tool_side");
  ids.ft_force_adr = m->sensor_adr[sim::require_id(m, mjOBJ_SENSOR, "ftacl_force")];
  ids.ft_torque_adr = m->sensor_adr[sim::require_id(m, mjOBJ_SENSOR, "ftacl_torque")];
  return ids;
}

void set_configuration(const mjModel* m, mjData* d, const Rx60Ids& ids, const Joints& q, double jaw) {
  for (int i = 0; i < 6; ++i) {
    d->qpos[ids.qpos[i]] = q[i];
    d->qvel[ids.dof[i]] = 0;
  }
  if (ids.has_gripper()) {
    d->qpos[ids.finger_pos_qpos] = jaw;
    d->qpos[ids.finger_neg_qpos] = jaw;
    d->qvel[ids.finger_pos_dof] = 0;
    d->qvel[ids.finger_neg_dof] = 0;
  }
  mj_forward(m, d);
}

Joints arm_qpos(const mjData* d, const Rx60Ids& ids) {
  Joints q;
  for (int i = 0; i < 6; ++i) q[i] = d->qpos[ids.qpos[i]];
  return q;
}

Joints arm_qvel(const mjData* d, const Rx60Ids& ids) {
  Joints v;
  for (int i = 0; i < 6; ++i) v[i] = d->qvel[ids.dof[i]];
  return v;
}

double finger_distance(const mjData* d, const Rx60Ids& ids) {
  if (!ids.has_gripper()) return 0.0;
  return d->qpos[ids.finger_pos_qpos] + d->qpos[ids.finger_neg_qpos];
}

}  // namespace oac::robot
