#pragma once
// A grasp hypothesis: where the TCP should be and what the fingers do there.
// Strategies (random, the reflex's EGAs, brim, box grasps) all produce these,
// and the exploration cycle ranks, filters and executes them.
#include <Eigen/Geometry>

#include <array>
#include <string>
#include <vector>

#include "core/choices.hpp"

namespace oac::grasp {

// Closing: the fingers start open and close on the object (EGA 1, 3, 4 of the
// thesis). Opening: they start closed inside a concavity and open against it
// (EGA 2).
enum class GraspType { closing, opening };
inline constexpr std::array<Choice<GraspType>, 2> kGraspTypeNames{
    {{"closing", GraspType::closing}, {"opening", GraspType::opening}}};
const char* to_string(GraspType t);

struct GraspHypothesis {
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();  // TCP pose in the robot base frame
  GraspType type = GraspType::closing;
  double initial_opening = 0.068;   // m, finger distance before the grasp
  std::string label;                // "random", "EGA1", ...
  bool pinch = false;               // a narrow pinch is expected ([A]: EGA1, EGA3), for R_ft
  // The fingers' sides should touch the object once the gripper is positioned
  // and opened ([A] §5, EGA4): with side tactile arrays, no contact there is R_fc.
  bool side_contact_expected = false;
  // The straight approach stops where the F/T sensor first feels a touch, and
  // the grasp is made there, backed off a little ([B] §3.2: the depth "can be
  // chosen according to the requirements of the scene"; the brim grasp).
  bool approach_until_touch = false;
  double score = 0;                 // ranking score, higher first
  // Which perceived object the grasp is for (the strategy's numbering), -1:
  // none. With per-object knowledge the planner leaves that object's own
  // points out of this grasp's collision checks (the fingers must touch it).
  int target_object = -1;
};

// Thesis §7 ranking: verticality R_S = Z_TCP . -Z_W with Z_W = (0, 0, -1)^T.
// Taken literally that ranks fingers pointing up highest; the text says the
// grasps with the fingers pointing vertically down rank highest, so we read it
// as R_S = Z_TCP . Z_W (docs/results.md).
double verticality(const GraspHypothesis& g);

}  // namespace oac::grasp
