#pragma once
// The Staubli RX60 as the controllers see it: its joints, limits and speeds
// (Staubli manual D28045004E), the Craig DH table the MJCF is built from, and
// the ids of its parts in a compiled workcell.
#include <mujoco/mujoco.h>

#include <array>

namespace oac::robot {

using Joints = std::array<double, 6>;

constexpr double deg(double d) { return d * 3.14159265358979323846 / 180.0; }

// Craig (modified) DH: alpha_{i-1}, a_{i-1}, d_i, theta offset_i.
struct DhRow { double alpha, a, d, offset; };
constexpr std::array<DhRow, 6> kRx60Dh = {{
    {0.0, 0.0, 0.0, 0.0},
    {deg(-90), 0.0, 0.049, deg(-90)},
    {0.0, 0.290, 0.0, deg(-90)},
    {deg(-90), 0.0, 0.310, 0.0},
    {deg(90), 0.0, 0.0, 0.0},
    {deg(-90), 0.0, 0.0, deg(180)},
}};
constexpr double kBaseToJ2 = 0.341;        // m, base frame to DH frame 0
constexpr double kJ5ToFlange = 0.065;      // m

constexpr Joints kJointMin = {deg(-160), deg(-127.5), deg(-134.5), deg(-270), deg(-109.5), deg(-270)};
constexpr Joints kJointMax = {deg(160), deg(127.5), deg(134.5), deg(270), deg(120.5), deg(270)};
constexpr Joints kNominalSpeed = {deg(287), deg(287), deg(319), deg(410), deg(320), deg(700)};

// Home: elbow up, the gripper pointing straight down above the front of the
// workspace, out of the camera's view of most of the floor (thesis Fig. 5.9).
constexpr Joints kHome = {0.0, 0.0, deg(100), 0.0, deg(80), 0.0};

struct PG70 {
  static constexpr double max_jaw = 0.034;          // m per finger
  static constexpr double max_opening = 0.068;      // m
  static constexpr double jaw_speed = 0.083;        // m/s, per finger
  static constexpr double default_grip_force = 200; // N (Schunk: sum over both jaws)
};

// Ids of the robot's parts in one compiled model.
struct Rx60Ids {
  std::array<int, 6> qpos{}, dof{}, actuator{};
  int gripper_actuator = -1;
  int finger_pos_qpos = -1, finger_neg_qpos = -1;
  int finger_pos_dof = -1, finger_neg_dof = -1;
  int tcp_site = -1;
  int ft_site = -1;
  int ft_body = -1;                  // the tool-side body whose subtree is the dead load
  int ft_force_adr = -1, ft_torque_adr = -1;  // sensordata addresses
  // False for a tool without jaws (the poking finger): the jaw ids stay -1.
  bool has_gripper() const { return gripper_actuator >= 0; }
};
Rx60Ids find_rx60(const mjModel* m);

// Sets the arm (and the gripper opening) to a configuration with zero velocity
// and recomputes the derived quantities.
void set_configuration(const mjModel* m, mjData* d, const Rx60Ids& ids, const Joints& q, double jaw = PG70::max_jaw);

Joints arm_qpos(const mjData* d, const Rx60Ids& ids);
Joints arm_qvel(const mjData* d, const Rx60Ids& ids);

// Opening between the finger faces (m), from the jaw joint readings (0 without jaws).
double finger_distance(const mjData* d, const Rx60Ids& ids);

}  // namespace oac::robot
