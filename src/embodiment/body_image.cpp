#include "embodiment/body_image.hpp"

#include <algorithm>
#include <cmath>

namespace oac::embodiment {

namespace {

bool near_any(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& set, double radius) {
  const double r2 = radius * radius;
  return std::any_of(set.begin(), set.end(), [&](const Eigen::Vector3d& q) { return (p - q).squaredNorm() < r2; });
}

}  // namespace

int BodyImage::body_points() const {
  return static_cast<int>(
      std::count_if(points_.begin(), points_.end(), [&](const BodyPoint& b) { return b.confidence >= params_.threshold; }));
}

std::optional<Eigen::Vector3d> BodyImage::farthest_body_point() const {
  std::optional<Eigen::Vector3d> best;
  for (const auto& b : points_)
    if (b.confidence >= params_.threshold && (!best || b.in_tcp.norm() > best->norm())) best = b.in_tcp;
  return best;
}

std::vector<bool> BodyImage::label(const std::vector<Eigen::Vector3d>& primitives, const Eigen::Isometry3d& tcp) const {
  std::vector<Eigen::Vector3d> body;
  for (const auto& b : points_)
    if (b.confidence >= params_.threshold) body.push_back(b.in_tcp);
  const Eigen::Isometry3d to_tcp = tcp.inverse();
  std::vector<bool> out(primitives.size(), false);
  for (std::size_t i = 0; i < primitives.size(); ++i) out[i] = near_any(to_tcp * primitives[i], body, params_.match_radius);
  return out;
}

FrameUpdate BodyImage::update(const std::vector<Eigen::Vector3d>& primitives, const Eigen::Isometry3d& tcp,
                              const std::function<bool(const Eigen::Vector3d&)>& in_view) {
  FrameUpdate u;
  if (last_tcp_) {
    const Eigen::Isometry3d delta = last_tcp_->inverse() * tcp;
    u.evidence = delta.translation().norm() > params_.min_translation ||
                 Eigen::AngleAxisd(delta.linear()).angle() > params_.min_rotation;
  }
  if (u.evidence) {
    const Eigen::Isometry3d to_tcp = tcp.inverse();
    std::vector<Eigen::Vector3d> moving_in_tcp;  // primitives that did not stay put in the world
    for (const auto& p : primitives)
      if (!near_any(p, last_primitives_, params_.static_radius)) moving_in_tcp.push_back(to_tcp * p);
    std::vector<bool> explained(moving_in_tcp.size(), false);
    const double r2 = params_.match_radius * params_.match_radius;
    // The prediction before this frame's evidence: the body points as they were.
    {
      std::vector<Eigen::Vector3d> body_before;
      for (const auto& b : points_)
        if (b.confidence >= params_.threshold) body_before.push_back(b.in_tcp);
      for (const auto& q : moving_in_tcp) {
        if (q.norm() > params_.tcp_proximity && !near_any(q, body_before, params_.body_proximity)) continue;
        const bool predicted = near_any(q, body_before, params_.match_radius);
        ++u.moving_near_body;
        u.predicted += predicted;
        u.near_in_tcp.push_back(q);
        u.near_predicted.push_back(predicted);
      }
    }
    for (auto& b : points_) {
      if (!in_view(tcp * b.in_tcp)) continue;
      bool seen = false;
      for (std::size_t i = 0; i < moving_in_tcp.size(); ++i)
        if ((moving_in_tcp[i] - b.in_tcp).squaredNorm() < r2) seen = explained[i] = true;
      if (seen) {
        b.confidence = std::min(1.0, b.confidence + params_.gain);
        ++b.confirmations;
        ++u.confirmed;
      } else {
        b.confidence -= params_.loss;
        ++u.weakened;
      }
    }
    const auto before = points_.size();
    points_.erase(std::remove_if(points_.begin(), points_.end(), [](const BodyPoint& b) { return b.confidence <= 0; }),
                  points_.end());
    u.removed = static_cast<int>(before - points_.size());
    // New candidates: moving primitives nothing explains, proximate to the body.
    std::vector<Eigen::Vector3d> body;
    for (const auto& b : points_)
      if (b.confidence >= params_.threshold) body.push_back(b.in_tcp);
    for (std::size_t i = 0; i < moving_in_tcp.size(); ++i) {
      if (explained[i]) continue;
      const Eigen::Vector3d& q = moving_in_tcp[i];
      if (q.norm() > params_.tcp_proximity && !near_any(q, body, params_.body_proximity)) continue;
      bool close = false;
      for (const auto& b : points_) close = close || (b.in_tcp - q).squaredNorm() < r2;
      if (close) continue;
      points_.push_back({q, params_.gain, 1, frames_});
      ++u.added;
    }
  }
  last_primitives_ = primitives;
  last_tcp_ = tcp;
  ++frames_;
  u.body = label(primitives, tcp);
  return u;
}

std::vector<Eigen::Vector3d> held_tool_points(const BodyImage& body, int born_from, double gripper_reach) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& b : body.points())
    if (b.confidence >= body.params().threshold && b.born >= born_from && b.in_tcp.z() > kFingerHeightInTcp &&
        b.in_tcp.head<2>().norm() > gripper_reach)
      out.push_back(b.in_tcp);
  return out;
}

std::optional<Eigen::Vector3d> held_tool_end(const BodyImage& body, int born_from, double gripper_reach) {
  std::optional<Eigen::Vector3d> best;
  for (const auto& q : held_tool_points(body, born_from, gripper_reach))
    if (!best || q.head<2>().norm() > best->head<2>().norm()) best = q;
  return best;
}

}  // namespace oac::embodiment
