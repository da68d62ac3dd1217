#include "learning/control.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace oac::learning {

namespace {

Path from_points(std::string name, std::vector<Vec2> points) {
  Path p{std::move(name), std::move(points), 0};
  for (std::size_t i = 1; i < p.points.size(); ++i) p.length += (p.points[i] - p.points[i - 1]).norm();
  return p;
}

// Closest point on the polyline: (arc length, distance).
std::pair<double, double> closest(const Path& path, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity(), at = 0, run = 0;
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    const Vec2 a = path.points[i - 1], ab = path.points[i] - a;
    const double len = ab.norm();
    const double t = std::clamp((p - a).dot(ab) / (len * len), 0.0, 1.0);
    const double d = (a + t * ab - p).norm();
    if (d < best) { best = d; at = run + t * len; }
    run += len;
  }
  return {at, best};
}

}  // namespace

Vec2 Path::at(double t) const {
  t = std::clamp(t, 0.0, length);
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double len = (points[i] - points[i - 1]).norm();
    if (t <= len) return points[i - 1] + (points[i] - points[i - 1]) * (len > 0 ? t / len : 0.0);
    t -= len;
  }
  return points.back();
}

double Path::progress(const Vec2& p) const { return closest(*this, p).first; }
double Path::distance(const Vec2& p) const { return closest(*this, p).second; }

const std::vector<std::string>& path_names() {
  static const std::vector<std::string> names{"line", "arc", "s_curve"};
  return names;
}

Path make_path(const std::string& name) {
  std::vector<Vec2> pts;
  constexpr int n = 120;
  if (name == "line") {
    for (int i = 0; i <= n; ++i) pts.emplace_back(-0.15 + 0.30 * i / n, 0.0);
  } else if (name == "arc") {
    const Vec2 centre(-0.15, -0.2);
    for (int i = 0; i <= n; ++i) {
      const double a = M_PI / 2 - (M_PI / 2) * i / n;
      pts.push_back(centre + 0.2 * Vec2(std::cos(a), std::sin(a)));
    }
  } else if (name == "s_curve") {
    for (int i = 0; i <= n; ++i) {
      const double u = static_cast<double>(i) / n;
      pts.emplace_back(-0.15 + 0.30 * u, 0.04 * std::sin(2 * M_PI * u));
    }
  } else {
    throw std::invalid_argument("unknown path '" + name + "' (line, arc, s_curve)");
  }
  return from_points(name, std::move(pts));
}

FollowResult follow_path(PokeScene& world, PokeModel& model, Dataset& data, const Path& path, const FollowOptions& options, Rng& rng) {
  FollowResult result;
  Pose2 believed = world.measure();
  const Vec2 end = path.points.back();
  const auto predict = [&](const Poke& p) { return model.predict(p); };
  // Feasible from where the object is believed to be (the arm's reach).
  const auto feasible = [&](const Poke& p) { return world.feasible_from(p, believed); };
  for (int k = 0; k < options.max_pokes; ++k) {
    const Vec2 here(believed.x, believed.y);
    const double progress = path.progress(here);
    if ((here - end).norm() < options.goal_tolerance || progress >= path.length - 1e-3) break;
    // Aim one step ahead of the closest path point, so cross-track error is
    // corrected while the object advances.
    const Vec2 target = path.at(progress + options.step);
    Vec2 want = target - here;
    if (want.norm() > options.step) want *= options.step / want.norm();
    const Vec2 want_obj = rotate(want, -believed.theta);
    const InverseResult inv =
        solve_inverse(predict, feasible, model.perimeter(), options.angle_max, Outcome{want_obj.x(), want_obj.y(), 0.0}, options.inverse);
    PokeRecord rec;
    try {
      rec = world.execute(inv.poke, believed, options.feedback);
    } catch (const std::runtime_error&) {
      // The measurement failed (the object left the view): nothing to steer by.
      result.lost = true;
      break;
    }
    result.blocked += rec.blocked ? 1 : 0;
    result.pokes.push_back(inv.poke);
    result.object_path.insert(result.object_path.end(), rec.object_path.begin(), rec.object_path.end());
    result.finger_path.insert(result.finger_path.end(), rec.finger_path.begin(), rec.finger_path.end());
    result.poses_true.push_back(rec.end_true);
    if (options.feedback) {
      believed = rec.end_measured;
      if (options.online) {
        data.push_back({inv.poke, rec.measured});
        model.update(data, options.train, options.online_epochs, rng);
      }
    } else {
      // Blind: the next pose is what the model predicted.
      believed = compose(believed, inv.predicted);
    }
    result.poses_believed.push_back(believed);
  }
  const Pose2 final_pose = world.true_pose();
  result.object_path.emplace_back(final_pose.x, final_pose.y);
  double sum = 0;
  for (const auto& p : result.object_path) {
    const double d = path.distance(p);
    sum += d;
    result.tracking_error_max = std::max(result.tracking_error_max, d);
  }
  result.tracking_error_mean = sum / static_cast<double>(result.object_path.size());
  result.final_error = (Vec2(final_pose.x, final_pose.y) - end).norm();
  return result;
}

}  // namespace oac::learning
