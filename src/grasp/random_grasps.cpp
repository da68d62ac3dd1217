#include "grasp/random_grasps.hpp"

#include <cmath>

namespace oac::grasp {

GraspHypothesis random_grasp(Rng& rng, const RandomGraspParams& p) {
  GraspHypothesis g;
  Eigen::Vector3d pos;
  for (int k = 0; k < 3; ++k) pos[k] = rng.uniform(p.box_min[k], p.box_max[k]);
  // Shoemake's uniform random unit quaternion.
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const Eigen::Quaterniond q(std::sqrt(u1) * std::cos(2 * M_PI * u3), std::sqrt(1 - u1) * std::sin(2 * M_PI * u2),
                             std::sqrt(1 - u1) * std::cos(2 * M_PI * u2), std::sqrt(u1) * std::sin(2 * M_PI * u3));
  g.tcp = Eigen::Isometry3d::Identity();
  g.tcp.linear() = q.normalized().toRotationMatrix();
  g.tcp.translation() = pos;
  g.type = rng.uniform() < p.closing_share ? GraspType::closing : GraspType::opening;
  g.initial_opening = g.type == GraspType::closing ? p.max_opening : 0.0;
  g.label = "random";
  return g;
}

}  // namespace oac::grasp
