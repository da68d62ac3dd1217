#include "robot/ft_sensor.hpp"

#include <cmath>
#include <stdexcept>

namespace oac::robot {

namespace {

double quantise(double v, double step) { return step > 0 ? std::round(v / step) * step : v; }

}  // namespace

FtReading read_ft(const mjData* d, const Rx60Ids& ids, Rng* noise_rng, const FtNoise& noise) {
  FtReading r;
  // MuJoCo's force/torque sensors give what the arm side exerts on the tool
  // side; the sensor reports the tool's load on itself, the opposite.
  for (int k = 0; k < 3; ++k) {
    r.force[k] = -d->sensordata[ids.ft_force_adr + k];
    r.torque[k] = -d->sensordata[ids.ft_torque_adr + k];
  }
  if (noise_rng) {
    for (int k = 0; k < 3; ++k) {
      r.force[k] = quantise(r.force[k] + noise_rng->normal(0, noise.force_std), noise.force_resolution);
      r.torque[k] = quantise(r.torque[k] + noise_rng->normal(0, noise.torque_std), noise.torque_resolution);
    }
  }
  return r;
}

std::optional<std::string> ft_overload(const FtReading& r, const FtLimits& l) {
  const double limit[6] = {l.fx, l.fy, l.fz, l.tx, l.ty, l.tz};
  const char* names[6] = {"Fx", "Fy", "Fz", "Tx", "Ty", "Tz"};
  for (int k = 0; k < 6; ++k) {
    const double v = k < 3 ? r.force[k] : r.torque[k - 3];
    if (std::abs(v) > limit[k]) return std::string(names[k]);
  }
  return std::nullopt;
}

Eigen::Matrix3d sensor_rotation(const mjData* d, const Rx60Ids& ids) {
  Eigen::Matrix3d R;
  const double* x = d->site_xmat + 9 * ids.ft_site;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = x[3 * i + j];
  return R;
}

DeadLoad true_dead_load(const mjModel* m, const mjData* d, const Rx60Ids& ids) {
  DeadLoad load;
  const double g = std::sqrt(m->opt.gravity[0] * m->opt.gravity[0] + m->opt.gravity[1] * m->opt.gravity[1] +
                             m->opt.gravity[2] * m->opt.gravity[2]);
  load.weight = m->body_subtreemass[ids.ft_body] * g;
  const Eigen::Vector3d com_world(d->subtree_com + 3 * ids.ft_body);
  const Eigen::Vector3d origin(d->site_xpos + 3 * ids.ft_site);
  load.com = sensor_rotation(d, ids).transpose() * (com_world - origin);
  return load;
}

DeadLoad calibrate_dead_load(const std::vector<FtReading>& readings) {
  if (readings.size() < 2) throw std::invalid_argument("dead-load calibration needs at least two orientations");
  DeadLoad load;
  for (const auto& r : readings) load.weight += r.force.norm();
  load.weight /= static_cast<double>(readings.size());
  // S T_g = S F_g . S P_CMorg with S F_g the cross-product matrix of eq. 6.10.
  Eigen::MatrixXd A(3 * readings.size(), 3);
  Eigen::VectorXd b(3 * readings.size());
  for (std::size_t i = 0; i < readings.size(); ++i) {
    const auto& f = readings[i].force;
    A.block<3, 3>(3 * static_cast<Eigen::Index>(i), 0) << 0, f.z(), -f.y(), -f.z(), 0, f.x(), f.y(), -f.x(), 0;
    b.segment<3>(3 * static_cast<Eigen::Index>(i)) = readings[i].torque;
  }
  load.com = A.colPivHouseholderQr().solve(b);
  return load;
}

FtReading predict_gravity(const DeadLoad& load, const Eigen::Matrix3d& sensor_in_world, double /*g*/) {
  FtReading r;
  r.force = sensor_in_world.transpose() * Eigen::Vector3d(0, 0, -load.weight);
  r.torque = load.com.cross(r.force);
  return r;
}

}  // namespace oac::robot
