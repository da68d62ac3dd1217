#pragma once
// The Schunk FTACL 50-80 wrist sensor: what it outputs (the load acting on it,
// in its own frame), its noise, its overload limits (thesis Table 6.1), and the
// dead-load gravity model with its calibration (thesis section 6.2).
#include <mujoco/mujoco.h>

#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "robot/rx60.hpp"

namespace oac::robot {

struct FtReading {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N, sensor frame
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // N m, sensor frame, about the sensor origin
};

struct FtNoise {
  // Gaussian noise per sample and output resolution: estimates for the FTACL's
  // optoelectronic measurement at 1 kHz (docs/models.md).
  double force_std = 0.08;       // N
  double torque_std = 0.004;     // N m
  double force_resolution = 0.0125;   // N (1/80 N)
  double torque_resolution = 0.00025; // N m
};

struct FtLimits {                // thesis Table 6.1
  double fx = 300, fy = 300, fz = 300;   // N
  double tx = 7, ty = 7, tz = 15;        // N m
};

// The sensor output: MuJoCo's interaction force between the arm side and the
// tool side, as the load on the sensor, plus noise when `noise_rng` is given.
FtReading read_ft(const mjData* d, const Rx60Ids& ids, Rng* noise_rng = nullptr, const FtNoise& noise = {});

// The first limit the reading exceeds ("Fz", "Tx", ...), if any.
std::optional<std::string> ft_overload(const FtReading& r, const FtLimits& limits = {});

// Rotation of the sensor frame in the world frame (S R_W is its transpose).
Eigen::Matrix3d sensor_rotation(const mjData* d, const Rx60Ids& ids);

// The dead load below the sensor: its weight f_g and the position of its centre
// of mass in the sensor frame, S P_CMorg.
struct DeadLoad {
  double weight = 0;                         // N
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // m, sensor frame
};

// What the model says (for scoring only): subtree mass and centre of mass of the
// tool side.
DeadLoad true_dead_load(const mjModel* m, const mjData* d, const Rx60Ids& ids);

// Eq. 6.9 (the mean force norm over the calibration orientations) and eq. 6.10
// solved by least squares over all of them.
DeadLoad calibrate_dead_load(const std::vector<FtReading>& readings);

// Eqs. 6.7 and 6.8: the gravity reading predicted for a sensor orientation.
FtReading predict_gravity(const DeadLoad& load, const Eigen::Matrix3d& sensor_in_world, double g = 9.81);

}  // namespace oac::robot
