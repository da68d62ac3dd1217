#include "grasp/selection.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace oac::grasp {

const char* to_string(SelectionMethod m) { return choice_name(kSelectionMethodNames, m); }

namespace {
double rotation_angle(const Eigen::Matrix3d& r) {
  const double c = std::clamp((r.trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c);
}
}  // namespace

double orientation_distance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::Matrix3d relative = a.transpose() * b;
  // R Rz(pi) negates the first two columns.
  Eigen::Matrix3d turned = relative;
  turned.col(0) = -relative.col(0);
  turned.col(1) = -relative.col(1);
  return std::min(rotation_angle(relative), rotation_angle(turned));
}

bool near_duplicate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, const SelectionParams& p) {
  return (a.translation() - b.translation()).norm() < p.min_position_distance &&
         orientation_distance(a.linear(), b.linear()) < p.min_orientation_distance;
}

std::vector<std::size_t> rank_by_verticality(const std::vector<GraspHypothesis>& hypotheses) {
  std::vector<double> key(hypotheses.size());
  for (std::size_t i = 0; i < hypotheses.size(); ++i) key[i] = verticality(hypotheses[i]);
  std::vector<std::size_t> order(hypotheses.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] > key[b]; });
  return order;
}

std::vector<std::size_t> rank_hypotheses(std::vector<GraspHypothesis>& hypotheses, const SelectionParams& p,
                                         const std::vector<Eigen::Isometry3d>& avoid, bool set_scores) {
  if (set_scores)
    for (auto& h : hypotheses) h.score = verticality(h);
  std::vector<std::size_t> remaining = rank_by_verticality(hypotheses);
  if (p.method == SelectionMethod::verticality) return remaining;

  std::vector<std::size_t> order;
  order.reserve(remaining.size());
  bool first_pass = true;
  while (!remaining.empty()) {
    std::vector<Eigen::Isometry3d> taken;
    if (first_pass) taken = avoid;
    std::vector<std::size_t> skipped;
    for (std::size_t i : remaining) {
      const auto& pose = hypotheses[i].tcp;
      const bool duplicate =
          std::any_of(taken.begin(), taken.end(), [&](const Eigen::Isometry3d& t) { return near_duplicate(pose, t, p); });
      if (duplicate) {
        skipped.push_back(i);
      } else {
        order.push_back(i);
        taken.push_back(pose);
      }
    }
    // A later pass without `avoid` always takes its first element, so this ends.
    if (!first_pass && skipped.size() == remaining.size()) break;
    remaining = std::move(skipped);
    first_pass = false;
  }
  return order;
}

std::vector<std::size_t> select_hypotheses(std::vector<GraspHypothesis>& hypotheses, std::size_t count,
                                           const SelectionParams& p, const std::vector<Eigen::Isometry3d>& avoid) {
  const std::vector<std::size_t> ranked = rank_hypotheses(hypotheses, p, avoid);
  if (p.method == SelectionMethod::verticality) {
    return {ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(std::min(count, ranked.size()))};
  }
  std::vector<std::size_t> chosen;
  std::vector<Eigen::Isometry3d> taken = avoid;
  for (std::size_t i : ranked) {
    if (chosen.size() >= count) break;
    const auto& pose = hypotheses[i].tcp;
    if (std::any_of(taken.begin(), taken.end(), [&](const Eigen::Isometry3d& t) { return near_duplicate(pose, t, p); }))
      continue;
    chosen.push_back(i);
    taken.push_back(pose);
  }
  return chosen;
}

}  // namespace oac::grasp
