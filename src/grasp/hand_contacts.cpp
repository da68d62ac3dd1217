// The hand's contacts with the object, directly through MuJoCo's
// narrow-phase functions or by mj_collision (hand_contacts.hpp).
#include "grasp/hand_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace oac::grasp {

const std::array<const char*, kHandLinks>& hand_link_names() {
  static const std::array<const char*, kHandLinks> names = {
      "palm1",         "palm2",          "thumb_proximal", "thumb_distal", "index_proximal", "index_distal",
      "middle_proximal", "middle_distal", "ring_proximal",  "ring_distal",  "pinky_proximal", "pinky_distal"};
  return names;
}

HandContactFinder::HandContactFinder(const mjModel* model, mjData* data, std::vector<int> link_of_body,
                                     std::vector<bool> object_geom, bool direct)
    : model_(model), data_(data), link_of_body_(std::move(link_of_body)), object_geom_(std::move(object_geom)), direct_(direct) {
  // What mj_collision would pair, for the direct way: the object is welded
  // to the world, and a hand geom joins if its contype/conaffinity meet the
  // object's and MuJoCo has a collision function for the pair.
  if (model_->opt.enableflags & mjENBL_OVERRIDE) throw std::runtime_error("hand grasp model: contact override is not supported");
  index_object_geoms();
  index_hand_bodies();
  bound_object_geoms_by_boxes();
  bound_hand_geoms_by_boxes();
  if (model_->npair > 0 || model_->nexclude > 0) throw std::runtime_error("hand grasp model: explicit contact pairs are not supported");
}

void HandContactFinder::index_object_geoms() {
  const mjModel* m = model_;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!object_geom_[static_cast<std::size_t>(g)]) continue;
    if (m->body_weldid[m->geom_bodyid[g]] != 0) throw std::runtime_error("hand grasp model: the object must be static");
    object_geoms_.push_back(g);
    for (int k = 0; k < 3; ++k) object_centres_.push_back(data_->geom_xpos[3 * g + k]);
    object_rbound_.push_back(m->geom_rbound[g]);
  }
}

void HandContactFinder::index_hand_bodies() {
  const mjModel* m = model_;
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
}

void HandContactFinder::bound_object_geoms_by_boxes() {
  // An object mesh geom's box from its vertices (MuJoCo collides its convex
  // hull), in the geom frame; grown so that no contact within the margin is
  // outside it.
  const mjModel* m = model_;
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
}

void HandContactFinder::bound_hand_geoms_by_boxes() {
  const mjModel* m = model_;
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
}

std::vector<int> HandContactFinder::touching_hand_geoms() const {
  std::vector<int> geoms;
  for (const auto& body : hand_bodies_) geoms.insert(geoms.end(), body.geoms.begin(), body.geoms.end());
  return geoms;
}

namespace {

// The contact frame from the narrow phase's normal and tangent: normal,
// tangent made orthogonal to it (or any perpendicular when there is none),
// and their cross product.
void contact_frame(const mjtNum normal[3], const mjtNum tangent[3], mjtNum frame[9]) {
  mju_copy3(frame, normal);
  mju_normalize3(frame);
  mjtNum t[3];
  mju_copy3(t, tangent);
  mju_addToScl3(t, frame, -mju_dot3(t, frame));
  if (mju_normalize3(t) < mjMINVAL) {
    const mjtNum axis[3] = {std::abs(frame[0]) < 0.5 ? 1.0 : 0.0, std::abs(frame[0]) < 0.5 ? 0.0 : 1.0, 0.0};
    mju_cross(t, frame, axis);
    mju_normalize3(t);
  }
  mju_copy3(frame + 3, t);
  mju_cross(frame + 6, frame, t);
}

}  // namespace

