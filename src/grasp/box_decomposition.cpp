#include "grasp/box_decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>

namespace oac::grasp {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// Per column of the sweep axis, the occupied range of cells on the other
// axis of the face; empty columns have low > high.
struct ColumnRanges {
  std::vector<int> low, high;
  explicit ColumnRanges(int columns) : low(static_cast<std::size_t>(columns), std::numeric_limits<int>::max()),
                                       high(static_cast<std::size_t>(columns), std::numeric_limits<int>::min()) {}
  void add(int column, int cell) {
    auto c = static_cast<std::size_t>(column);
    low[c] = std::min(low[c], cell);
    high[c] = std::max(high[c], cell);
  }
};

// Eq. 1 for one (face, axis): the cut i whose two occupied-cell rectangles
// have the least summed area, as a fraction of the whole rectangle.
void sweep(const ColumnRanges& columns, int& best_cell, double& best_theta) {
  const int n = static_cast<int>(columns.low.size());
  best_cell = -1;
  best_theta = std::numeric_limits<double>::infinity();
  if (n < 2) return;
  // Prefix (columns < i) and suffix (columns >= i) rectangles.
  std::vector<int> pre_first(n + 1, -1), pre_last(n + 1, -1), pre_low(n + 1, std::numeric_limits<int>::max()),
      pre_high(n + 1, std::numeric_limits<int>::min());
  for (int c = 0; c < n; ++c) {
    pre_first[c + 1] = pre_first[c];
    pre_last[c + 1] = pre_last[c];
    pre_low[c + 1] = pre_low[c];
    pre_high[c + 1] = pre_high[c];
    if (columns.low[c] <= columns.high[c]) {
      if (pre_first[c + 1] < 0) pre_first[c + 1] = c;
      pre_last[c + 1] = c;
      pre_low[c + 1] = std::min(pre_low[c + 1], columns.low[c]);
      pre_high[c + 1] = std::max(pre_high[c + 1], columns.high[c]);
    }
  }
  std::vector<int> suf_first(n + 1, -1), suf_last(n + 1, -1), suf_low(n + 1, std::numeric_limits<int>::max()),
      suf_high(n + 1, std::numeric_limits<int>::min());
  for (int c = n - 1; c >= 0; --c) {
    suf_first[c] = suf_first[c + 1];
    suf_last[c] = suf_last[c + 1];
    suf_low[c] = suf_low[c + 1];
    suf_high[c] = suf_high[c + 1];
    if (columns.low[c] <= columns.high[c]) {
      suf_first[c] = c;
      if (suf_last[c] < 0) suf_last[c] = c;
      suf_low[c] = std::min(suf_low[c], columns.low[c]);
      suf_high[c] = std::max(suf_high[c], columns.high[c]);
    }
  }
  const double whole = double(pre_last[n] - pre_first[n] + 1) * double(pre_high[n] - pre_low[n] + 1);
  for (int i = 1; i < n; ++i) {
    if (pre_first[i] < 0 || suf_first[i] < 0) continue;  // one side empty: no cut
    const double left = double(pre_last[i] - pre_first[i] + 1) * double(pre_high[i] - pre_low[i] + 1);
    const double right = double(suf_last[i] - suf_first[i] + 1) * double(suf_high[i] - suf_low[i] + 1);
    const double theta = (left + right) / whole;
    if (theta < best_theta) {
      best_theta = theta;
      best_cell = i;
    }
  }
}

}  // namespace

std::vector<int> BoxTree::leaves() const {
  std::vector<int> out;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].is_leaf()) out.push_back(static_cast<int>(i));
  return out;
}

double BoxTree::leaf_volume() const {
  double v = 0.0;
  for (const auto& n : nodes)
    if (n.is_leaf()) v += n.box.volume();
  return v;
}

std::size_t BoxTree::noise_points() const {
  std::size_t count = 0;
  for (const auto& n : nodes) count += n.noise_points;
  return count;
}

std::size_t points_outside(const BoxTree& tree, const std::vector<Eigen::Vector3d>& points) {
  std::size_t outside = 0;
  for (const auto& node : tree.nodes)
    for (const int i : node.points) outside += node.box.contains(points[static_cast<std::size_t>(i)]) ? 0 : 1;
  return outside;
}

