#include "grasp/hand_grasp.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include <Eigen/Eigenvalues>

#include "core/paths.hpp"
#include "sim/world.hpp"
#include "sim/mjcf_text.hpp"

namespace oac::grasp {

namespace {

constexpr std::array<const char*, 5> kFingers = {"thumb", "index", "middle", "ring", "pinky"};

}  // namespace

const std::array<const char*, kHandLinks>& hand_link_names() {
  static const std::array<const char*, kHandLinks> names = {
      "palm1",         "palm2",          "thumb_proximal", "thumb_distal", "index_proximal", "index_distal",
      "middle_proximal", "middle_distal", "ring_proximal",  "ring_distal",  "pinky_proximal", "pinky_distal"};
  return names;
}

// --- Targets -----------------------------------------------------------------

GraspTarget make_grasp_target(TriangleMesh mesh) {
  if (mesh.vertices.empty() || mesh.triangles.empty()) throw std::invalid_argument("make_grasp_target: empty mesh");
  GraspTarget t;
  // Closed if every undirected edge is shared by exactly two triangles.
  std::map<std::pair<int, int>, int> edges;
  double volume = 0, area = 0;
  Eigen::Vector3d vol_moment = Eigen::Vector3d::Zero(), area_moment = Eigen::Vector3d::Zero();
  for (const auto& tri : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(tri[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(tri[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(tri[2])];
    const double v = a.dot(b.cross(c)) / 6.0;  // signed tetrahedron with the origin
    volume += v;
    vol_moment += v * (a + b + c) / 4.0;
    const double ar = 0.5 * (b - a).cross(c - a).norm();
    area += ar;
    area_moment += ar * (a + b + c) / 3.0;
    for (int k = 0; k < 3; ++k) {
      const int i = tri[static_cast<std::size_t>(k)], j = tri[static_cast<std::size_t>((k + 1) % 3)];
      ++edges[{std::min(i, j), std::max(i, j)}];
    }
  }
  const bool closed = std::all_of(edges.begin(), edges.end(), [](const auto& e) { return e.second == 2; });
  if (closed && std::abs(volume) > 1e-12 * std::pow(std::sqrt(area), 3))
    t.centre_of_mass = vol_moment / volume;
  else
    t.centre_of_mass = area_moment / std::max(area, 1e-300);
  t.r_max = max_radius(mesh.vertices, t.centre_of_mass);
  t.mesh = std::move(mesh);
  return t;
}

TriangleMesh scaled_to_size(const TriangleMesh& mesh, double size) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double extent = (hi - lo).maxCoeff();
  if (!(extent > 0)) throw std::invalid_argument("scaled_to_size: degenerate mesh");
  TriangleMesh out = mesh;
  for (auto& v : out.vertices) v *= size / extent;
  return out;
}

std::vector<std::vector<Eigen::Vector3d>> surface_patches(const TriangleMesh& mesh, double cell, double thickness) {
  std::map<std::tuple<long, long, long>, std::vector<int>> cells;  // ordered: deterministic
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& tri = mesh.triangles[i];
    const Eigen::Vector3d c = (mesh.vertices[static_cast<std::size_t>(tri[0])] + mesh.vertices[static_cast<std::size_t>(tri[1])] +
                               mesh.vertices[static_cast<std::size_t>(tri[2])]) / 3.0;
    cells[{std::lround(std::floor(c.x() / cell)), std::lround(std::floor(c.y() / cell)), std::lround(std::floor(c.z() / cell))}]
        .push_back(static_cast<int>(i));
  }
  std::vector<std::vector<Eigen::Vector3d>> out;
  out.reserve(cells.size());
  for (const auto& [key, tris] : cells) {
    std::vector<Eigen::Vector3d> pts;
    for (int i : tris) {
      const auto& tri = mesh.triangles[static_cast<std::size_t>(i)];
      const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(tri[0])];
      const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(tri[1])];
      const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(tri[2])];
      const Eigen::Vector3d nrm = (b - a).cross(c - a);
      const Eigen::Vector3d unit = nrm.norm() > 0 ? Eigen::Vector3d(nrm.normalized()) : Eigen::Vector3d::Zero();
      for (const auto* v : {&a, &b, &c}) {
        pts.push_back(*v);
        if (thickness > 0) pts.push_back(*v - thickness * unit);
      }
    }
    out.push_back(std::move(pts));
  }
  return out;
}

// --- The evaluator --------------------------------------------------------------

