#include "embodiment/novelty.hpp"

#include <algorithm>

namespace oac::embodiment {

void NoveltyDetector::observe(const std::vector<Eigen::Vector3d>& primitives, const std::vector<bool>& is_body,
                              const Eigen::Isometry3d& tcp, const BodyImage& body) {
  const BodyImageParams& bp = body.params();
  std::vector<Eigen::Vector3d> body_now;
  for (const auto& b : body.points())
    if (b.confidence >= bp.threshold) body_now.push_back(tcp * b.in_tcp);
  const double table_objects_top = table_z_ + params_.max_height;
  const double known2 = params_.known_radius * params_.known_radius;
  last_new_.clear();
  last_new_positions_.clear();
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    const Eigen::Vector3d& p = primitives[i];
    if (is_body[i]) continue;
    if (p.z() > table_objects_top) continue;
    if ((p - tcp.translation()).norm() < bp.tcp_proximity) continue;
    const bool near_body = std::any_of(body_now.begin(), body_now.end(),
                                       [&](const Eigen::Vector3d& b) { return (b - p).norm() < bp.body_proximity; });
    if (near_body) continue;
    const bool known =
        std::any_of(seen_.begin(), seen_.end(), [&](const Eigen::Vector3d& w) { return (w - p).squaredNorm() < known2; });
    if (known) continue;
    last_new_.push_back(static_cast<int>(i));
    last_new_positions_.push_back(p);
  }
  for (std::size_t i = 0; i < primitives.size(); ++i)
    if (!is_body[i]) seen_.push_back(primitives[i]);
}

NovelGroup NoveltyDetector::largest_new_group() const {
  const std::vector<Eigen::Vector3d>& at = last_new_positions_;
  const std::size_t n = at.size();
  const double linked2 = params_.group_radius * params_.group_radius;
  std::vector<int> group(n, -1);
  int groups = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (group[i] >= 0) continue;
    std::vector<std::size_t> stack{i};
    group[i] = groups;
    while (!stack.empty()) {
      const std::size_t a = stack.back();
      stack.pop_back();
      for (std::size_t b = 0; b < n; ++b)
        if (group[b] < 0 && (at[a] - at[b]).squaredNorm() < linked2) group[b] = groups, stack.push_back(b);
    }
    ++groups;
  }
  std::vector<int> count(groups, 0);
  for (int g : group) ++count[g];
  NovelGroup out;
  const auto best = std::max_element(count.begin(), count.end());
  if (best == count.end()) return out;
  const int g = static_cast<int>(best - count.begin());
  for (std::size_t i = 0; i < n; ++i)
    if (group[i] == g) out.centre += at[i], out.members.push_back(last_new_[i]);
  out.centre /= *best;
  return out;
}

}  // namespace oac::embodiment