SplitCut best_split(const OrientedBox& box, const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices,
                    const DecompositionParams& params, std::vector<SplitCut>* all_six) {
  if (all_six) all_six->assign(6, SplitCut{});
  const Eigen::Vector3d size = 2.0 * box.half_extents;
  const double longest = size.maxCoeff();
  const double cell = params.cell_size > 0.0 ? params.cell_size : longest / std::max(1, params.cells_along_longest_edge);
  if (!(cell > 0.0) || indices.size() < 2) return {};
  Eigen::Vector3i cells;
  for (int a = 0; a < 3; ++a) cells[a] = std::max(1, static_cast<int>(std::ceil(size[a] / cell - 1e-9)));

  // Grid coordinates of every point, once.
  const Eigen::Matrix3d rt = box.rotation.transpose();
  const Eigen::Vector3d corner = box.center - box.rotation * box.half_extents;
  std::vector<Eigen::Vector3i> grid(indices.size());
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const Eigen::Vector3d local = rt * (points[static_cast<std::size_t>(indices[k])] - corner);
    for (int a = 0; a < 3; ++a) grid[k][a] = std::clamp(static_cast<int>(std::floor(local[a] / cell)), 0, cells[a] - 1);
  }

  // Eq. 1's order: (face, sweep axis) for theta_1..theta_6.
  constexpr int kOrder[6][2] = {{0, 2}, {0, 1}, {2, 0}, {2, 1}, {1, 0}, {1, 2}};
  SplitCut best;
  for (int m = 0; m < 6; ++m) {
    const int face = kOrder[m][0], axis = kOrder[m][1];
    const int other = 3 - face - axis;  // the second axis spanning the face
    ColumnRanges columns(cells[axis]);
    for (const auto& g : grid) columns.add(g[axis], g[other]);
    SplitCut cut;
    double theta = 0.0;
    sweep(columns, cut.cell, theta);
    if (cut.cell < 0) continue;
    cut.face = face;
    cut.axis = axis;
    cut.theta = theta;
    cut.offset = -box.half_extents[axis] + cut.cell * cell;
    if (all_six) (*all_six)[static_cast<std::size_t>(m)] = cut;
    if (!best.valid() || cut.theta < best.theta) best = cut;
  }
  return best;
}

BoxTree decompose(const std::vector<Eigen::Vector3d>& points, const DecompositionParams& params) {
  if (points.empty()) throw std::invalid_argument("decompose: no points");
  auto mvbb_params_for = [&](std::size_t node_id) {
    MvbbParams p = params.mvbb;
    p.seed = splitmix64(params.mvbb.seed ^ splitmix64(node_id));
    return p;
  };
  BoxTree tree;
  BoxNode root;
  root.points.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) root.points[i] = static_cast<int>(i);
  root.box = approximate_mvbb(points, root.points, mvbb_params_for(0));
  tree.nodes.push_back(std::move(root));

  double approximation_volume = tree.nodes[0].box.volume();  // V(A): the current leaves
  std::size_t leaf_count = 1;
  std::deque<int> pending{0};
  while (!pending.empty() && leaf_count < params.max_leaves) {
    const int id = pending.front();
    pending.pop_front();
    BoxNode& parent = tree.nodes[static_cast<std::size_t>(id)];
    parent.cut = best_split(parent.box, points, parent.points, params);
    if (!parent.cut.valid()) continue;

    std::vector<int> side[2];
    const Eigen::Vector3d axis = parent.box.rotation.col(parent.cut.axis);
    const double plane = axis.dot(parent.box.center) + parent.cut.offset;
    for (const int i : parent.points) side[axis.dot(points[static_cast<std::size_t>(i)]) < plane ? 0 : 1].push_back(i);
    // Floating-point ties at the plane can empty a side the grid said was
    // occupied; such a cut is no cut.
    if (side[0].empty() || side[1].empty()) continue;

    OrientedBox child_box[2];
    bool kept[2];
    double child_volume = 0.0;
    for (int s = 0; s < 2; ++s) {
      kept[s] = side[s].size() >= params.min_points;
      if (!kept[s]) continue;
      child_box[s] = approximate_mvbb(points, side[s], mvbb_params_for(tree.nodes.size() + static_cast<std::size_t>(s)));
      child_volume += child_box[s].volume();
    }
    if (!kept[0] && !kept[1]) continue;
    const double parent_volume = parent.box.volume();
    const double others = approximation_volume - parent_volume;  // V(A \ P)
    const double denominator = parent_volume + others;
    parent.gain = denominator > 0.0 ? (child_volume + others) / denominator : 1.0;  // eq. 2
    if (!(parent.gain < params.gain_threshold)) continue;

    parent.split = true;
    approximation_volume += child_volume - parent_volume;
    leaf_count -= 1;
    const int depth = parent.depth + 1;
    for (int s = 0; s < 2; ++s) {
      BoxNode& p = tree.nodes[static_cast<std::size_t>(id)];
      if (!kept[s]) {
        p.noise_points += side[s].size();
        continue;
      }
      BoxNode child;
      child.box = child_box[s];
      child.points = std::move(side[s]);
      child.parent = id;
      child.depth = depth;
      const int child_id = static_cast<int>(tree.nodes.size());
      p.children[s] = child_id;
      tree.nodes.push_back(std::move(child));
      pending.push_back(child_id);
      ++leaf_count;
    }
  }
  return tree;
}

}  // namespace oac::grasp