namespace {

// The evaluation model: the object's patch meshes (assets, geoms; empty for
// the hand-only kinematics model) in a static body, then the hand on a free
// joint. The hand's part of the text is the same with or without the object,
// so both models compute the same hand poses.
std::string evaluation_mjcf(const std::string& assets, const std::string& geoms, const HandGraspParams& params) {
  const auto root = mjcf_dir();
  // The hand fragment inline; unless `pads_collide`, the pads' rubber tips
  // are left out of the collisions (the distal links' boxes touch instead,
  // 3 mm further in): 20 geoms fewer per collision call.
  std::string hand = oac::read_text_file(root / "hands/karlsruhe_hand.xml");
  for (const char* tag : {"<mujocoinclude>", "</mujocoinclude>"}) hand.erase(hand.find(tag), std::string(tag).size());
  if (!params.pads_collide) {
    const std::string from = "class=\"tactile_tip\" contype=\"2\" conaffinity=\"1\"", to = "class=\"tactile_tip\" contype=\"0\" conaffinity=\"0\"";
    for (auto at = hand.find(from); at != std::string::npos; at = hand.find(from, at)) hand.replace(at, from.size(), to);
  }
  std::ostringstream o;
  o << "<mujoco model=\"hand_grasp\">\n"
    << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
    << "  <option timestep=\"0.001\" gravity=\"0 0 0\" cone=\"elliptic\"/>\n"
    << "  <size nconmax=\"2000\" njmax=\"4000\"/>\n"
    << "  <include file=\"" << (root / "scenes/defaults.xml").string() << "\"/>\n"
    << "  <include file=\"" << (root / "scenes/assets.xml").string() << "\"/>\n";
  if (!assets.empty()) o << "  <asset>\n" << assets << "  </asset>\n";
  o << "  <worldbody>\n";
  if (!geoms.empty()) o << "    <body name=\"grasp_object\">\n" << geoms << "    </body>\n";
  o << "    <body name=\"hand_root\">\n"
    << "      <freejoint name=\"hand_root\"/>\n"
    << hand << "\n"
    << "    </body>\n"
    << "  </worldbody>\n"
    << "  <include file=\"" << (root / "hands/karlsruhe_hand.top.xml").string() << "\"/>\n"
    << "</mujoco>\n";
  return o.str();
}

// The hand alone, for the kinematics of direct_collision (mj_kinematics of
// the full model would also place every patch geom on every step). One per
// process and pads setting; read-only, shared.
std::shared_ptr<const mjModel> hand_kinematics_model(const HandGraspParams& params) {
  static std::mutex mutex;
  static std::map<bool, std::shared_ptr<const mjModel>> models;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& model = models[params.pads_collide];
  if (!model) model = sim::compile_mjcf(evaluation_mjcf("", "", params));
  return model;
}

}  // namespace

std::string HandGraspEvaluator::mjcf(const GraspTarget& target, const HandGraspParams& params) {
  // Each patch is thickened inward (against its triangles' normals) by a
  // fraction of the cell, so that flat patches still have a volume MuJoCo
  // can compile and collide; the outer surface stays where it is.
  const double thickness = 0.25 * params.patch_cell;
  std::ostringstream assets, geoms;
  int n = 0;
  for (const auto& pts : surface_patches(target.mesh, params.patch_cell, thickness)) {
    // The patch must span 3D for MuJoCo's hull: a degenerate one (all on one
    // line, or zero-area triangles) is skipped.
    Eigen::Vector3d lo = pts.front(), hi = pts.front();
    for (const auto& p : pts) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : pts) mean += p;
    mean /= static_cast<double>(pts.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov / static_cast<double>(pts.size()));
    if (!(eig.eigenvalues()(0) > 1e-12)) continue;  // (1 µm)^2 spread in the thinnest direction
    assets << "    <mesh name=\"patch_" << n << "\" vertex=\"";
    for (const auto& p : pts)
      assets << sim::mjcf_number(p.x()) << ' ' << sim::mjcf_number(p.y()) << ' ' << sim::mjcf_number(p.z()) << ' ';
    assets << "\"/>\n";
    // All patches in one static body. (One body per patch was slower,
    // 2.2.2's broadphase sorts the bodies on every call, and its body boxes
    // ignore the margin, so contacts within the margin went missing.)
    geoms << "      <geom name=\"patch_" << n << "\" type=\"mesh\" mesh=\"patch_" << n
          << "\" contype=\"1\" conaffinity=\"1\" condim=\"3\" margin=\"" << sim::mjcf_number(params.contact_margin) << "\" friction=\""
          << sim::mjcf_number(params.object_friction) << " 0.005 0.0001\" rgba=\"0.7 0.6 0.4 1\" group=\"2\"/>\n";
    ++n;
  }
  return evaluation_mjcf(assets.str(), geoms.str(), params);
}

HandGraspEvaluator::HandGraspEvaluator(const GraspTarget& target, const HandGraspParams& params)
    : HandGraspEvaluator(target, params, sim::compile_mjcf(mjcf(target, params))) {}

