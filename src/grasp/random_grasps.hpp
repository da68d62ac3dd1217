#pragma once
// The random-grasp baseline of thesis §7.2: random TCP positions inside the box
// X[200,700] Y[-700,700] Z[-300,0] mm of the robot frame (our base frame: the
// same numbers), random orientation, random type with most grasps closing.
#include <vector>

#include "core/rng.hpp"
#include "grasp/hypothesis.hpp"

namespace oac::grasp {

struct RandomGraspParams {
  Eigen::Vector3d box_min{0.200, -0.700, -0.300};   // m
  Eigen::Vector3d box_max{0.700, 0.700, 0.000};     // m
  double closing_share = 0.8;                       // "majority of grasps is performed by closing fingers"
  double max_opening = 0.068;                       // m
};

// One random hypothesis; orientation uniform on SO(3).
GraspHypothesis random_grasp(Rng& rng, const RandomGraspParams& p = {});

}  // namespace oac::grasp
