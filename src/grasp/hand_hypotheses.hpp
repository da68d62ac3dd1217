#pragma once
// Where the Karlsruhe hand starts a grasp: the hypotheses of Huebner et al.
// [C] §IV-B, the box-face grasps (the approach along a face's negative
// normal toward its centre, four hand rotations) less the faces that are
// occluded by another box or lie on the table, and the "spherical" baseline
// the paper compares them with (22,104 poses around the centre of mass at 10
// deg; D4.1.2 §3.2, Fig. 4: the boxes and their grasps). Geometry only:
// hand_evaluator.hpp runs the grasps (docs/boxes.md, "Hypotheses").
#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "grasp/box_decomposition.hpp"

namespace oac::grasp {

// A grasp hypothesis: the hand's approach direction (world, unit), the world
// direction of the GCP's y axis (the axis the fingers spread along; made
// perpendicular to the approach) and the point the GCP starts in front of.
struct GraspPose {
  Eigen::Vector3d approach = -Eigen::Vector3d::UnitZ();
  Eigen::Vector3d spread = Eigen::Vector3d::UnitY();
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
};

// A box face: centre, outward normal, and the two in-face axes.
struct BoxFace {
  int box = -1;        // index into the box list it came from
  int axis = 0;        // box axis the face is normal to
  int sign = 1;        // +1 or -1 along that axis
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d edge_u = Eigen::Vector3d::UnitX(), edge_v = Eigen::Vector3d::UnitY();
  Eigen::Vector2d half_size = Eigen::Vector2d::Zero();
};
std::vector<BoxFace> box_faces(const OrientedBox& box, int box_index = 0);

// Four grasps per face: approach along the negative normal, the fingers'
// spread axis along +u, +v, -u, -v (the hand rotated in four 90 degree steps).
std::vector<GraspPose> face_grasps(const BoxFace& face);

struct FaceFilter {
  // A face is occluded when its probe points (centre and four points half way
  // to its corners, `probe` outside the face) lie in another box grown by
  // `probe`, three of five or more.
  double probe = 0.01;
  // The table: faces whose normal points down (n_z < -cos 30 deg) with the
  // centre within `probe` of this height are on it. NaN: no table.
  double table_z = std::numeric_limits<double>::quiet_NaN();
};
struct FaceSelection {
  std::vector<BoxFace> graspable;
  int occluded = 0;
  int on_table = 0;
  int total = 0;
};
// Every face of the boxes less occluded and table faces ([C] §IV-B).
FaceSelection graspable_faces(const std::vector<OrientedBox>& boxes, const FaceFilter& filter);

// The spherical baseline ([C] §IV-B): GCP positions on a sphere around the
// centre of mass, approach toward it; polar angle in (0, 180) deg in
// `step_deg` steps plus the two poles, azimuth in [0, 360), and the hand
// rotation about the approach in [0, 360). 10 deg: (17 x 36 + 2) x 36 =
// 22,104, the paper's count. step_deg must divide 180.
std::vector<GraspPose> spherical_grasps(const Eigen::Vector3d& centre, double step_deg);
std::size_t spherical_grasp_count(double step_deg);

}  // namespace oac::grasp