HandGraspEvaluator::HandGraspEvaluator(const GraspTarget& target, const HandGraspParams& params,
                                       std::shared_ptr<const mjModel> model)
    : target_(target), params_(params), model_(std::move(model)) {
  const mjModel* m = model_.get();
  data_ = mj_makeData(m);
  const int free_joint = mj_name2id(m, mjOBJ_JOINT, "hand_root");
  free_qpos_ = m->jnt_qposadr[free_joint];
  for (std::size_t f = 0; f < kFingers.size(); ++f)
    for (int j = 0; j < 2; ++j) {
      const std::string name = std::string("karlsruhe_") + kFingers[f] + "_j" + std::to_string(j);
      const int id = mj_name2id(m, mjOBJ_JOINT, name.c_str());
      if (id < 0) throw std::runtime_error("hand model has no joint " + name);
      joint_qpos_[2 * f + static_cast<std::size_t>(j)] = m->jnt_qposadr[id];
      joint_max_[2 * f + static_cast<std::size_t>(j)] = m->jnt_range[2 * id + 1];
    }
  link_of_body_.assign(static_cast<std::size_t>(m->nbody), -1);
  const auto set_link = [&](const std::string& body, int link) {
    const int id = mj_name2id(m, mjOBJ_BODY, body.c_str());
    if (id < 0) throw std::runtime_error("hand model has no body " + body);
    link_of_body_[static_cast<std::size_t>(id)] = link;
  };
  set_link("hand_root", 0);
  set_link("karlsruhe_hand", 0);
  set_link("karlsruhe_palm1", 0);
  set_link("karlsruhe_palm2", 1);
  for (std::size_t f = 0; f < kFingers.size(); ++f) {
    set_link(std::string("karlsruhe_") + kFingers[f] + "_proximal", 2 + 2 * static_cast<int>(f));
    set_link(std::string("karlsruhe_") + kFingers[f] + "_distal", 3 + 2 * static_cast<int>(f));
  }
  object_geom_.assign(static_cast<std::size_t>(m->ngeom), false);
  for (int g = 0; g < m->ngeom; ++g) {
    const char* gname = mj_id2name(m, mjOBJ_GEOM, g);
    object_geom_[static_cast<std::size_t>(g)] = gname != nullptr && std::string(gname).rfind("patch_", 0) == 0;
  }
  // The GCP in the hand root's frame, and the open hand's reach from it.
  mj_resetData(m, data_);
  mj_kinematics(m, data_);
  const int gcp = mj_name2id(m, mjOBJ_SITE, "karlsruhe_gcp");
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = data_->site_xmat[9 * gcp + 3 * i + j];
  const Eigen::Vector3d p(data_->site_xpos[3 * gcp], data_->site_xpos[3 * gcp + 1], data_->site_xpos[3 * gcp + 2]);
  root_from_gcp_.linear() = r;
  root_from_gcp_.translation() = p;
  hand_reach_ = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (link_of_body_[static_cast<std::size_t>(m->geom_bodyid[g])] < 0) continue;
    const Eigen::Vector3d c(data_->geom_xpos[3 * g], data_->geom_xpos[3 * g + 1], data_->geom_xpos[3 * g + 2]);
    hand_reach_ = std::max(hand_reach_, (c - p).norm() + m->geom_rbound[g]);
  }

  // direct_collision: what mj_collision would pair. The object is welded to
  // the world (its geoms' poses, set by the mj_kinematics above, never
  // change); hand geoms join if their contype/conaffinity meet the object's
  // and MuJoCo has a collision function for the pair.
  if (m->opt.enableflags & mjENBL_OVERRIDE) throw std::runtime_error("hand grasp model: contact override is not supported");
  for (int g = 0; g < m->ngeom; ++g) {
    if (!object_geom_[static_cast<std::size_t>(g)]) continue;
    if (m->body_weldid[m->geom_bodyid[g]] != 0) throw std::runtime_error("hand grasp model: the object must be static");
    object_geoms_.push_back(g);
    for (int k = 0; k < 3; ++k) object_centres_.push_back(data_->geom_xpos[3 * g + k]);
    object_rbound_.push_back(m->geom_rbound[g]);
  }
  const auto pairs_with_object = [&](int g) {
    for (int o : object_geoms_) {
      const bool compatible = (m->geom_contype[g] & m->geom_conaffinity[o]) || (m->geom_contype[o] & m->geom_conaffinity[g]);
      const int t1 = std::min(m->geom_type[g], m->geom_type[o]), t2 = std::max(m->geom_type[g], m->geom_type[o]);
      if (compatible && mjCOLLISIONFUNC[t1][t2]) return true;
    }
    return false;
  };
  for (int b = 0; b < m->nbody; ++b) {
    const int link = link_of_body_[static_cast<std::size_t>(b)];
    if (link < 0) continue;
    HandBody body;
    body.link = link;
    for (int g = m->body_geomadr[b]; g < m->body_geomadr[b] + m->body_geomnum[b]; ++g) {
      if (!pairs_with_object(g)) continue;
      body.geoms.push_back(g);
      max_margin_ = std::max(max_margin_, static_cast<double>(m->geom_margin[g]));
    }
    if (!body.geoms.empty()) hand_bodies_.push_back(std::move(body));
  }
  for (int o : object_geoms_) max_margin_ = std::max(max_margin_, static_cast<double>(m->geom_margin[o]));
  // The boxes of the pre-test (boxes_apart): an object mesh geom's box from
  // its vertices (MuJoCo collides its convex hull), in the geom frame.
  const double grow = max_margin_ + 1e-4;
  for (int o : object_geoms_) {
    Eigen::Matrix3d axes;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) axes(i, j) = data_->geom_xmat[9 * o + 3 * i + j];
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(-m->geom_rbound[o]), hi = -lo;
    if (m->geom_type[o] == mjGEOM_MESH && m->geom_dataid[o] >= 0) {
      const int mesh = m->geom_dataid[o];
      lo = Eigen::Vector3d::Constant(1e300);
      hi = -lo;
      for (int v = m->mesh_vertadr[mesh]; v < m->mesh_vertadr[mesh] + m->mesh_vertnum[mesh]; ++v) {
        const Eigen::Vector3d p(m->mesh_vert[3 * v], m->mesh_vert[3 * v + 1], m->mesh_vert[3 * v + 2]);
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    }
    const Eigen::Vector3d centre(data_->geom_xpos[3 * o], data_->geom_xpos[3 * o + 1], data_->geom_xpos[3 * o + 2]);
    object_axes_.push_back(axes);
    object_box_centre_.push_back(centre + axes * (0.5 * (lo + hi)));
    object_box_half_.push_back(0.5 * (hi - lo) + Eigen::Vector3d::Constant(grow));
  }
  hand_half_.assign(static_cast<std::size_t>(m->ngeom), Eigen::Vector3d::Zero());
  for (int g = 0; g < m->ngeom; ++g) {
    const mjtNum* size = m->geom_size + 3 * g;
    Eigen::Vector3d& h = hand_half_[static_cast<std::size_t>(g)];
    switch (m->geom_type[g]) {
      case mjGEOM_BOX:
      case mjGEOM_ELLIPSOID: h = Eigen::Vector3d(size[0], size[1], size[2]); break;
      case mjGEOM_SPHERE: h = Eigen::Vector3d::Constant(size[0]); break;
      case mjGEOM_CAPSULE: h = Eigen::Vector3d(size[0], size[0], size[0] + size[1]); break;
      case mjGEOM_CYLINDER: h = Eigen::Vector3d(size[0], size[0], size[1]); break;
      default: h = Eigen::Vector3d::Constant(m->geom_rbound[g]); break;  // a cube around the bounding sphere
    }
  }
  if (m->npair > 0 || m->nexclude > 0) throw std::runtime_error("hand grasp model: explicit contact pairs are not supported");

  if (params_.direct_collision) {
    kin_model_ = hand_kinematics_model(params_);
    const mjModel* k = kin_model_.get();
    kin_data_ = mj_makeData(k);
    kin_free_qpos_ = k->jnt_qposadr[mj_name2id(k, mjOBJ_JOINT, "hand_root")];
    for (std::size_t j = 0; j < joint_qpos_.size(); ++j) {
      const std::string name = std::string("karlsruhe_") + kFingers[j / 2] + "_j" + std::to_string(j % 2);
      kin_joint_qpos_[j] = k->jnt_qposadr[mj_name2id(k, mjOBJ_JOINT, name.c_str())];
    }
    for (const auto& body : hand_bodies_)
      for (int g : body.geoms) {
        const char* name = mj_id2name(m, mjOBJ_GEOM, g);
        const int kg = name ? mj_name2id(k, mjOBJ_GEOM, name) : -1;
        if (kg < 0) throw std::runtime_error("hand grasp model: the kinematics model has no geom like " + std::to_string(g));
        kin_geoms_.emplace_back(g, kg);
      }
  }
}

