// The box-face and spherical grasp hypotheses of Huebner et al. [C] §IV-B
// (hand_hypotheses.hpp).
#include "grasp/hand_hypotheses.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>

namespace oac::grasp {

std::vector<BoxFace> box_faces(const OrientedBox& box, int box_index) {
  std::vector<BoxFace> faces;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {1, -1}) {
      BoxFace f;
      f.box = box_index;
      f.axis = axis;
      f.sign = sign;
      f.normal = sign * box.rotation.col(axis);
      f.centre = box.center + box.half_extents(axis) * f.normal;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      f.edge_u = box.rotation.col(u);
      f.edge_v = box.rotation.col(v);
      f.half_size = Eigen::Vector2d(box.half_extents(u), box.half_extents(v));
      faces.push_back(f);
    }
  return faces;
}

std::vector<GraspPose> face_grasps(const BoxFace& face) {
  std::vector<GraspPose> out;
  for (const Eigen::Vector3d& s : {face.edge_u, face.edge_v, Eigen::Vector3d(-face.edge_u), Eigen::Vector3d(-face.edge_v)}) {
    GraspPose p;
    p.approach = -face.normal;
    p.spread = s;
    p.target = face.centre;
    out.push_back(p);
  }
  return out;
}

FaceSelection graspable_faces(const std::vector<OrientedBox>& boxes, const FaceFilter& filter) {
  FaceSelection sel;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    for (const auto& face : box_faces(boxes[b], static_cast<int>(b))) {
      ++sel.total;
      if (!std::isnan(filter.table_z) && face.normal.z() < -std::cos(M_PI / 6) &&
          face.centre.z() < filter.table_z + filter.probe) {
        ++sel.on_table;
        continue;
      }
      int inside = 0;
      for (const auto& [du, dv] : std::array<std::pair<double, double>, 5>{{{0, 0}, {0.5, 0.5}, {0.5, -0.5}, {-0.5, 0.5}, {-0.5, -0.5}}}) {
        const Eigen::Vector3d probe = face.centre + du * face.half_size.x() * face.edge_u + dv * face.half_size.y() * face.edge_v +
                                      filter.probe * face.normal;
        for (std::size_t o = 0; o < boxes.size(); ++o) {
          if (o == b) continue;
          const Eigen::Vector3d local = boxes[o].to_local(probe);
          if ((local.cwiseAbs() - boxes[o].half_extents).maxCoeff() <= filter.probe) {
            ++inside;
            break;
          }
        }
      }
      if (inside >= 3) {
        ++sel.occluded;
        continue;
      }
      sel.graspable.push_back(face);
    }
  }
  return sel;
}

std::size_t spherical_grasp_count(double step_deg) {
  const int steps = static_cast<int>(std::lround(180.0 / step_deg));
  if (steps < 1 || std::abs(steps * step_deg - 180.0) > 1e-9) throw std::invalid_argument("spherical grasps: the step must divide 180 deg");
  const std::size_t around = static_cast<std::size_t>(2 * steps);
  return (static_cast<std::size_t>(steps - 1) * around + 2) * around;
}

std::vector<GraspPose> spherical_grasps(const Eigen::Vector3d& centre, double step_deg) {
  const int steps = static_cast<int>(std::lround(180.0 / step_deg));
  spherical_grasp_count(step_deg);  // validates the step
  const double step = step_deg * M_PI / 180.0;
  std::vector<Eigen::Vector3d> directions;  // from the centre out to the GCP's start
  directions.push_back(Eigen::Vector3d::UnitZ());
  for (int i = 1; i < steps; ++i)
    for (int k = 0; k < 2 * steps; ++k) {
      const double polar = i * step, az = k * step;
      directions.emplace_back(std::sin(polar) * std::cos(az), std::sin(polar) * std::sin(az), std::cos(polar));
    }
  directions.push_back(-Eigen::Vector3d::UnitZ());
  std::vector<GraspPose> out;
  out.reserve(directions.size() * static_cast<std::size_t>(2 * steps));
  for (const auto& dir : directions) {
    const Eigen::Vector3d approach = -dir;
    // A reference spread axis perpendicular to the approach, then turned about it.
    Eigen::Vector3d ref = approach.cross(Eigen::Vector3d::UnitZ());
    if (ref.norm() < 1e-9) ref = Eigen::Vector3d::UnitY();
    ref.normalize();
    const Eigen::Vector3d ref2 = approach.cross(ref);
    for (int k = 0; k < 2 * steps; ++k) {
      const double a = k * step;
      GraspPose p;
      p.approach = approach;
      p.spread = std::cos(a) * ref + std::sin(a) * ref2;
      p.target = centre;
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace oac::grasp
