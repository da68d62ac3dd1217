#include "grasp/ega.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "vision/relations.hpp"

namespace oac::grasp {

namespace {

constexpr double kNoPlane = 1e-6;
// A pair chosen to stand for a pair of large groups must span a plane: at
// least one primitive more than 10 deg off the joining line (sin 10 deg).
constexpr double kRepresentativeMinSine = 0.17;
constexpr double kRepresentativeMinDistance = 0.005;  // m, as thesis EGA4's lower limit

Eigen::Isometry3d make_pose(const Eigen::Vector3d& x, const Eigen::Vector3d& y, const Eigen::Vector3d& z,
                            const Eigen::Vector3d& position, double depth_offset) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = x.normalized();
  pose.linear().col(1) = y.normalized();
  pose.linear().col(2) = z.normalized();
  pose.translation() = position + depth_offset * pose.linear().col(2);
  return pose;
}

std::string ega_label(int type) { return "EGA" + std::to_string(type); }

}  // namespace

const char* to_string(EgaDefinition d) { return choice_name(kEgaDefinitionNames, d); }

bool RegionOfInterest::contains(const Eigen::Vector3d& p) const {
  return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
}

// --- popovic2008 -------------------------------------------------------------

std::optional<CommonPlane> common_plane(const vision::Primitive3D& pi, const vision::Primitive3D& pj,
                                        const Eigen::Vector3d& camera_centre) {
  const Eigen::Vector3d v = pj.position - pi.position;
  const double distance = v.norm();
  if (distance < 1e-9) return std::nullopt;
  CommonPlane c;
  c.distance = distance;
  c.direction = v / distance;
  c.n_i = pi.orientation.normalized().cross(c.direction);  // eq. 5.1
  c.n_j = pj.orientation.normalized().cross(c.direction);
  c.switch_factor = c.n_i.dot(c.n_j) < 0 ? -1.0 : 1.0;  // eq. 5.2
  const Eigen::Vector3d sum = c.n_i + c.switch_factor * c.n_j;
  if (sum.norm() < kNoPlane) return std::nullopt;
  c.normal = sum.normalized();
  c.position = pi.position + v / 2;
  // Thesis §5.1: the visible side's normal makes an obtuse angle with the ray.
  if (c.normal.dot(c.position - camera_centre) > 0) c.normal = -c.normal;
  return c;
}

std::optional<Eigen::Vector3d> project_to_plane(const Eigen::Vector3d& a, const Eigen::Vector3d& n) {
  const Eigen::Vector3d in_plane = a - a.dot(n) * n;  // eq. 5.6
  if (in_plane.norm() < kNoPlane) return std::nullopt;
  return in_plane.normalized();
}