HandGraspEvaluator::~HandGraspEvaluator() {
  if (data_) mj_deleteData(data_);
  if (kin_data_) mj_deleteData(kin_data_);
}

void HandGraspEvaluator::place(const Eigen::Vector3d& gcp, const Eigen::Matrix3d& gcp_rotation,
                               const std::array<double, 10>& joints) {
  Eigen::Isometry3d world_from_gcp = Eigen::Isometry3d::Identity();
  world_from_gcp.linear() = gcp_rotation;
  world_from_gcp.translation() = gcp;
  const Eigen::Isometry3d world_from_root = world_from_gcp * root_from_gcp_.inverse();
  const Eigen::Quaterniond q(world_from_root.linear());
  const auto set = [&](mjData* d, int free_qpos, const std::array<int, 10>& joint_qpos) {
    double* qpos = d->qpos + free_qpos;
    for (int i = 0; i < 3; ++i) qpos[i] = world_from_root.translation()(i);
    qpos[3] = q.w();
    qpos[4] = q.x();
    qpos[5] = q.y();
    qpos[6] = q.z();
    for (std::size_t j = 0; j < joints.size(); ++j) d->qpos[joint_qpos[j]] = joints[j];
  };
  set(data_, free_qpos_, joint_qpos_);
  if (!kin_data_) {
    mj_kinematics(model_.get(), data_);
    return;
  }
  set(kin_data_, kin_free_qpos_, kin_joint_qpos_);
  mj_kinematics(kin_model_.get(), kin_data_);
  for (const auto& [g, kg] : kin_geoms_) {
    std::copy_n(kin_data_->geom_xpos + 3 * kg, 3, data_->geom_xpos + 3 * g);
    std::copy_n(kin_data_->geom_xmat + 9 * kg, 9, data_->geom_xmat + 9 * g);
  }
}

