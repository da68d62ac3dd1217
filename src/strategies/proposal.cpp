#include "strategies/proposal.hpp"

#include <cmath>

#include "core/text.hpp"
#include "sim/workcell.hpp"

namespace oac::strategies {

grasp::GraspHypothesis to_hypothesis(const ProposedGrasp& g) {
  grasp::GraspHypothesis h;
  h.tcp = g.tcp;
  h.type = g.type;
  h.initial_opening = g.opening;
  h.label = g.label;
  h.pinch = g.pinch;
  h.side_contact_expected = g.side_contact_expected;
  h.approach_until_touch = g.approach_until_touch;
  h.score = g.score;
  h.target_object = g.target_object;
  return h;
}

std::vector<grasp::GraspHypothesis> to_hypotheses(const std::vector<ProposedGrasp>& grasps) {
  std::vector<grasp::GraspHypothesis> out;
  out.reserve(grasps.size());
  for (const auto& g : grasps) out.push_back(to_hypothesis(g));
  return out;
}

ProposedGrasp from_hypothesis(const grasp::GraspHypothesis& h) {
  ProposedGrasp g;
  g.tcp = h.tcp;
  g.type = h.type;
  g.opening = h.initial_opening;
  g.label = h.label;
  g.pinch = h.pinch;
  g.side_contact_expected = h.side_contact_expected;
  g.approach_until_touch = h.approach_until_touch;
  g.score = h.score;
  g.target_object = h.target_object;
  return g;
}

namespace {

// The PG70's finger distance range: 0 to twice its jaw stroke (robot/rx60.hpp,
// PG70::max_jaw = 0.034 m per finger), with a little slack for rounding.
constexpr double kMaxOpening = 2 * 0.034 + 1e-4;
// How far outside the objects' workspace (sim::CellLayout) a TCP may be: an
// approach from above or from the side of an object at its edge.
constexpr double kWorkspaceMargin = 0.30;

}  // namespace

std::string invalid_grasp_reason(const ProposedGrasp& g) {
  const Eigen::Matrix4d& m = g.tcp.matrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      if (!std::isfinite(m(r, c))) return "the TCP pose has a number that is not finite";
  if (!std::isfinite(g.opening)) return "the opening is not finite";
  if (g.approach_distance && !std::isfinite(*g.approach_distance)) return "the approach distance is not finite";
  if (g.target_point && !g.target_point->allFinite()) return "the target point is not finite";
  if (!std::isfinite(g.score)) return "the score is not finite";
  const Eigen::Matrix3d R = g.tcp.linear();
  const double orthonormality = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthonormality > 1e-6)
    return "the rotation is not orthonormal (|R^T R - I| = " + num_text(orthonormality) + ")";
  if (R.determinant() < 0) return "the rotation is a reflection (det R = -1)";
  if (g.opening < 0 || g.opening > kMaxOpening)
    return "the opening " + num_text(g.opening) + " m is outside the PG70's range [0, " + num_text(kMaxOpening) + "] m";
  if (g.approach_distance && (*g.approach_distance < 0 || *g.approach_distance > 0.5))
    return "the approach distance " + num_text(*g.approach_distance) + " m is outside [0, 0.5] m";
  const Eigen::Vector3d p = g.tcp.translation();
  for (int k = 0; k < 3; ++k)
    if (p[k] < sim::CellLayout::workspace_min[k] - kWorkspaceMargin ||
        p[k] > sim::CellLayout::workspace_max[k] + kWorkspaceMargin)
      return "the TCP (" + num_text(p[0]) + ", " + num_text(p[1]) + ", " + num_text(p[2]) +
             ") m is outside the robot's workspace";
  return "";
}

}  // namespace oac::strategies
