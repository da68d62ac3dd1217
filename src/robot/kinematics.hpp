#pragma once
// Forward and closed-form inverse kinematics of the Staubli RX60 (thesis
// §5.2: "a closed form Pieper's solution is available for Staubli RX60"),
// from the Craig DH table of rx60.hpp, so that it agrees with the MJCF built
// from the same table. All poses are in the robot base frame, which is the
// MuJoCo world frame.
//
// The RX60 has a spherical wrist (the J4, J5, J6 axes meet at the wrist
// centre, 65 mm behind the flange), so the wrist centre fixes J1-J3 and the
// orientation then fixes J4-J6. A pose has up to 8 solutions: shoulder front
// or back, elbow up or down, wrist positive or negative.
#include <Eigen/Geometry>

#include <optional>
#include <vector>

#include "robot/rx60.hpp"

namespace oac::robot {

// --- Forward kinematics ------------------------------------------------------

// Flange frame (the site `rx60_flange`): 65 mm beyond the wrist centre along
// the J6 axis, Z pointing away from the arm.
Eigen::Isometry3d fk_flange(const Joints& q);

// Flange to TCP of the default tool chain: a pure 0.205 m along the flange Z
// axis. It is the sum of the mounted parts in mjcf/: the FTACL 50-80 sensor
// with its adapter puts the gripper mount 0.070 m beyond the flange
// (sensors/ftacl50-80.xml: tool-side half at 0.030 m, mount 0.040 m further),
// and the PG70's TCP site lies 0.135 m beyond its mount (grippers/pg70.xml:
// 18 mm inside the 60 mm fingers, thesis Fig. 5.2). No rotation: the TCP axes
// are the flange axes.
Eigen::Isometry3d default_tool();

// Flange to TCP of the poking finger (bundle rx60_poking_finger): the F/T
// sensor's 0.070 m and the finger's 0.100 m to the centre of its tip
// (grippers/poking_finger.xml), no rotation.
Eigen::Isometry3d poking_finger_tool();

// TCP frame (the site `tcp`) for a tool given as the flange-to-TCP transform.
Eigen::Isometry3d fk_tcp(const Joints& q, const Eigen::Isometry3d& flange_to_tcp = default_tool());

// Geometric Jacobian of the flange (rows: linear velocity of the flange
// origin, then angular velocity, both in the base frame).
Eigen::Matrix<double, 6, 6> jacobian_flange(const Joints& q);

// --- Branch labels -----------------------------------------------------------

// Shoulder: `front` when the wrist centre lies on the side J1 faces (the
// arm's plane coordinate X > 0, home's branch), `back` when the arm reaches
// over its own base. Elbow: `up` when the elbow lies above the line from the
// J2 axis to the wrist centre, seen in the arm's plane with the wrist centre
// in front (thesis Fig. 5.9); for a front shoulder that is q3 > 0. Wrist:
// the sign of q5 (the wrist flip).
enum class Shoulder { front, back };
enum class Elbow { up, down };
enum class Wrist { positive, negative };

struct Branch {
  Shoulder shoulder = Shoulder::front;
  Elbow elbow = Elbow::up;
  Wrist wrist = Wrist::positive;
  bool operator==(const Branch&) const = default;
};

// Labels of any configuration (not only those from the IK). On a singular
// boundary (wrist centre in the J1-J2 plane, stretched elbow, q5 = 0) the
// two branches meet and the label falls on front / up / positive (up to
// rounding of the angles).
Branch branch_of(const Joints& q);
bool elbow_up(const Joints& q);

// --- Inverse kinematics ------------------------------------------------------

// Every solution inside the joint limits, at most 8, one per branch, in the
// canonical range: every angle in (-pi, pi]. J4 and J6 (+-270 deg) also admit
// the same angle +-2 pi; those are not included here (see turn_equivalents).
// Singular poses give fewer, never NaN: on the wrist singularity (q5 = 0) only
// q4 + q6 is determined, and q4 is set to `singular_q4` (pass the current q4
// to keep the wrist still) with the rest put into q6; where two branches
// coincide (wrist centre on the J1-J2 plane, elbow stretched) one is returned.
// An unreachable pose gives an empty list.
std::vector<Joints> ik_flange(const Eigen::Isometry3d& flange_pose, double singular_q4 = 0.0);

// Same for a TCP pose and a tool (flange-to-TCP transform).
std::vector<Joints> ik_tcp(const Eigen::Isometry3d& tcp_pose, const Eigen::Isometry3d& flange_to_tcp = default_tool(),
                           double singular_q4 = 0.0);

// One solution with its labels. `turned` marks a solution of the TCP pose
// turned by 180 deg about its Z axis (the parallel gripper's symmetry).
struct IkSolution {
  Joints q{};
  Branch branch;
  bool turned = false;
};

// The parallel gripper grasps the same way when turned by 180 deg about Z_TCP
// (thesis §5.2), so this solves both tcp_pose and tcp_pose * RotZ(pi): up to
// 16 configurations, those of tcp_pose first.
std::vector<Joints> ik_tcp_symmetric(const Eigen::Isometry3d& tcp_pose,
                                     const Eigen::Isometry3d& flange_to_tcp = default_tool(), double singular_q4 = 0.0);
std::vector<IkSolution> ik_tcp_symmetric_labelled(const Eigen::Isometry3d& tcp_pose,
                                                  const Eigen::Isometry3d& flange_to_tcp = default_tool(),
                                                  double singular_q4 = 0.0);

// q and its copies with q4 and/or q6 shifted by +-2 pi that stay inside the
// limits (q first): 1 to 4 configurations with the same flange pose. A
// planner uses them to find the variant nearest to where the wrist is.
std::vector<Joints> turn_equivalents(const Joints& q);
std::vector<Joints> with_turn_equivalents(const std::vector<Joints>& solutions);

// Damped least squares (Levenberg-Marquardt) on the flange pose from `seed`,
// ignoring joint limits; the result has every angle wrapped to (-pi, pi].
// Empty when it does not converge to within 1e-12 m / 1e-12 rad. A reference
// for testing the closed form: some 10 times slower, and one solution per seed.
std::optional<Joints> ik_numeric(const Eigen::Isometry3d& flange_pose, const Joints& seed, int max_iterations = 200);

// --- Choosing a configuration ------------------------------------------------

bool within_limits(const Joints& q, double tolerance = 0.0);

// Speed-weighted joint distance sqrt(sum((a_i - b_i) / v_i)^2) in seconds, v_i
// the nominal joint speeds: roughly how long the move takes, so "closest to
// home" means "reached fastest" (thesis §5.2).
double joint_distance(const Joints& a, const Joints& b);

// The candidate with the smallest joint_distance to `reference`; on a tie
// (within 1e-12 s) an elbow-up one (thesis §5.2 favours elbow up), then the
// first. Empty for no candidates.
std::optional<Joints> choose_closest(const std::vector<Joints>& candidates, const Joints& reference);

// Angle wrapped to (-pi, pi].
double wrap_angle(double a);

}  // namespace oac::robot