int HandGraspEvaluator::collide_pair(int hand_geom, int object_geom, mjContact* con) const {
  // mj_collideGeoms of MuJoCo 2.2.2 for a dynamic (non-<pair>) geom pair:
  // order by type, margin the larger of the two, the bounding-sphere test,
  // the type pair's collision function, then geoms, friction (priority or
  // the larger, at least mjMINMU) and the normal as mju_makeFrame leaves it.
  const mjModel* m = model_.get();
  int g1 = hand_geom, g2 = object_geom;
  if (m->geom_type[g1] > m->geom_type[g2]) std::swap(g1, g2);
  const mjfCollision collide = mjCOLLISIONFUNC[m->geom_type[g1]][m->geom_type[g2]];
  if (!collide) return 0;
  const mjtNum margin = std::max(m->geom_margin[g1], m->geom_margin[g2]);
  if (m->geom_rbound[g1] > 0 && m->geom_rbound[g2] > 0 &&
      mju_dist3(data_->geom_xpos + 3 * g1, data_->geom_xpos + 3 * g2) > m->geom_rbound[g1] + m->geom_rbound[g2] + margin)
    return 0;
  const int n = collide(m, data_, con, g1, g2, margin);
  mjtNum friction = 0;
  if (m->geom_priority[g1] != m->geom_priority[g2])
    friction = m->geom_friction[3 * (m->geom_priority[g1] > m->geom_priority[g2] ? g1 : g2)];
  else
    friction = std::max(m->geom_friction[3 * g1], m->geom_friction[3 * g2]);
  friction = std::max(static_cast<mjtNum>(mjMINMU), friction);
  for (int i = 0; i < n; ++i) {
    con[i].geom1 = g1;
    con[i].geom2 = g2;
    con[i].friction[0] = friction;
    mju_normalize3(con[i].frame);
  }
  return n;
}

bool HandGraspEvaluator::boxes_apart(int hand_geom, std::size_t k) const {
  // Separating-axis test of two oriented boxes (the 15 axes: each box's 3
  // face normals and the 9 edge cross products; Gottschalk et al. 1996).
  Eigen::Matrix3d a;  // the hand geom's axes as columns (geom_xmat is row-major)
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a(i, j) = data_->geom_xmat[9 * hand_geom + 3 * i + j];
  const Eigen::Vector3d& ha = hand_half_[static_cast<std::size_t>(hand_geom)];
  const Eigen::Vector3d& hb = object_box_half_[k];
  const Eigen::Matrix3d r = a.transpose() * object_axes_[k];
  const Eigen::Matrix3d ar = r.cwiseAbs().array() + 1e-12;
  const Eigen::Vector3d ca(data_->geom_xpos[3 * hand_geom], data_->geom_xpos[3 * hand_geom + 1], data_->geom_xpos[3 * hand_geom + 2]);
  const Eigen::Vector3d t = a.transpose() * (object_box_centre_[k] - ca);
  for (int i = 0; i < 3; ++i)
    if (std::abs(t(i)) > ha(i) + ar.row(i).dot(hb)) return true;
  for (int j = 0; j < 3; ++j)
    if (std::abs(r.col(j).dot(t)) > ar.col(j).dot(ha) + hb(j)) return true;
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double dist = std::abs(t(i2) * r(i1, j) - t(i1) * r(i2, j));
      const double ra = ha(i1) * ar(i2, j) + ha(i2) * ar(i1, j);
      const double rb = hb(j1) * ar(i, j2) + hb(j2) * ar(i, j1);
      if (dist > ra + rb) return true;
    }
  }
  return false;
}

std::array<double, kHandLinks> HandGraspEvaluator::link_distances(unsigned links) {
  const mjModel* m = model_.get();
  std::array<double, kHandLinks> dist;
  dist.fill(1e9);
  if (!params_.direct_collision) {
    mj_collision(m, data_);
    for (int i = 0; i < data_->ncon; ++i) {
      const mjContact& c = data_->contact[i];
      const bool o1 = object_geom_[static_cast<std::size_t>(c.geom1)], o2 = object_geom_[static_cast<std::size_t>(c.geom2)];
      if (o1 == o2) continue;
      const int hand_geom = o1 ? c.geom2 : c.geom1;
      const int link = link_of_body_[static_cast<std::size_t>(m->geom_bodyid[hand_geom])];
      if (link < 0) continue;
      dist[static_cast<std::size_t>(link)] = std::min(dist[static_cast<std::size_t>(link)], static_cast<double>(c.dist));
    }
    return dist;
  }
  mjContact con[mjMAXCONPAIR];
  const std::size_t objects = object_geoms_.size();
  for (const auto& body : hand_bodies_) {
    if (!(links >> body.link & 1u)) continue;
    double& d = dist[static_cast<std::size_t>(body.link)];
    for (int g : body.geoms) {
      // A cheap squared-distance test with some slack first; collide_pair
      // then applies MuJoCo's own bounding-sphere test exactly.
      const double* c = data_->geom_xpos + 3 * g;
      const double reach = m->geom_rbound[g] + max_margin_ + 1e-9;
      for (std::size_t k = 0; k < objects; ++k) {
        const double dx = object_centres_[3 * k] - c[0], dy = object_centres_[3 * k + 1] - c[1], dz = object_centres_[3 * k + 2] - c[2];
        const double r = reach + object_rbound_[k];
        if (dx * dx + dy * dy + dz * dz > r * r || boxes_apart(g, k)) continue;
        const int n = collide_pair(g, object_geoms_[k], con);
        for (int i = 0; i < n; ++i) d = std::min(d, static_cast<double>(con[i].dist));
      }
    }
  }
  return dist;
}

