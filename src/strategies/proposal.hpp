#pragma once
// What a grasp strategy answers: a ranked list of grasps for the
// exploration cycle to check, plan and try, best first.
#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

#include "grasp/hypothesis.hpp"

namespace oac::strategies {

struct ProposedGrasp {
  // The TCP pose in the robot base frame: Z_TCP the approach direction (the
  // fingers point along it), X_TCP the axis the fingers close along.
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
  grasp::GraspType type = grasp::GraspType::closing;  // closing on the object, or opening inside it
  double opening = 0.068;                             // m, the finger distance before the grasp
  std::optional<double> approach_distance;            // m back along -Z_TCP (default: the scenario's)
  // What the collision check leaves out, because the fingers must touch it:
  // an object of `Proposal::perceived_objects` (-1: none), or the perceived
  // points within `target_radius` of a point (base frame).
  int target_object = -1;
  std::optional<Eigen::Vector3d> target_point;
  double target_radius = 0.05;                        // m
  double score = 0;                                   // the strategy's own score, recorded
  std::string label;                                  // the strategy's name for the grasp kind, recorded
  // Expectations of the grasp, for [A]'s early failure reasons and the brim
  // grasp's approach until touch (grasp::GraspHypothesis).
  bool pinch = false;
  bool side_contact_expected = false;
  bool approach_until_touch = false;
};

struct Proposal {
  std::vector<ProposedGrasp> grasps;  // ranked: the cycle tries them in this order
  // What the strategy perceived of the objects (base frame), which is the
  // planner's knowledge under `scene_knowledge: perceived` (thesis Fig. 5.7:
  // 3D primitives as small cubes). Optionally split per object, for
  // ProposedGrasp::target_object; then their union is `perceived_points`.
  std::vector<Eigen::Vector3d> perceived_points;
  std::vector<std::vector<Eigen::Vector3d>> perceived_objects;
};

// The exploration cycle's grasp hypothesis for a proposed grasp, and back
// (the grasp libraries make hypotheses).
grasp::GraspHypothesis to_hypothesis(const ProposedGrasp& g);
ProposedGrasp from_hypothesis(const grasp::GraspHypothesis& h);
std::vector<grasp::GraspHypothesis> to_hypotheses(const std::vector<ProposedGrasp>& grasps);

// Why a proposed grasp cannot be tried at all (empty: it can): a NaN or
// infinite number, a rotation that is not orthonormal with determinant 1,
// an opening outside the gripper's range, a TCP outside the robot's
// workspace. The cycle counts such a grasp as `invalid`.
std::string invalid_grasp_reason(const ProposedGrasp& g);

}  // namespace oac::strategies
