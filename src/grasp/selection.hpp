#pragma once
// Ranking and choosing the hypotheses an exploration cycle tries (thesis §5.2,
// §7). "verticality": the thesis's ranking (fingers pointing down first).
// "diverse": the same ranking, but a hypothesis close in position and
// orientation to one ranked before it, or to one already tried, goes behind
// all the distinct ones: thesis §7.3 names repeated near-identical attempts as
// the main failure of the verticality ranking and asks for diversity.
// Deterministic: ties keep the input order.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "core/choices.hpp"
#include "grasp/hypothesis.hpp"

namespace oac::grasp {

enum class SelectionMethod { verticality, diverse };
inline constexpr std::array<Choice<SelectionMethod>, 2> kSelectionMethodNames{
    {{"verticality", SelectionMethod::verticality}, {"diverse", SelectionMethod::diverse}}};
const char* to_string(SelectionMethod m);

struct SelectionParams {
  SelectionMethod method = SelectionMethod::verticality;
  // Two grasps are near-duplicates when both their TCP positions are within
  // min_position_distance and their orientations within
  // min_orientation_distance (the rotation angle between the frames, the
  // gripper's 180 deg turn about Z_TCP counting as the same grasp). Ours:
  // 30 mm (1.5 finger widths) and 20 deg.
  double min_position_distance = 0.030;      // m
  double min_orientation_distance = 0.349;   // rad (20 deg)
};

// Rotation angle (rad, [0, pi]) between two TCP orientations, the smaller of
// R_a^T R_b and R_a^T R_b Rz(pi) (thesis §5.2: the gripper is symmetric).
double orientation_distance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

bool near_duplicate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, const SelectionParams& p = {});

// Indices of `hypotheses` by decreasing verticality (stable).
std::vector<std::size_t> rank_by_verticality(const std::vector<GraspHypothesis>& hypotheses);

// The order in which to try the hypotheses (all of them; the cycle takes them
// top-down and skips unreachable ones, thesis §5.2).
// - verticality: rank_by_verticality.
// - diverse: greedy over the verticality ranking. Pass 1 takes a hypothesis
//   unless it is a near-duplicate of one taken before in this pass or of a
//   pose in `avoid` (attempts already made, e.g. the failed ones of earlier
//   cycles); the hypotheses it skipped follow, ordered by the same rule
//   again (pass 2 among themselves, and so on), so the list stays complete.
// Sets each hypothesis's score to its verticality when set_scores.
std::vector<std::size_t> rank_hypotheses(std::vector<GraspHypothesis>& hypotheses, const SelectionParams& p = {},
                                         const std::vector<Eigen::Isometry3d>& avoid = {}, bool set_scores = true);

// The first `count` of rank_hypotheses that are not near-duplicates of one
// another or of `avoid` (diverse) or simply the first `count` (verticality).
std::vector<std::size_t> select_hypotheses(std::vector<GraspHypothesis>& hypotheses, std::size_t count,
                                           const SelectionParams& p = {},
                                           const std::vector<Eigen::Isometry3d>& avoid = {});

}  // namespace oac::grasp