const std::vector<mjContact>& HandGraspEvaluator::hand_object_contacts() {
  contacts_.clear();
  if (!params_.direct_collision) {
    mj_collision(model_.get(), data_);
    contacts_.assign(data_->contact, data_->contact + data_->ncon);
    return contacts_;
  }
  // mj_collision's order: body pairs by (object body, hand body) id, so the
  // hand bodies in id order; within a pair the object's geoms outside, the
  // hand body's inside.
  const mjModel* m = model_.get();
  mjContact con[mjMAXCONPAIR];
  for (const auto& body : hand_bodies_) {
    for (std::size_t k = 0; k < object_geoms_.size(); ++k) {
      for (int g : body.geoms) {
        const double* c = data_->geom_xpos + 3 * g;
        const double dx = object_centres_[3 * k] - c[0], dy = object_centres_[3 * k + 1] - c[1], dz = object_centres_[3 * k + 2] - c[2];
        const double r = m->geom_rbound[g] + max_margin_ + 1e-9 + object_rbound_[k];
        if (dx * dx + dy * dy + dz * dz > r * r || boxes_apart(g, k)) continue;
        const int n = collide_pair(g, object_geoms_[k], con);
        contacts_.insert(contacts_.end(), con, con + n);
      }
    }
  }
  return contacts_;
}

HandGraspResult HandGraspEvaluator::evaluate(const GraspPose& pose) {
  HandGraspResult r;
  const mjModel* m = model_.get();
  Eigen::Matrix3d rot;
  const Eigen::Vector3d z = pose.approach.normalized();
  Eigen::Vector3d y = pose.spread - pose.spread.dot(z) * z;
  if (y.norm() < 1e-9) y = z.unitOrthogonal();
  y.normalize();
  rot.col(0) = y.cross(z);
  rot.col(1) = y;
  rot.col(2) = z;
  std::array<double, 10> joints{};
  const Eigen::Vector3d& com = target_.centre_of_mass;
  const double start = (pose.target - com).norm() + target_.r_max + params_.start_clearance;
  const Eigen::Vector3d gcp0 = pose.target - z * start;
  const auto min_dist = [](const std::array<double, kHandLinks>& d) { return *std::min_element(d.begin(), d.end()); };

  place(gcp0, rot, joints);
  ++r.collision_calls;
  if (min_dist(link_distances()) < 0) return r;  // the start pose collides: no grasp
  r.start_free = true;

  // Travel that cannot touch: until the hand's bounding sphere meets the
  // object's (|gcp0 + z s - com| = r_max + reach).
  const Eigen::Vector3d w = gcp0 - com;
  const double reach = target_.r_max + hand_reach_;
  const double b = w.dot(z), c = w.squaredNorm() - reach * reach;
  const double disc = b * b - c;
  if (disc < 0) return r;  // the approach line misses the object
  const double s_enter = std::max(0.0, -b - std::sqrt(disc));
  const double s_leave = -b + std::sqrt(disc);
  double s_free = s_enter, s = s_enter;
  bool hit = false;
  while (s <= s_leave) {
    place(gcp0 + z * s, rot, joints);
    ++r.collision_calls;
    const double d = min_dist(link_distances());
    if (d < params_.contact_margin) {
      hit = true;
      if (d >= 0) s_free = s;
      break;
    }
    s_free = s;
    s += params_.approach_step;
  }
  if (!hit) return r;
  // Bisect between the last free position and the first penetrating one.
  double s_bad = s;
  if (s_free < s_bad) {
    while (s_bad - s_free > params_.approach_tolerance) {
      const double mid = 0.5 * (s_free + s_bad);
      place(gcp0 + z * mid, rot, joints);
      ++r.collision_calls;
      if (min_dist(link_distances()) < 0)
        s_bad = mid;
      else
        s_free = mid;
    }
  }
  r.touched = true;
  r.travel = std::max(0.0, s_free - params_.retreat);
  const Eigen::Vector3d gcp = gcp0 + z * r.travel;

  // Auto-grasp: per finger, phase 0 moves both joints (coupled), phase 1 the
  // distal one (the proximal link touched), phase 2 done.
  std::array<int, 5> phase{};
  std::array<double, 5> step;
  step.fill(params_.close_step);
  for (int iter = 0; iter < 2000; ++iter) {
    bool moving = false;
    std::array<double, 10> trial = joints;
    for (std::size_t f = 0; f < 5; ++f) {
      if (phase[f] == 2) continue;
      moving = true;
      const std::size_t j0 = 2 * f, j1 = j0 + 1;
      if (phase[f] == 0) {
        const double ds = std::min(step[f], joint_max_[j0] - joints[j0]);
        trial[j0] = joints[j0] + ds;
        trial[j1] = std::min(joint_max_[j1], joints[j1] + ds);
      } else {
        trial[j1] = std::min(joint_max_[j1], joints[j1] + step[f]);
      }
    }
    if (!moving) break;
    place(gcp, rot, trial);
    ++r.collision_calls;
    unsigned moving_links = 0;
    for (std::size_t f = 0; f < 5; ++f)
      if (phase[f] != 2) moving_links |= 3u << (2 + 2 * f);
    const auto d = link_distances(moving_links);
    for (std::size_t f = 0; f < 5; ++f) {
      if (phase[f] == 2) continue;
      const std::size_t j0 = 2 * f, j1 = j0 + 1;
      const double dp = d[2 + 2 * f], dd = d[3 + 2 * f];
      if (std::min(dp, dd) < 0) {  // this finger went into the object: undo, smaller step
        step[f] *= 0.5;
        if (step[f] < params_.min_close_step) {
          // Touching to within a step: the link that went in stops.
          if (phase[f] == 0 && dp < 0 && dd >= 0) {
            phase[f] = 1;
            step[f] = params_.close_step;
          } else {
            phase[f] = 2;
          }
        }
        continue;
      }
      joints[j0] = trial[j0];
      joints[j1] = trial[j1];
      if (dd < params_.contact_margin) {
        phase[f] = 2;
      } else if (phase[f] == 0 && (dp < params_.contact_margin || joints[j0] >= joint_max_[j0])) {
        phase[f] = 1;
        step[f] = params_.close_step;
      } else if (phase[f] == 1 && joints[j1] >= joint_max_[j1]) {
        phase[f] = 2;
      } else if (phase[f] == 0 && joints[j1] >= joint_max_[j1] && joints[j0] >= joint_max_[j0]) {
        phase[f] = 2;
      }
    }
  }
  r.joints = joints;

  // The closed hand's contacts, merged per link.
  place(gcp, rot, joints);
  const std::vector<mjContact>& contacts = hand_object_contacts();
  ++r.collision_calls;
  struct Acc {
    Eigen::Vector3d pos = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
    double friction = 0;
    int n = 0;
  };
  std::array<Acc, kHandLinks> acc;
  for (const mjContact& c : contacts) {
    const bool o1 = object_geom_[static_cast<std::size_t>(c.geom1)], o2 = object_geom_[static_cast<std::size_t>(c.geom2)];
    if (o1 == o2 || c.dist >= params_.contact_margin) continue;
    const int hand_geom = o1 ? c.geom2 : c.geom1;
    const int link = link_of_body_[static_cast<std::size_t>(m->geom_bodyid[hand_geom])];
    if (link < 0) continue;
    ++r.raw_contacts;
    // frame[0..2] points from geom1 to geom2; the finger pushes into the object.
    Eigen::Vector3d n(c.frame[0], c.frame[1], c.frame[2]);
    if (o1) n = -n;
    auto& a = acc[static_cast<std::size_t>(link)];
    a.pos += Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]);
    a.normal += n;
    a.friction += c.friction[0];
    ++a.n;
  }
  for (int link = 0; link < kHandLinks; ++link) {
    const auto& a = acc[static_cast<std::size_t>(link)];
    if (a.n == 0 || a.normal.norm() < 1e-9) continue;
    Contact ct;
    ct.position = a.pos / a.n;
    ct.normal = a.normal.normalized();
    ct.friction = a.friction / a.n;
    r.contacts.push_back(ct);
    r.contact_links.push_back(link);
  }
  if (r.contacts.empty()) return r;
  if (params_.skip_hull_without_closure) {
    r.quality = force_closure_quality(r.contacts, com, target_.r_max, params_.quality);
    r.hull_skipped = r.quality.hull_skipped;  // not force closure for certain; V not computed
  } else {
    r.quality = grasp_quality(r.contacts, com, target_.r_max, params_.quality);
  }
  return r;
}