int HandContactFinder::collide_pair(int hand_geom, int object_geom, mjContact* con) const {
  // mj_collideGeoms of MuJoCo 2.2.2 for a dynamic (non-<pair>) geom pair:
  // order by type, margin the larger of the two, the bounding-sphere test,
  // the type pair's collision function, then geoms, friction (priority or
  // the larger, at least mjMINMU) and the normal as mju_makeFrame leaves it.
  const mjModel* m = model_;
  int g1 = hand_geom, g2 = object_geom;
  if (m->geom_type[g1] > m->geom_type[g2]) std::swap(g1, g2);
  const mjfCollision collide = mjCOLLISIONFUNC[m->geom_type[g1]][m->geom_type[g2]];
  if (!collide) return 0;
  const mjtNum margin = std::max(m->geom_margin[g1], m->geom_margin[g2]);
  if (m->geom_rbound[g1] > 0 && m->geom_rbound[g2] > 0 &&
      mju_dist3(data_->geom_xpos + 3 * g1, data_->geom_xpos + 3 * g2) > m->geom_rbound[g1] + m->geom_rbound[g2] + margin)
    return 0;
  // MuJoCo 4 collision functions fill the narrow phase's part (distance,
  // point, normal, tangent); the contact's frame is normal, tangent and their
  // cross product, the first tangent made up when the function gives none.
  mjPreContact pre[mjMAXCONPAIR];
  const int n = collide(m, data_, pre, g1, g2, margin);
  for (int i = 0; i < n; ++i) {
    con[i] = mjContact{};
    con[i].dist = pre[i].dist;
    mju_copy3(con[i].pos, pre[i].pos);
    contact_frame(pre[i].normal, pre[i].tangent, con[i].frame);
  }
  mjtNum friction = 0;
  if (m->geom_priority[g1] != m->geom_priority[g2])
    friction = m->geom_friction[3 * (m->geom_priority[g1] > m->geom_priority[g2] ? g1 : g2)];
  else
    friction = std::max(m->geom_friction[3 * g1], m->geom_friction[3 * g2]);
  friction = std::max(static_cast<mjtNum>(mjMINMU), friction);
  for (int i = 0; i < n; ++i) {
    con[i].geom[0] = g1;
    con[i].geom[1] = g2;
    con[i].friction[0] = friction;
  }
  return n;
}

bool HandContactFinder::cannot_touch(int hand_geom, std::size_t k) const {
  // A cheap squared-distance test with some slack first; collide_pair then
  // applies MuJoCo's own bounding-sphere test exactly.
  const double* c = data_->geom_xpos + 3 * hand_geom;
  const double dx = object_centres_[3 * k] - c[0], dy = object_centres_[3 * k + 1] - c[1], dz = object_centres_[3 * k + 2] - c[2];
  const double r = model_->geom_rbound[hand_geom] + max_margin_ + 1e-9 + object_rbound_[k];
  return dx * dx + dy * dy + dz * dz > r * r || boxes_apart(hand_geom, k);
}

bool HandContactFinder::boxes_apart(int hand_geom, std::size_t k) const {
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

std::array<double, kHandLinks> HandContactFinder::link_distances(unsigned links) {
  return direct_ ? link_distances_direct(links) : link_distances_by_mj_collision();
}

std::array<double, kHandLinks> HandContactFinder::link_distances_by_mj_collision() {
  const mjModel* m = model_;
  std::array<double, kHandLinks> dist;
  dist.fill(1e9);
  mj_collision(m, data_);
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    const bool o1 = is_object_geom(c.geom[0]), o2 = is_object_geom(c.geom[1]);
    if (o1 == o2) continue;
    const int hand_geom = o1 ? c.geom[1] : c.geom[0];
    const int link = link_of_body(m->geom_bodyid[hand_geom]);
    if (link < 0) continue;
    dist[static_cast<std::size_t>(link)] = std::min(dist[static_cast<std::size_t>(link)], static_cast<double>(c.dist));
  }
  return dist;
}

std::array<double, kHandLinks> HandContactFinder::link_distances_direct(unsigned links) {
  std::array<double, kHandLinks> dist;
  dist.fill(1e9);
  mjContact con[mjMAXCONPAIR];
  for (const auto& body : hand_bodies_) {
    if (!(links >> body.link & 1u)) continue;
    double& d = dist[static_cast<std::size_t>(body.link)];
    for (int g : body.geoms)
      for (std::size_t k = 0; k < object_geoms_.size(); ++k) {
        if (cannot_touch(g, k)) continue;
        const int n = collide_pair(g, object_geoms_[k], con);
        for (int i = 0; i < n; ++i) d = std::min(d, static_cast<double>(con[i].dist));
      }
  }
  return dist;
}

const std::vector<mjContact>& HandContactFinder::hand_object_contacts() {
  contacts_.clear();
  if (!direct_) {
    mj_collision(model_, data_);
    contacts_.assign(data_->contact, data_->contact + data_->ncon);
    return contacts_;
  }
  // mj_collision's order: body pairs by (object body, hand body) id, so the
  // hand bodies in id order; within a pair the object's geoms outside, the
  // hand body's inside.
  mjContact con[mjMAXCONPAIR];
  for (const auto& body : hand_bodies_)
    for (std::size_t k = 0; k < object_geoms_.size(); ++k)
      for (int g : body.geoms) {
        if (cannot_touch(g, k)) continue;
        const int n = collide_pair(g, object_geoms_[k], con);
        contacts_.insert(contacts_.end(), con, con + n);
      }
  return contacts_;
}

}  // namespace oac::grasp
