#include "scoring/body_label_scoring.hpp"

#include <cmath>

namespace oac::scoring {

TrueOwner true_owner(const mjModel* m, const mjData* d, const Eigen::Vector3d& camera, const Eigen::Vector3d& p,
                     const std::vector<int>& object_body, int robot_root) {
  const Eigen::Vector3d axis = (p - camera).normalized();
  Eigen::Vector3d u = axis.cross(Eigen::Vector3d::UnitZ());
  if (u.norm() < 1e-6) u = Eigen::Vector3d::UnitX();
  u.normalize();
  const Eigen::Vector3d v = axis.cross(u);
  const double depth = (p - camera).norm();
  int best_geom = -1;
  double best = 0.02;
  for (const Eigen::Vector3d& offset : {Eigen::Vector3d::Zero().eval(), (0.003 * u).eval(), (-0.003 * u).eval(),
                                        (0.003 * v).eval(), (-0.003 * v).eval()}) {
    const Eigen::Vector3d dir = (p + offset - camera).normalized();
    int geom = -1;
    const double hit = mj_ray(m, d, camera.data(), dir.data(), nullptr, 1, -1, &geom, nullptr);
    if (geom < 0 || hit < 0) continue;
    if (std::abs(hit - depth) < best) best = std::abs(hit - depth), best_geom = geom;
  }
  if (best_geom < 0) return {};
  const int body = m->geom_bodyid[best_geom];
  for (std::size_t k = 0; k < object_body.size(); ++k)
    for (int b = body; b > 0; b = m->body_parentid[b])
      if (b == object_body[k]) return {TrueOwner::Kind::object, static_cast<int>(k)};
  if (m->body_rootid[body] == robot_root && body != 0) return {TrueOwner::Kind::robot};
  return {TrueOwner::Kind::other};
}

BodyLabelScore score_body_labels(const mjModel* m, const mjData* d, const Eigen::Vector3d& camera,
                                 const std::vector<Eigen::Vector3d>& points, const std::vector<bool>& is_body,
                                 const Eigen::Isometry3d& tcp, const ScoredScene& scene) {
  BodyLabelScore s;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool body = is_body[i];
    const TrueOwner owner = true_owner(m, d, camera, points[i], scene.object_body, scene.robot_root);
    if (owner.kind == TrueOwner::Kind::nothing) continue;
    if (owner.kind == TrueOwner::Kind::robot) {
      if ((tcp.inverse() * points[i]).norm() < scene.gripper_radius) s.robot++, s.robot_body += body;
      continue;
    }
    const int object = owner.kind == TrueOwner::Kind::object ? owner.object : -1;
    if (object >= 0 && object == scene.tool) {
      s.tool++, s.tool_body += body;
    } else {
      s.world++, s.world_body += body;
      if (object >= 0 && object == scene.drifting) s.drifting++, s.drifting_body += body;
    }
  }
  return s;
}

}  // namespace oac::scoring