namespace {

// Whether the origin lies strictly inside the convex hull of 3D points: if
// not, some plane through the origin has every point on one side, and such a
// plane can be turned about the origin until it holds two of the points, so
// the candidate normals ±(p_i × p_j) decide it.
bool origin_strictly_inside(const std::vector<Eigen::Vector3d>& pts) {
  if (pts.size() < 4) return false;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  double scale = 0;
  for (const auto& p : pts) {
    scatter += p * p.transpose();
    scale = std::max(scale, p.squaredNorm());
  }
  if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvalues()(0) <= 1e-12 * scale * static_cast<double>(pts.size()))
    return false;  // flat or less: no interior
  const double tol = 1e-12 * scale;
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i + 1; j < pts.size(); ++j) {
      const Eigen::Vector3d u = pts[i].cross(pts[j]);
      if (u.squaredNorm() <= 1e-18 * scale * scale) continue;
      bool all_le = true, all_ge = true;
      for (const auto& p : pts) {
        const double d = u.dot(p);
        all_le = all_le && d <= tol;
        all_ge = all_ge && d >= -tol;
        if (!all_le && !all_ge) break;
      }
      if (all_le || all_ge) return false;
    }
  return true;
}

}  // namespace

bool may_be_force_closure(const std::vector<Contact>& contacts, const Eigen::Vector3d& centre_of_mass, double r_max,
                          int friction_edges) {
  // The origin inside the 6D hull implies it inside both 3D projections
  // (forces, torques) of it, which are the hulls of the projected wrenches.
  std::vector<Eigen::Vector3d> forces, torques;
  for (const auto& c : contacts)
    for (const auto& w : contact_wrenches(c, centre_of_mass, r_max, friction_edges)) {
      forces.push_back(w.head<3>());
      torques.push_back(w.tail<3>());
    }
  return origin_strictly_inside(forces) && origin_strictly_inside(torques);
}

// --- Hypotheses -----------------------------------------------------------------

std::vector<BoxFace> box_faces(const OrientedBox& box, int box_index) {
  std::vector<BoxFace> faces;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {1, -1}) {
      BoxFace f;
      f.box = box_index;
      f.axis = axis;
      f.sign = sign;
      f.normal = sign * box.rotation.col(axis);
      f.centre = box.center + box.half_extents(axis) * f.normal;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      f.edge_u = box.rotation.col(u);
      f.edge_v = box.rotation.col(v);
      f.half_size = Eigen::Vector2d(box.half_extents(u), box.half_extents(v));
      faces.push_back(f);
    }
  return faces;
}

