#include "grasp/box_grasps.hpp"

#include <algorithm>
#include <cmath>

namespace oac::grasp {

namespace {

// The eight corners of both open fingers, in the TCP frame: X joins the
// fingers, Z points along them to their ends (tcp_to_tip ahead of the TCP).
std::vector<Eigen::Vector3d> finger_corners(const BoxGraspParams& p, double opening) {
  std::vector<Eigen::Vector3d> out;
  for (int side : {-1, 1})
    for (double x : {opening / 2, opening / 2 + p.finger_thickness})
      for (double y : {-p.finger_width / 2, p.finger_width / 2})
        for (double z : {p.tcp_to_tip, p.tcp_to_tip - p.finger_length}) out.push_back({side * x, y, z});
  return out;
}

}  // namespace

std::vector<BoxFaceGrasp> box_face_grasps(const BoxTree& tree, const vision::Plane& table, const BoxGraspParams& params,
                                          BoxGraspCounts* counts, const std::vector<Eigen::Vector3d>* object_points) {
  BoxGraspCounts local;
  BoxGraspCounts& c = counts ? *counts : local;
  std::vector<BoxFaceGrasp> out;
  const auto leaves = tree.leaves();
  const Eigen::Vector3d up = table.normal;
  const double opening = params.max_opening;
  const auto corners = finger_corners(params, opening);
  // Points inside either open finger (TCP frame boxes).
  auto points_in_fingers = [&](const Eigen::Isometry3d& tcp) {
    if (!object_points) return 0;
    const Eigen::Isometry3d inv = tcp.inverse();
    int n = 0;
    for (const auto& p : *object_points) {
      const Eigen::Vector3d q = inv * p;
      if (std::abs(q.x()) >= opening / 2 && std::abs(q.x()) <= opening / 2 + params.finger_thickness &&
          std::abs(q.y()) <= params.finger_width / 2 && q.z() <= params.tcp_to_tip &&
          q.z() >= params.tcp_to_tip - params.finger_length)
        ++n;
    }
    return n;
  };
  std::vector<int> boxes = leaves;
  if (!tree.nodes.empty() && tree.nodes[0].split) boxes.insert(boxes.begin(), 0);
  for (int leaf : boxes) {
    const OrientedBox& box = tree.nodes[static_cast<std::size_t>(leaf)].box;
    for (int axis = 0; axis < 3; ++axis)
      for (int sign : {1, -1}) {
        ++c.faces;
        const Eigen::Vector3d n = sign * box.rotation.col(axis);
        const Eigen::Vector3d centre = box.center + n * box.half_extents[axis];
        if (n.dot(up) < params.max_down) {
          ++c.faces_into_table;
          continue;
        }
        if (table.signed_distance(centre) < params.touch_distance) {
          ++c.faces_on_table;
          continue;
        }
        const Eigen::Vector3d probe = centre + params.neighbour_probe * n;
        bool touching = false;
        for (int other : leaves)
          if (leaf != 0 && other != leaf && tree.nodes[static_cast<std::size_t>(other)].box.contains(probe, 1e-6)) touching = true;
        if (touching) {
          ++c.faces_touching_box;
          continue;
        }
        const double depth = 2 * box.half_extents[axis];
        const double tip_depth = std::min(params.tip_depth_share * depth, params.max_tip_depth);
        for (int closing = 0; closing < 3; ++closing) {
          if (closing == axis) continue;
          ++c.closings;
          const double width = 2 * box.half_extents[closing];
          if (width + params.opening_margin > opening) {
            ++c.too_wide;
            continue;
          }
          Eigen::Matrix3d R;
          R.col(2) = -n;
          R.col(0) = box.rotation.col(closing);
          R.col(1) = R.col(2).cross(R.col(0));
          GraspHypothesis g;
          g.tcp = Eigen::Isometry3d::Identity();
          g.tcp.linear() = R;
          g.tcp.translation() = centre - n * (tip_depth - params.tcp_to_tip);
          bool below = false;
          for (const auto& k : corners)
            if (table.signed_distance(g.tcp * k) < params.finger_clearance) below = true;
          if (below) {
            ++c.fingers_below_table;
            continue;
          }
          if (points_in_fingers(g.tcp) > params.max_points_in_fingers) {
            ++c.fingers_in_object;
            continue;
          }
          g.type = GraspType::closing;
          g.initial_opening = opening;
          g.label = "box";
          g.pinch = false;
          BoxFaceGrasp b;
          b.grasp = g;
          b.leaf = leaf;
          b.face_axis = axis;
          b.face_sign = sign;
          b.closing_axis = closing;
          b.width = width;
          out.push_back(b);
          ++c.hypotheses;
        }
      }
  }
  return out;
}

void rank_box_grasps(std::vector<BoxFaceGrasp>& grasps, const BoxTree& tree) {
  double largest = 0;
  for (const auto& b : grasps) largest = std::max(largest, tree.nodes[static_cast<std::size_t>(b.leaf)].box.volume());
  for (auto& b : grasps) {
    const double v = tree.nodes[static_cast<std::size_t>(b.leaf)].box.volume();
    b.grasp.score = verticality(b.grasp) + 0.1 * (largest > 0 ? v / largest : 0);
  }
  std::stable_sort(grasps.begin(), grasps.end(),
                   [](const BoxFaceGrasp& a, const BoxFaceGrasp& b) { return a.grasp.score > b.grasp.score; });
}

}  // namespace oac::grasp
