#include "experiments/told_location.hpp"

#include <cmath>

#include "sim/workcell.hpp"

namespace oac::experiments {

Eigen::Vector3d told_position(const harness::TrialContext& ctx, int i, ObjectLocation from) {
  if (from == ObjectLocation::scene) {
    const auto& pos = ctx.workcell.objects[i].pose.pos;
    return {pos[0], pos[1], pos[2]};
  }
  const int b = ctx.workcell.object_body[i];
  return {ctx.data->xpos[3 * b], ctx.data->xpos[3 * b + 1], ctx.data->xpos[3 * b + 2]};
}

double told_yaw(const harness::TrialContext& ctx, int i, ObjectLocation from) {
  if (from == ObjectLocation::scene) {
    const auto& q = ctx.workcell.objects[i].pose.quat;  // w x y z
    return std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
  }
  const mjtNum* R = ctx.data->xmat + 9 * ctx.workcell.object_body[i];
  return std::atan2(R[3], R[0]);
}

}  // namespace oac::experiments