std::vector<GraspPose> face_grasps(const BoxFace& face) {
  std::vector<GraspPose> out;
  for (const Eigen::Vector3d& s : {face.edge_u, face.edge_v, Eigen::Vector3d(-face.edge_u), Eigen::Vector3d(-face.edge_v)}) {
    GraspPose p;
    p.approach = -face.normal;
    p.spread = s;
    p.target = face.centre;
    out.push_back(p);
  }
  return out;
}

FaceSelection graspable_faces(const std::vector<OrientedBox>& boxes, const FaceFilter& filter) {
  FaceSelection sel;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    for (const auto& face : box_faces(boxes[b], static_cast<int>(b))) {
      ++sel.total;
      if (!std::isnan(filter.table_z) && face.normal.z() < -std::cos(M_PI / 6) &&
          face.centre.z() < filter.table_z + filter.probe) {
        ++sel.on_table;
        continue;
      }
      int inside = 0;
      for (const auto& [du, dv] : std::array<std::pair<double, double>, 5>{{{0, 0}, {0.5, 0.5}, {0.5, -0.5}, {-0.5, 0.5}, {-0.5, -0.5}}}) {
        const Eigen::Vector3d probe = face.centre + du * face.half_size.x() * face.edge_u + dv * face.half_size.y() * face.edge_v +
                                      filter.probe * face.normal;
        for (std::size_t o = 0; o < boxes.size(); ++o) {
          if (o == b) continue;
          const Eigen::Vector3d local = boxes[o].to_local(probe);
          if ((local.cwiseAbs() - boxes[o].half_extents).maxCoeff() <= filter.probe) {
            ++inside;
            break;
          }
        }
      }
      if (inside >= 3) {
        ++sel.occluded;
        continue;
      }
      sel.graspable.push_back(face);
    }
  }
  return sel;
}

std::size_t spherical_grasp_count(double step_deg) {
  const int steps = static_cast<int>(std::lround(180.0 / step_deg));
  if (steps < 1 || std::abs(steps * step_deg - 180.0) > 1e-9) throw std::invalid_argument("spherical grasps: the step must divide 180 deg");
  const std::size_t around = static_cast<std::size_t>(2 * steps);
  return (static_cast<std::size_t>(steps - 1) * around + 2) * around;
}

std::vector<GraspPose> spherical_grasps(const Eigen::Vector3d& centre, double step_deg) {
  const int steps = static_cast<int>(std::lround(180.0 / step_deg));
  spherical_grasp_count(step_deg);  // validates the step
  const double step = step_deg * M_PI / 180.0;
  std::vector<Eigen::Vector3d> directions;  // from the centre out to the GCP's start
  directions.push_back(Eigen::Vector3d::UnitZ());
  for (int i = 1; i < steps; ++i)
    for (int k = 0; k < 2 * steps; ++k) {
      const double polar = i * step, az = k * step;
      directions.emplace_back(std::sin(polar) * std::cos(az), std::sin(polar) * std::sin(az), std::cos(polar));
    }
  directions.push_back(-Eigen::Vector3d::UnitZ());
  std::vector<GraspPose> out;
  out.reserve(directions.size() * static_cast<std::size_t>(2 * steps));
  for (const auto& dir : directions) {
    const Eigen::Vector3d approach = -dir;
    // A reference spread axis perpendicular to the approach, then turned about it.
    Eigen::Vector3d ref = approach.cross(Eigen::Vector3d::UnitZ());
    if (ref.norm() < 1e-9) ref = Eigen::Vector3d::UnitY();
    ref.normalize();
    const Eigen::Vector3d ref2 = approach.cross(ref);
    for (int k = 0; k < 2 * steps; ++k) {
      const double a = k * step;
      GraspPose p;
      p.approach = approach;
      p.spread = std::cos(a) * ref + std::sin(a) * ref2;
      p.target = centre;
      out.push_back(p);
    }
  }
  return out;
}

// --- Task semantics -----------------------------------------------------------------

GraspTask parse_grasp_task(const std::string& name) {
  if (name == "move_stably") return GraspTask::MoveStably;
  if (name == "show_to_camera") return GraspTask::ShowToCamera;
  if (name == "hand_over") return GraspTask::HandOver;
  throw std::invalid_argument("unknown grasp task '" + name + "' (move_stably, show_to_camera, hand_over)");
}

const char* grasp_task_name(GraspTask task) {
  switch (task) {
    case GraspTask::MoveStably: return "move_stably";
    case GraspTask::ShowToCamera: return "show_to_camera";
    case GraspTask::HandOver: return "hand_over";
  }
  return "?";
}

int box_for_task(const std::vector<OrientedBox>& boxes, GraspTask task, const Eigen::Vector3d& object_centre) {
  int best = -1;
  double best_value = 0;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    double value = 0;
    switch (task) {
      case GraspTask::MoveStably: value = boxes[i].volume(); break;
      case GraspTask::ShowToCamera: value = -boxes[i].volume(); break;
      case GraspTask::HandOver: value = (boxes[i].center - object_centre).norm(); break;
    }
    if (best < 0 || value > best_value) {
      best = static_cast<int>(i);
      best_value = value;
    }
  }
  return best;
}

}  // namespace oac::grasp
