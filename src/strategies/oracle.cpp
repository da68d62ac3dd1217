#include "strategies/oracle.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "grasp/brim.hpp"
#include "sim/workcell.hpp"
#include "strategies/builtin.hpp"

namespace oac::strategies {

namespace {

// The PG70's finger distance range and finger geometry (grasp/box_grasps.hpp):
// the TCP lies 18 mm behind the finger ends.
constexpr double kMaxOpening = 0.068;
constexpr double kTcpToTip = 0.018;

// A TCP frame: X the closing axis, Z the approach (down for a top grasp).
Eigen::Isometry3d tcp_frame(const Eigen::Vector3d& position, const Eigen::Vector3d& closing, const Eigen::Vector3d& approach) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z = approach.normalized();
  const Eigen::Vector3d x = (closing - closing.dot(z) * z).normalized();
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);
  T.linear().col(2) = z;
  T.translation() = position;
  return T;
}

// Points on the surface of a box (centre, half extents, rotation), `spacing` apart.
std::vector<Eigen::Vector3d> box_surface(const Eigen::Vector3d& centre, const Eigen::Vector3d& half,
                                         const Eigen::Matrix3d& R, double spacing) {
  std::vector<Eigen::Vector3d> out;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const int nu = std::max(1, static_cast<int>(std::ceil(2 * half[u] / spacing)));
    const int nv = std::max(1, static_cast<int>(std::ceil(2 * half[v] / spacing)));
    for (double side : {-1.0, 1.0})
      for (int i = 0; i <= nu; ++i)
        for (int j = 0; j <= nv; ++j) {
          Eigen::Vector3d local;
          local[axis] = side * half[axis];
          local[u] = -half[u] + 2 * half[u] * i / nu;
          local[v] = -half[v] + 2 * half[v] * j / nv;
          out.push_back(centre + R * local);
        }
  }
  return out;
}

}  // namespace

std::vector<ProposedGrasp> oracle_grasps(const TrueObject& object, int index, const std::vector<TrueCircle>& circles,
                                         const OracleStrategyParams& p) {
  const Eigen::Matrix3d R = object.pose.linear();
  const Eigen::Vector3d centre = object.pose * object.box_centre;
  // The box axis nearest the vertical is the object's height.
  int up = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(R(2, k)) > std::abs(R(2, up))) up = k;
  const double height = 2 * object.half_extents[up];
  const double top = centre.z() + object.half_extents[up] * std::abs(R(2, up));
  const double depth = std::min(p.grasp_depth, 0.75 * height);
  const Eigen::Vector3d down(0, 0, -1);

  std::vector<std::pair<double, ProposedGrasp>> ranked;  // (rank key, grasp): the narrower closing first
  for (int k = 0; k < 3; ++k) {
    if (k == up) continue;
    const Eigen::Vector3d axis = R.col(k);
    const double width = 2 * object.half_extents[k];
    if (width <= kMaxOpening - 0.004) {
      for (double d : {depth, 0.5 * depth}) {
        ProposedGrasp g;
        g.tcp = tcp_frame(Eigen::Vector3d(centre.x(), centre.y(), top - d + kTcpToTip), axis, down);
        g.opening = std::min(kMaxOpening, width + p.opening_margin);
        g.label = "oracle_top";
        g.target_object = index;
        g.score = 1.0 / (width + 0.01) - (d < depth ? 1.0 : 0.0);
        ranked.emplace_back(width + (d < depth ? 0.5 : 0.0), g);
      }
    }
  }
  // [B]'s brim grasp on each true brim of the object, the standard t first,
  // approaching until the F/T sensor feels a touch (as circle_brim does).
  for (const auto& c : circles) {
    if (c.object != index || !c.brim) continue;
    grasp::BrimCircle b;
    b.centre = c.centre;
    b.normal = c.normal;
    b.radius = (c.outer_radius + c.inner_radius) / 2;
    const auto brims = grasp::brim_grasps(b, Eigen::Vector3d::Zero(), grasp::BrimParams{});
    for (std::size_t k = 0; k < brims.size(); ++k) {
      ProposedGrasp g = from_hypothesis(brims[k]);
      g.label = "oracle_brim";
      g.target_object = index;
      g.approach_until_touch = true;
      g.score = 0;
      ranked.emplace_back(0.5 + 0.001 * static_cast<double>(k), g);
    }
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<ProposedGrasp> out;
  for (const auto& [w, g] : ranked) out.push_back(g);
  return out;
}

StrategyInfo OracleStrategy::info() const {
  return StrategyInfo{.name = "oracle", .version = "1", .needs = {.images = false, .oracle = true}, .picture_kind = ""};
}

Proposal OracleStrategy::propose(const Observation& obs) {
  if (obs.batch > 0 || !obs.oracle) return {};
  Proposal out;
  // Objects nearest the robot's base first: the reachable side of a clutter.
  std::vector<int> order(obs.oracle->objects.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return obs.oracle->objects[a].com.head<2>().norm() < obs.oracle->objects[b].com.head<2>().norm();
  });
  // A grasp tried before in this trial that did not succeed is not tried
  // again (the outcomes the robot sensed, Observation::earlier): the oracle
  // knows where the objects are, not what holds.
  auto tried_and_failed = [&](const ProposedGrasp& g) {
    for (const auto& f : obs.earlier) {
      if (f.outcome == "success") continue;
      const double angle = Eigen::AngleAxisd(f.tcp.linear().transpose() * g.tcp.linear()).angle();
      if ((f.tcp.translation() - g.tcp.translation()).norm() < 0.005 && angle < 0.05) return true;
    }
    return false;
  };
  for (int i : order) {
    // An object outside the workspace (one put into the storage box) is done.
    const Eigen::Vector3d& c = obs.oracle->objects[i].com;
    bool in_workspace = true;
    for (int k = 0; k < 2; ++k)
      in_workspace = in_workspace && c[k] >= sim::CellLayout::workspace_min[k] && c[k] <= sim::CellLayout::workspace_max[k];
    if (!in_workspace) continue;
    for (const auto& g : oracle_grasps(obs.oracle->objects[i], i, obs.oracle->circles, p_))
      if (!tried_and_failed(g)) out.grasps.push_back(g);
  }
  for (const auto& o : obs.oracle->objects) {
    out.perceived_objects.push_back(
        box_surface(o.pose * o.box_centre, o.half_extents, o.pose.linear(), p_.knowledge_spacing));
    out.perceived_points.insert(out.perceived_points.end(), out.perceived_objects.back().begin(),
                                out.perceived_objects.back().end());
  }
  return out;
}

StrategyEntry oracle_strategy_entry() {
  return entry_with_params<OracleStrategyParams>(
      "oracle",
      "Grasps from the true object poses and boxes (an oracle mode): the upper bound of the evaluator and a check on "
      "it; the true boxes' surfaces as the planner's knowledge.",
      "ours (the evaluator's upper bound; not in the source)",
      [](const OracleStrategyParams& p, const StrategySetup&) { return std::make_unique<OracleStrategy>(p); });
}

}  // namespace oac::strategies