std::vector<EgaHypothesis> popovic_egas(const vision::Primitive3D& pi, const vision::Primitive3D& pj,
                                        const Eigen::Vector3d& camera_centre, const PopovicEgaParams& p,
                                        int index_i, int index_j) {
  std::vector<EgaHypothesis> out;
  const auto plane = common_plane(pi, pj, camera_centre);
  if (!plane) return out;
  const Eigen::Vector3d& n = plane->normal;
  const Eigen::Vector3d& d_dir = plane->direction;
  const double dp = plane->distance;

  const auto add = [&](int type, const Eigen::Isometry3d& pose, GraspType kind, double opening, bool pinch, int at) {
    EgaHypothesis h;
    h.grasp.tcp = pose;
    h.grasp.type = kind;
    h.grasp.initial_opening = opening;
    h.grasp.label = ega_label(type);
    h.grasp.pinch = pinch;
    h.grasp.score = verticality(h.grasp);
    h.ega_type = type;
    h.definition = EgaDefinition::popovic2008;
    h.primitive_i = index_i;
    h.primitive_j = index_j;
    h.primitive_at = at;
    out.push_back(std::move(h));
  };

  // Eq. 5.5, for EGA1 and EGA2.
  const bool orthogonal = std::abs(pi.orientation.normalized().dot(d_dir)) < p.orthogonality_c &&
                          std::abs(pj.orientation.normalized().dot(d_dir)) < p.orthogonality_c;
  const Eigen::Vector3d z_down = -n;
  if (orthogonal) {
    const Eigen::Isometry3d pose = make_pose(d_dir, z_down.cross(d_dir), z_down, plane->position, p.tcp_depth_offset);
    // Eq. 5.3: d_p < d <= d_max.
    if (dp >= p.ega1_min_distance && dp <= p.ega1_max_distance && p.ega1_opening > dp &&
        p.ega1_opening <= p.max_opening)
      add(1, pose, GraspType::closing, p.ega1_opening, false, -1);
    // Eq. 5.4.
    if (dp >= p.ega2_min_distance && dp <= p.ega2_max_distance) add(2, pose, GraspType::opening, p.min_opening, false, -1);
  }

  const vision::Primitive3D* parents[2] = {&pi, &pj};
  const int indices[2] = {index_i, index_j};
  if (dp >= p.ega3_min_distance) {  // eq. 5.7
    for (int k = 0; k < 2; ++k) {
      const auto y = project_to_plane(parents[k]->orientation.normalized(), n);
      if (!y) continue;
      const Eigen::Isometry3d pose = make_pose(y->cross(z_down), *y, z_down, parents[k]->position, p.tcp_depth_offset);
      add(3, pose, GraspType::closing, std::min(dp - p.finger_width, p.max_opening), true, indices[k]);
    }
  }
  if (dp >= p.ega4_min_distance) {  // eq. 5.8 and its sign rule
    for (int k = 0; k < 2; ++k) {
      const auto y = project_to_plane(parents[k]->orientation.normalized(), n);
      if (!y) continue;
      Eigen::Vector3d x = n;
      Eigen::Vector3d z = x.cross(*y);
      // Z must point to the other primitive: along +D at Π_i, -D at Π_j.
      const double towards = k == 0 ? z.dot(d_dir) : -z.dot(d_dir);
      if (towards < 0) {
        x = -n;
        z = x.cross(*y);
      }
      add(4, make_pose(x, *y, z, parents[k]->position, p.tcp_depth_offset), GraspType::closing, p.ega4_opening, false,
          indices[k]);
    }
  }
  return out;
}

// --- aarno2007 ---------------------------------------------------------------

