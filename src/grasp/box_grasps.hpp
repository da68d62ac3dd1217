#pragma once
// Box-face grasps for a two-finger parallel gripper ([C] §IV-B, adapted to the
// PG70; docs/boxes.md, "box_grasp"). On every leaf box of a decomposition,
// every face that is graspable: not touching the table (a face pointing into
// it, or lying on it) and not touching another leaf box. The approach is the
// negative face normal ([C]: "the approach vector is the negative face
// normal"); the fingers close across one of the box's two other extents, if
// it fits the gripper's opening. [C] tries four hand rotations per face for
// its asymmetric five-finger hand and notes that two suffice for a symmetric
// gripper: the PG70 is symmetric, so one hypothesis per face and closing axis
// (the 180-degree turn is the planner's, which tries both).
#include <vector>

#include "grasp/box_decomposition.hpp"
#include "grasp/hypothesis.hpp"
#include "vision/point_segmentation.hpp"

namespace oac::grasp {

struct BoxGraspParams {
  // The PG70 (mjcf/grippers/pg70.xml): 68 mm opening, fingers 60 mm long,
  // 30 mm wide, 20 mm thick, the TCP 18 mm back from the finger ends.
  double max_opening = 0.068;
  double finger_length = 0.060;
  double finger_width = 0.030;
  double finger_thickness = 0.020;
  double tcp_to_tip = 0.018;
  // The box extent the fingers close across plus this must fit the opening
  // (ours: the jaws' clearance; dense stereo makes boxes wider, not narrower:
  // a 50 mm tea box is seen 56-58 mm wide, docs/boxes.md).
  double opening_margin = 0.005;
  // How deep the finger ends go past the face: this share of the box's depth
  // along the approach, at most `max_tip_depth` (ours: deep enough for a
  // stable pinch, clear of the far side).
  double tip_depth_share = 0.6;
  double max_tip_depth = 0.045;
  // Face tests against the fitted table plane: a face whose outward normal
  // has an up component below `max_down` points into the table; a face whose
  // centre lies lower than `touch_distance` above the table lies on it.
  double max_down = -0.5;
  double touch_distance = 0.015;
  // Every corner of the open fingers must stay this high above the table.
  double finger_clearance = 0.005;
  // A face is touching another leaf box when the point this far out of its
  // centre lies inside that box.
  double neighbour_probe = 0.010;
  int max_points_in_fingers = 2;  // stereo noise
};

struct BoxFaceGrasp {
  GraspHypothesis grasp;
  int leaf = -1;                  // node index in the tree (0: the root box)
  int face_axis = 0, face_sign = 1;  // the face normal is face_sign * box axis face_axis
  int closing_axis = 0;           // the box axis the fingers close across
  double width = 0;               // m: the box extent across the fingers
};

// Why faces and closing axes were left out, for the record.
struct BoxGraspCounts {
  int faces = 0, faces_into_table = 0, faces_on_table = 0, faces_touching_box = 0;
  int closings = 0, too_wide = 0, fingers_below_table = 0, fingers_in_object = 0, hypotheses = 0;
};

// The hypotheses of one object's box tree, unranked (score 0), labelled
// "box": on the faces of the root box ([C] §IV-B grasps the root box first)
// and, when it was split, of every leaf. `table` is the fitted support plane
// (normal up). With `object_points` (the object's cloud), a closing whose
// open fingers would start inside more than `max_points_in_fingers` of them
// is left out: a leaf box can be narrower than the object around it (a slab
// of a partly seen top face), and its grasp would land the fingers on the
// object.
std::vector<BoxFaceGrasp> box_face_grasps(const BoxTree& tree, const vision::Plane& table,
                                          const BoxGraspParams& params = {}, BoxGraspCounts* counts = nullptr,
                                          const std::vector<Eigen::Vector3d>* object_points = nullptr);

// The ranking of box_grasp (docs/boxes.md): verticality first (the thesis's
// R_S, fingers pointing down highest: the most robust direction for a
// parallel gripper on objects lying on a table, and the reflex's own ranking,
// so the comparison isolates the hypotheses), then the bigger box ([C] §V,
// "grasp the biggest box ... to stably move the object"):
// score = R_S + 0.1 * V(box) / V(largest box of the object).
void rank_box_grasps(std::vector<BoxFaceGrasp>& grasps, const BoxTree& tree);

}  // namespace oac::grasp