Eigen::Matrix3d aarno_rotation(const AarnoEga& e) {
  return (Eigen::AngleAxisd(e.alpha, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(e.beta, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(e.gamma, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

AarnoEga aarno_parameters(int type, const Eigen::Vector3d& centre, const Eigen::Matrix3d& r, double delta) {
  AarnoEga e;
  e.type = type;
  e.x = centre.x();
  e.y = centre.y();
  e.z = centre.z();
  // Z-Y-X (yaw, pitch, roll) decomposition of r = Rz(α) Ry(β) Rx(γ).
  e.beta = std::atan2(-r(2, 0), std::hypot(r(2, 1), r(2, 2)));
  if (std::hypot(r(0, 0), r(1, 0)) > 1e-9) {
    e.alpha = std::atan2(r(1, 0), r(0, 0));
    e.gamma = std::atan2(r(2, 1), r(2, 2));
  } else {  // gimbal lock: put the whole turn into yaw
    e.alpha = std::atan2(-r(0, 1), r(1, 1));
    e.gamma = 0;
  }
  e.delta = delta;
  return e;
}

GraspHypothesis to_hypothesis(const AarnoEga& e, double tcp_depth_offset) {
  GraspHypothesis g;
  const Eigen::Matrix3d r = aarno_rotation(e);
  g.tcp = Eigen::Isometry3d::Identity();
  g.tcp.linear() = r;
  g.tcp.translation() = Eigen::Vector3d(e.x, e.y, e.z) + tcp_depth_offset * r.col(2);
  g.type = (e.type == 2 || e.type == 4) ? GraspType::opening : GraspType::closing;
  g.pinch = e.type == 1 || e.type == 3;
  g.side_contact_expected = e.type == 4;
  g.initial_opening = e.delta;
  g.label = ega_label(e.type);
  g.score = verticality(g);
  return g;
}

std::vector<AarnoEga> aarno_egas(const vision::Primitive3D& p1, const vision::Primitive3D& p2,
                                 const Eigen::Vector3d& camera_centre, const AarnoEgaParams& p) {
  std::vector<AarnoEga> out;
  const auto plane = common_plane(p1, p2, camera_centre);
  if (!plane) return out;
  const Eigen::Vector3d& normal = plane->normal;  // ∇(p)
  const Eigen::Vector3d approach_down = -normal;
  const vision::Primitive3D* prims[2] = {&p1, &p2};

  const auto add = [&](int type, const Eigen::Vector3d& centre, const Eigen::Vector3d& n, const Eigen::Vector3d& a,
                       double delta, int at) {
    Eigen::Matrix3d r;
    r.col(2) = n.normalized();
    r.col(1) = a.normalized();
    r.col(0) = r.col(1).cross(r.col(2));
    AarnoEga e = aarno_parameters(type, centre, r, delta);
    e.at = at;
    out.push_back(e);
  };

  // EGA1, i = 1, 2: p = Λ(Π_i), n = ∇(p), a = perp_n(Θ(Π_i)) normalised.
  for (int i = 0; i < 2; ++i) {
    const auto a = project_to_plane(prims[i]->orientation.normalized(), normal);
    if (a) add(1, prims[i]->position, approach_down, *a, p.max_opening, i);
  }
  const Eigen::Vector3d d = p2.position - p1.position;
  const Eigen::Vector3d across = normal.cross(d);  // a of EGA2/5, |n x d| > 0 since n ⟂ d
  const Eigen::Vector3d middle = p1.position + d / 2;
  add(2, middle, approach_down, across, p.min_opening, -1);
  // EGA3 and EGA4 for (i, j) = (1, 2), (2, 1): n = d/|d|, a = n x ∇(p).
  for (int type = 3; type <= 4; ++type) {
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d dij = (i == 0 ? d : Eigen::Vector3d(-d)).normalized();
      const Eigen::Vector3d centre =
          type == 3 ? prims[i]->position : Eigen::Vector3d(prims[i]->position - normal * p.epsilon);
      add(type, centre, dij, dij.cross(normal), type == 3 ? p.max_opening : p.min_opening, i);
    }
  }
  const double wide = d.norm() + p.delta_margin;
  if (!(p.drop_infeasible && wide > p.max_opening)) add(5, middle, approach_down, across, wide, -1);
  return out;
}

// --- Grouping ----------------------------------------------------------------

namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

bool has_left(const vision::SceneRepresentation& s, const vision::Primitive3D& p) {
  return p.left_index >= 0 && p.left_index < static_cast<int>(s.left.size());
}

// The threshold tests cop >= t and coc >= t of vision/relations.hpp for many
// pairs, without the square roots: per primitive the unit orientation, the
// left image's side colours and left normal are computed once. cop >= t is
// |n_i - proj_{n_j} n_i| <= 1 - t, i.e. (n_i . n_j)^2 >= (1 - (1-t)^2)
// |n_i|^2 |n_j|^2 for the unnormalised plane normals; coc >= t is
// |c_i - c_j|^2 <= 3 (1-t)^2. Decisions equal the relation functions'
// (tests/unit/grasp/test_ega.cpp compares them).
class RelationTests {
 public:
  RelationTests(const vision::SceneRepresentation& s, const RelationThresholds& t) {
    const std::size_t n = s.primitives.size();
    position_.resize(n);
    direction_.resize(n);
    has_2d_.assign(n, false);
    uv_.resize(n);
    normal_.resize(n);
    left_.resize(n);
    right_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& p = s.primitives[i];
      position_[i] = p.position;
      direction_[i] = p.orientation.normalized();
      if (!has_left(s, p)) continue;
      const auto& q = s.left[p.left_index];
      has_2d_[i] = true;
      uv_[i] = Eigen::Vector2d(q.position.x, q.position.y);
      normal_[i] = Eigen::Vector2d(std::sin(q.orientation), -std::cos(q.orientation));
      left_[i] = Eigen::Vector3d(q.colour_left[0], q.colour_left[1], q.colour_left[2]);
      right_[i] = Eigen::Vector3d(q.colour_right[0], q.colour_right[1], q.colour_right[2]);
    }
    const double cop_slack = 1.0 - t.min_coplanarity;
    cop_never_ = cop_slack < 0;
    cop_cos2_ = 1.0 - cop_slack * cop_slack;
    const double coc_slack = 1.0 - t.min_cocolority;
    coc_never_ = coc_slack < 0;
    coc_dist2_ = 3.0 * coc_slack * coc_slack;
  }

  bool coplanar(int i, int j) const {
    if (cop_never_) return false;
    const Eigen::Vector3d v = position_[i] - position_[j];
    const double v2 = v.squaredNorm();
    if (v2 == 0) return true;
    const Eigen::Vector3d ni = direction_[i].cross(v), nj = direction_[j].cross(v);
    const double ni2 = ni.squaredNorm(), nj2 = nj.squaredNorm();
    constexpr double kAlong2 = vision::kAlongLineSine * vision::kAlongLineSine;  // as vision::coplanarity
    if (ni2 < kAlong2 * v2 || nj2 < kAlong2 * v2) return true;
    const double c = ni.dot(nj);
    return c * c >= cop_cos2_ * ni2 * nj2;
  }

  // Judged true when either primitive has no left-image 2D primitive.
  bool cocolour(int i, int j) const {
    if (coc_never_) return false;
    if (!has_2d_[i] || !has_2d_[j]) return true;
    const Eigen::Vector2d v = uv_[j] - uv_[i];
    const Eigen::Vector3d& ci = normal_[i].dot(v) >= 0 ? left_[i] : right_[i];
    const Eigen::Vector3d& cj = normal_[j].dot(-v) >= 0 ? left_[j] : right_[j];
    return (ci - cj).squaredNorm() <= coc_dist2_;
  }

 private:
  std::vector<Eigen::Vector3d> position_, direction_, left_, right_;
  std::vector<bool> has_2d_;
  std::vector<Eigen::Vector2d> uv_, normal_;
  double cop_cos2_ = 0, coc_dist2_ = 0;
  bool cop_never_ = false, coc_never_ = false;
};

std::vector<bool> roi_mask(const vision::SceneRepresentation& scene, const AarnoPipelineParams& p) {
  std::vector<bool> keep(scene.primitives.size(), true);
  if (p.use_region_of_interest)
    for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = p.roi.contains(scene.primitives[i].position);
  return keep;
}

// Bits per primitive pair among the grouped primitives.
constexpr std::uint8_t kCop = 1, kCoc = 2;

struct GroupedRelations {
  std::vector<int> members;       // grouped primitive indices
  std::vector<int> local;         // scene index -> position in members, -1 if not grouped
  std::vector<std::uint8_t> bits; // members^2

  std::uint8_t at(int i, int j) const { return bits[static_cast<std::size_t>(local[i]) * members.size() + local[j]]; }
};

GroupedRelations grouped_relations(const vision::SceneRepresentation& scene, const Grouping& g,
                                   const RelationTests& tests) {
  GroupedRelations r;
  r.local.assign(scene.primitives.size(), -1);
  for (std::size_t i = 0; i < g.large_group.size(); ++i)
    if (g.large_group[i] >= 0) {
      r.local[i] = static_cast<int>(r.members.size());
      r.members.push_back(static_cast<int>(i));
    }
  const std::size_t n = r.members.size();
  r.bits.assign(n * n, 0);
  for (std::size_t a = 0; a < n; ++a) {
    r.bits[a * n + a] = kCop | kCoc;
    for (std::size_t b = a + 1; b < n; ++b) {
      std::uint8_t v = 0;
      if (tests.coplanar(r.members[a], r.members[b])) v |= kCop;
      if (tests.cocolour(r.members[a], r.members[b])) v |= kCoc;
      r.bits[a * n + b] = r.bits[b * n + a] = v;
    }
  }
  return r;
}

// The relations every primitive of g_i has with every primitive of g_j
// ([A] §8), as kCop | kCoc bits.
std::uint8_t small_group_relations(const Grouping& g, const GroupedRelations& r, int i, int j) {
  std::uint8_t all = kCop | kCoc;
  for (int a : g.small_groups[i]) {
    for (int b : g.small_groups[j]) {
      all &= r.at(a, b);
      if (!all) return 0;
    }
  }
  return all;
}

bool neighbours(const Grouping& g, int i, int j) {
  const auto& s = g.small_groups[i];
  return i == j || std::binary_search(s.begin() + 1, s.end(), j);
}

std::uint8_t required_bits(RelationCombination c) {
  return static_cast<std::uint8_t>((c.coplanarity ? kCop : 0) | (c.cocolority ? kCoc : 0));
}

// Visits the large-group pairs (a <= b, or a < b) in order.
template <typename F>
void for_each_large_group_pair(const Grouping& g, const GroupingParams& p, F&& f) {
  const int m = static_cast<int>(g.large_groups.size());
  for (int a = 0; a < m; ++a)
    for (int b = p.pairs_within_large_group ? a : a + 1; b < m; ++b) f(a, b);
}

// Candidate primitive pairs (i, j) of the large groups a, b: i from a, j from b
// (i < j when a == b), not neighbours.
template <typename F>
void for_each_primitive_pair(const Grouping& g, int a, int b, F&& f) {
  for (int i : g.large_groups[a])
    for (int j : g.large_groups[b]) {
      if (a == b && j <= i) continue;
      if (neighbours(g, i, j)) continue;
      if (!f(i, j)) return;
    }
}

}  // namespace

Grouping group_primitives(const vision::SceneRepresentation& scene, const GroupingParams& p,
                          const std::vector<bool>& keep) {
  const int n = static_cast<int>(scene.primitives.size());
  const auto kept = [&](int i) { return keep.empty() || keep[i]; };
  Grouping g;
  g.small_groups.assign(n, {});
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (int i = 0; i < n; ++i) {
    if (!kept(i)) continue;
    std::vector<int> members;
    if (i < static_cast<int>(scene.links_3d.size())) {
      const auto& pi = scene.primitives[i];
      for (int j : scene.links_3d[i]) {
        if (j < 0 || j >= n || j == i || !kept(j)) continue;
        const auto& pj = scene.primitives[j];
        if (has_left(scene, pi) && has_left(scene, pj) &&
            vision::collinearity(scene.left[pi.left_index], scene.left[pj.left_index]) < p.neighbour_min_collinearity)
          continue;
        members.push_back(j);
      }
    }
    std::sort(members.begin(), members.end());
    members.erase(std::unique(members.begin(), members.end()), members.end());
    g.small_groups[i].push_back(i);
    for (int j : members) {
      g.small_groups[i].push_back(j);
      parent[find_root(parent, j)] = find_root(parent, i);  // large groups: transitive union
    }
  }
  std::vector<std::vector<int>> components(n);
  for (int i = 0; i < n; ++i)
    if (kept(i)) components[find_root(parent, i)].push_back(i);
  // Members are pushed in increasing order, so each component is sorted; order
  // the groups by their smallest member.
  std::vector<std::vector<int>> large;
  for (auto& c : components)
    if (static_cast<int>(c.size()) >= p.min_large_group_size) large.push_back(std::move(c));
  std::sort(large.begin(), large.end(), [](const auto& a, const auto& b) { return a.front() < b.front(); });
  g.large_group.assign(n, -1);
  for (std::size_t k = 0; k < large.size(); ++k)
    for (int i : large[k]) g.large_group[i] = static_cast<int>(k);
  // A discarded primitive's small group is of no use; keep only grouped members.
  for (int i = 0; i < n; ++i)
    if (g.large_group[i] < 0) g.small_groups[i].clear();
  g.large_groups = std::move(large);
  return g;
}

std::int64_t AarnoCounts::count(bool grouped, RelationCombination r) const {
  if (grouped) {
    if (r.coplanarity && r.cocolority) return grouping_pl_col;
    if (r.coplanarity) return grouping_pl;
    if (r.cocolority) return grouping_col;
    return grouping;
  }
  if (r.coplanarity && r.cocolority) return no_grouping_pl_col;
  if (r.coplanarity) return no_grouping_pl;
  if (r.cocolority) return no_grouping_col;
  return no_grouping;
}

AarnoCounts count_aarno_hypotheses(const vision::SceneRepresentation& scene, const AarnoPipelineParams& p) {
  constexpr std::int64_t kPerPair = 8;  // [A] §7: 8 grasps per pair; Table 2 counts are multiples of 8
  AarnoCounts c;
  const std::vector<bool> keep = roi_mask(scene, p);
  std::vector<int> kept;
  for (std::size_t i = 0; i < keep.size(); ++i)
    if (keep[i]) kept.push_back(static_cast<int>(i));
  c.primitives = static_cast<std::int64_t>(kept.size());
  const std::int64_t n = c.primitives;
  const RelationTests tests(scene, p.relations);
  c.no_grouping = kPerPair * (n * (n - 1) / 2);
  for (std::size_t a = 0; a < kept.size(); ++a)
    for (std::size_t b = a + 1; b < kept.size(); ++b) {
      const bool pl = tests.coplanar(kept[a], kept[b]);
      const bool col = tests.cocolour(kept[a], kept[b]);
      c.no_grouping_pl += pl ? kPerPair : 0;
      c.no_grouping_col += col ? kPerPair : 0;
      c.no_grouping_pl_col += (pl && col) ? kPerPair : 0;
    }

  const Grouping g = group_primitives(scene, p.grouping, keep);
  c.large_groups = static_cast<std::int64_t>(g.large_groups.size());
  const GroupedRelations r = grouped_relations(scene, g, tests);
  for_each_large_group_pair(g, p.grouping, [&](int a, int b) {
    bool any = false, pl = false, col = false, pl_col = false;
    for_each_primitive_pair(g, a, b, [&](int i, int j) {
      any = true;
      const std::uint8_t bits = small_group_relations(g, r, i, j);
      pl |= (bits & kCop) != 0;
      col |= (bits & kCoc) != 0;
      pl_col |= bits == (kCop | kCoc);
      return !(pl && col && pl_col);
    });
    c.grouping += any ? kPerPair : 0;
    c.grouping_pl += pl ? kPerPair : 0;
    c.grouping_col += col ? kPerPair : 0;
    c.grouping_pl_col += pl_col ? kPerPair : 0;
  });
  return c;
}

namespace {

bool spans_plane(const vision::Primitive3D& a, const vision::Primitive3D& b) {
  const Eigen::Vector3d v = b.position - a.position;
  if (v.norm() < kRepresentativeMinDistance) return false;
  const Eigen::Vector3d d = v.normalized();
  return std::max(a.orientation.normalized().cross(d).norm(), b.orientation.normalized().cross(d).norm()) >=
         kRepresentativeMinSine;
}

void append_pair(std::vector<EgaHypothesis>& out, const vision::SceneRepresentation& scene, int i, int j,
                 const Eigen::Vector3d& camera_centre, const AarnoEgaParams& p) {
  for (const AarnoEga& e : aarno_egas(scene.primitives[i], scene.primitives[j], camera_centre, p)) {
    EgaHypothesis h;
    h.grasp = to_hypothesis(e, p.tcp_depth_offset);
    h.ega_type = e.type;
    h.definition = EgaDefinition::aarno2007;
    h.primitive_i = i;
    h.primitive_j = j;
    h.primitive_at = e.at < 0 ? -1 : (e.at == 0 ? i : j);
    out.push_back(std::move(h));
  }
}

}  // namespace

std::vector<EgaHypothesis> aarno_hypotheses(const vision::SceneRepresentation& scene,
                                            const Eigen::Vector3d& camera_centre, const AarnoPipelineParams& p,
                                            std::size_t max_hypotheses) {
  std::vector<EgaHypothesis> out;
  const std::vector<bool> keep = roi_mask(scene, p);
  const std::uint8_t required = required_bits(p.combination);
  const RelationTests tests(scene, p.relations);
  if (!p.use_grouping) {
    const int n = static_cast<int>(scene.primitives.size());
    for (int i = 0; i < n; ++i) {
      if (!keep[i]) continue;
      for (int j = i + 1; j < n; ++j) {
        if (!keep[j]) continue;
        if (p.combination.coplanarity && !tests.coplanar(i, j)) continue;
        if (p.combination.cocolority && !tests.cocolour(i, j)) continue;
        if (out.size() + 8 > max_hypotheses)
          throw std::length_error("aarno_hypotheses without grouping: more than " + std::to_string(max_hypotheses) +
                                  " hypotheses; use count_aarno_hypotheses");
        append_pair(out, scene, i, j, camera_centre, p.ega);
      }
    }
    return out;
  }
  const Grouping g = group_primitives(scene, p.grouping, keep);
  const GroupedRelations r = grouped_relations(scene, g, tests);
  for_each_large_group_pair(g, p.grouping, [&](int a, int b) {
    int best_i = -1, best_j = -1;
    double best_cop = -1;
    for_each_primitive_pair(g, a, b, [&](int i, int j) {
      if ((small_group_relations(g, r, i, j) & required) != required) return true;
      if (!spans_plane(scene.primitives[i], scene.primitives[j])) return true;
      const double cop = vision::coplanarity(scene.primitives[i], scene.primitives[j]);
      if (cop > best_cop) {
        best_cop = cop;
        best_i = i;
        best_j = j;
      }
      return true;
    });
    if (best_i >= 0) append_pair(out, scene, best_i, best_j, camera_centre, p.ega);
  });
  return out;
}

// --- The thesis pipeline -----------------------------------------------------

PopovicPipelineResult popovic_hypotheses(const vision::SceneRepresentation& scene,
                                         const Eigen::Vector3d& camera_centre, const PopovicPipelineParams& p) {
  PopovicPipelineResult result;
  result.contours = static_cast<int>(scene.contours.size());
  const auto pairs = vision::similar_contour_pairs(scene, p.similarity);
  result.similar_contour_pairs = static_cast<int>(pairs.size());
  for (const auto& pair : pairs) {
    const int i = vision::parent_primitive(scene.contours[pair.contour_a]);
    const int j = vision::parent_primitive(scene.contours[pair.contour_b]);
    if (i < 0 || j < 0) continue;
    if (!p.roi.contains(scene.primitives[i].position) || !p.roi.contains(scene.primitives[j].position)) {
      ++result.discarded_parent_pairs;
      continue;
    }
    ++result.parent_pairs;
    for (EgaHypothesis& h : popovic_egas(scene.primitives[i], scene.primitives[j], camera_centre, p.ega, i, j)) {
      h.contour_i = pair.contour_a;
      h.contour_j = pair.contour_b;
      result.hypotheses.push_back(std::move(h));
    }
  }
  return result;
}

EgaGeneration generate_egas(const vision::SceneRepresentation& scene, const Eigen::Vector3d& camera_centre,
                            const EgaParams& p) {
  EgaGeneration g;
  if (p.definition == EgaDefinition::popovic2008) {
    g.popovic_stats = popovic_hypotheses(scene, camera_centre, p.popovic);
    g.hypotheses = std::move(g.popovic_stats.hypotheses);
    g.popovic_stats.hypotheses.clear();
    g.hypotheses_no_grouping = static_cast<std::int64_t>(g.hypotheses.size());
    return g;
  }
  g.aarno_counts = count_aarno_hypotheses(scene, p.aarno);
  g.hypotheses_no_grouping = g.aarno_counts.count(false, p.aarno.combination);
  g.hypotheses = aarno_hypotheses(scene, camera_centre, p.aarno);
  return g;
}

}  // namespace oac::grasp
