#include "tactile/elements.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "tactile/pad.hpp"

namespace oac::tactile {

namespace {

constexpr const char* kPrefix = "tac_";


// The force the contact exerts on `geom` (world frame): MuJoCo's contact
// frame has its normal (first row) pointing from side 1 to side 2, and
// mj_contactForce gives the force on side 2 in that frame. A side may be a
// flex (geom -1), so the test is on the sensor's own geom.
Eigen::Vector3d force_on(const mjModel* m, const mjData* d, int contact, int geom) {
  mjtNum f[6];
  mj_contactForce(m, d, contact, f);
  const mjContact& c = d->contact[contact];
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) w[i] += f[k] * c.frame[3 * k + i];
  return c.geom[1] == geom ? w : Eigen::Vector3d(-w);
}

// A contact in an element's frame, given as origin and row-major rotation.
TipContact in_element_frame(const mjtNum* origin, const mjtNum* rotation, const Eigen::Vector3d& pos,
                            const Eigen::Vector3d& force) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = rotation[3 * i + j];
  const Eigen::Vector3d o(origin[0], origin[1], origin[2]);
  return {r.transpose() * (pos - o), r.transpose() * force};
}

TipContact in_element_frame(const mjData* d, const Element& e, const Eigen::Vector3d& pos, const Eigen::Vector3d& force) {
  mjtNum origin[3], rotation[9];
  element_frame(d, e, origin, rotation);
  return in_element_frame(origin, rotation, pos, force);
}

Element named_element(const mjModel* m, const MicronavParams& p, std::uint64_t sensor_seed, const char* name) {
  Element e;
  e.name = name;
  const auto last = e.name.rfind('_');
  e.array = e.name.substr(4, last == std::string::npos || last < 4 ? std::string::npos : last - 4);
  e.tip_geom = mj_name2id(m, mjOBJ_GEOM, (e.name + "_tip").c_str());
  const std::string pad = "tac_" + e.array + "_pad";
  if (e.tip_geom < 0) {
    e.tip_geom = mj_name2id(m, mjOBJ_GEOM, pad.c_str());
    // Or a face of a larger geom: a text of the pad's name names it.
    if (const int text = mj_name2id(m, mjOBJ_TEXT, pad.c_str()); e.tip_geom < 0 && text >= 0) {
      const char* geom = m->text_data + m->text_adr[text];
      e.tip_geom = mj_name2id(m, mjOBJ_GEOM, geom);
      if (e.tip_geom < 0)
        throw std::runtime_error("tactile module " + pad + " names a geom '" + geom + "' the model does not have");
    }
    e.shares_pad = e.tip_geom >= 0;
  }
  if (e.tip_geom < 0)
    throw std::runtime_error("tactile element " + e.name + " has neither a geom " + e.name + "_tip nor a pad " + pad +
                             " (a geom, or a text naming the geom that carries it)");
  e.body = m->geom_bodyid[e.tip_geom];
  e.part = draw_element(p, stream_seed(sensor_seed, label_hash(name)));
  return e;
}

}  // namespace

std::vector<Element> find_elements(const mjModel* m, const MicronavParams& p, std::uint64_t sensor_seed) {
  std::vector<Element> out;
  for (int s = 0; s < m->nsite; ++s) {
    const char* name = mj_id2name(m, mjOBJ_SITE, s);
    if (!name || std::string(name).rfind(kPrefix, 0) != 0) continue;
    Element e = named_element(m, p, sensor_seed, name);
    e.site = s;
    out.push_back(std::move(e));
  }
  for (int n = 0; n < m->nnumeric; ++n) {
    const char* name = mj_id2name(m, mjOBJ_NUMERIC, n);
    if (!name || std::string(name).rfind(kPrefix, 0) != 0) continue;
    if (m->numeric_size[n] != 7)
      throw std::runtime_error("tactile element frame " + std::string(name) + " needs 7 numbers (pos, quat)");
    Element e = named_element(m, p, sensor_seed, name);
    const mjtNum* v = m->numeric_data + m->numeric_adr[n];
    std::copy(v, v + 3, e.pos.begin());
    std::copy(v + 3, v + 7, e.quat.begin());
    out.push_back(std::move(e));
  }
  return out;
}

void element_frame(const mjData* d, const Element& e, mjtNum origin[3], mjtNum rotation[9]) {
  if (e.site >= 0) {
    std::copy(d->site_xpos + 3 * e.site, d->site_xpos + 3 * e.site + 3, origin);
    std::copy(d->site_xmat + 9 * e.site, d->site_xmat + 9 * e.site + 9, rotation);
    return;
  }
  // What mj_kinematics does for a site (mj_local2Global, not the body's frame).
  // mju_mulMatVec3 takes the matrix before the vector, the reverse of the
  // mju_rotVecMat it replaces.
  mju_mulMatVec3(origin, d->xmat + 9 * e.body, e.pos.data());
  mju_addTo3(origin, d->xpos + 3 * e.body);
  mjtNum q[4];
  mju_mulQuat(q, d->xquat + 4 * e.body, e.quat.data());
  mju_quat2Mat(rotation, q);
}

std::vector<TipContact> tip_contacts(const mjModel* m, const mjData* d, const Element& e) {
  if (e.shares_pad)
    throw std::logic_error("tactile element " + e.name + " shares its module's pad: read it through TactileSensors");
  std::vector<TipContact> out;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.geom[0] != e.tip_geom && c.geom[1] != e.tip_geom) continue;
    if (c.exclude) continue;  // in the margin but not active: no force
    out.push_back(in_element_frame(d, e, Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]), force_on(m, d, i, e.tip_geom)));
  }
  return out;
}

double tip_lowest_z(const mjModel* m, const mjData* d, const Element& e) {
  const int g = e.tip_geom;
  const int mesh = m->geom_dataid[g];
  if (m->geom_type[g] != mjGEOM_MESH || mesh < 0) return d->geom_xpos[3 * g + 2] - m->geom_rbound[g];
  double low = 1e9;
  const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
  const mjtNum* R = d->geom_xmat + 9 * g;
  for (int i = 0; i < m->mesh_vertnum[mesh]; ++i) {
    const double z = d->geom_xpos[3 * g + 2] + R[6] * v[3 * i] + R[7] * v[3 * i + 1] + R[8] * v[3 * i + 2];
    low = std::min(low, z);
  }
  return low;
}

TactileSensors::TactileSensors(const mjModel* m, const MicronavParams& p, std::uint64_t sensor_seed,
                               CommonCalibration calibration)
    : model_(m), params_(p), calibration_(calibration), elements_(find_elements(m, p, sensor_seed)),
      element_of_geom_(m->ngeom, -1), pads_of_geom_(m->ngeom) {
  std::map<std::string, std::vector<int>> by_pad;  // module (array) -> its elements
  for (std::size_t k = 0; k < elements_.size(); ++k) {
    if (elements_[k].shares_pad)
      by_pad[elements_[k].array].push_back(static_cast<int>(k));
    else
      element_of_geom_[elements_[k].tip_geom] = static_cast<int>(k);
  }
  for (const auto& [array, members] : by_pad) {
    Pad pad;
    pad.elements = members;
    const Element& first = elements_[members.front()];
    pad.geom = first.tip_geom;
    pad.frame.name = "tac_" + first.array + "_pad";
    pad.frame.body = first.body;
    pad.frame.quat = first.quat;
    // Elements of one module lie in one plane with one orientation; a
    // numeric frame (no site) is what the generator writes for them.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int k : members) {
      const Element& e = elements_[k];
      if (e.site >= 0 || e.body != first.body || e.quat != first.quat || e.tip_geom != pad.geom)
        throw std::runtime_error("tactile pad " + pad.frame.name + ": its elements need numeric frames of one orientation");
      mean += Eigen::Vector3d(e.pos[0], e.pos[1], e.pos[2]);
    }
    mean /= static_cast<double>(members.size());
    for (int i = 0; i < 3; ++i) pad.frame.pos[i] = mean[i];
    mjtNum r[9];
    mju_quat2Mat(r, first.quat.data());
    for (int k : members) {
      const Element& e = elements_[k];
      const Eigen::Vector3d off = Eigen::Vector3d(e.pos[0], e.pos[1], e.pos[2]) - mean;
      // The frame's axes are the columns of r: coordinates are r^T off.
      pad.centres.emplace_back(r[0] * off[0] + r[3] * off[1] + r[6] * off[2], r[1] * off[0] + r[4] * off[1] + r[7] * off[2]);
    }
    // 2 x 2 elements: the module reaches as far past a centre as the centre
    // lies from its centre lines.
    for (const auto& c : pad.centres) pad.half_size = std::max({pad.half_size, 2 * std::abs(c.x()), 2 * std::abs(c.y())});
    const char* geom_name = mj_id2name(m, mjOBJ_GEOM, pad.geom);
    pad.geom_is_pad = geom_name && pad.frame.name == geom_name;
    if (!pad.geom_is_pad && m->geom_type[pad.geom] == mjGEOM_BOX) {
      // The box's face along the module's axis (r's third column), in the
      // body: the box's reach along it from its centre, and where its centre
      // lies along it from the module's origin.
      mjtNum g[9];
      mju_quat2Mat(g, m->geom_quat + 4 * pad.geom);
      const mjtNum* size = m->geom_size + 3 * pad.geom;
      const mjtNum* centre = m->geom_pos + 3 * pad.geom;
      for (int j = 0; j < 3; ++j)
        pad.face_height += size[j] * std::abs(g[j] * r[2] + g[3 + j] * r[5] + g[6 + j] * r[8]) +
                           r[3 * j + 2] * (centre[j] - mean[j]);
    }
    pads_of_geom_[pad.geom].push_back(static_cast<int>(pads_.size()));
    pads_.push_back(std::move(pad));
  }
}

int TactileSensors::pad_of_contact(const mjData* d, int contact, int geom) const {
  const auto& candidates = pads_of_geom_[geom];
  if (candidates.empty()) return -1;
  if (candidates.size() == 1 && pads_[candidates.front()].geom_is_pad) return candidates.front();
  // A face of a larger geom: the module whose outward axis is nearest the
  // geom's outward normal at the contact (MuJoCo's normal points from geom1
  // to geom2), if it is within 45 degrees; otherwise the contact is on a face
  // without a module (the inner face behind the caps, the base). On a box the
  // contact must also lie in the module's face plane (within 1 mm): an
  // edge's normal may lean 45 degrees or more toward a flank from anywhere
  // on the inner face, and the flank's module ends at that face's edge.
  const mjContact& c = d->contact[contact];
  const double sign = c.geom[0] == geom ? 1.0 : -1.0;
  const bool box = model_->geom_type[geom] == mjGEOM_BOX;
  constexpr double kOffFace = 1e-3;  // m
  int best = -1;
  double best_cos = std::sqrt(0.5);
  for (int p : candidates) {
    mjtNum origin[3], rotation[9];
    element_frame(d, pads_[p].frame, origin, rotation);
    const double axis[3] = {rotation[2], rotation[5], rotation[8]};
    const double cos = sign * (c.frame[0] * axis[0] + c.frame[1] * axis[1] + c.frame[2] * axis[2]);
    if (cos <= best_cos) continue;
    if (box) {
      // The contact's height along the module's axis, against its face's.
      double height = 0;
      for (int i = 0; i < 3; ++i) height += axis[i] * (c.pos[i] - origin[i]);
      if (std::abs(height - pads_[p].face_height) > kOffFace) continue;
    }
    best_cos = cos, best = p;
  }
  return best;
}

int TactileSensors::find(const std::string& name) const {
  for (std::size_t k = 0; k < elements_.size(); ++k)
    if (elements_[k].name == name) return static_cast<int>(k);
  return -1;
}

std::vector<int> TactileSensors::array(const std::string& array_name) const {
  std::vector<int> out;
  for (std::size_t k = 0; k < elements_.size(); ++k)
    if (elements_[k].array == array_name) out.push_back(static_cast<int>(k));
  return out;
}

std::vector<std::vector<TipContact>> TactileSensors::contacts(const mjData* d) const {
  std::vector<std::vector<TipContact>> out(elements_.size());
  std::vector<std::vector<TipContact>> on_pad(pads_.size());
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.exclude) continue;
    for (int geom : {c.geom[0], c.geom[1]}) {
      // The side of a contact with a flex (MuJoCo 3+: the elastic cup's
      // shell) has no geom: geom -1, flex set. A flex is never a sensor.
      if (geom < 0) continue;
      const Eigen::Vector3d pos(c.pos[0], c.pos[1], c.pos[2]);
      if (const int k = element_of_geom_[geom]; k >= 0)
        out[k].push_back(in_element_frame(d, elements_[k], pos, force_on(model_, d, i, geom)));
      else if (const int p = pad_of_contact(d, i, geom); p >= 0)
        on_pad[p].push_back(in_element_frame(d, pads_[p].frame, pos, force_on(model_, d, i, geom)));
    }
  }
  for (std::size_t p = 0; p < pads_.size(); ++p) {
    if (on_pad[p].empty()) continue;
    // A pad of its own is the module; a face of the shell reaches past it.
    const Pad& pad = pads_[p];
    auto shares = share_pad_load(on_pad[p], pad.centres,
                                 pad.geom_is_pad ? std::numeric_limits<double>::infinity() : pad.half_size);
    for (std::size_t j = 0; j < shares.size(); ++j) out[pads_[p].elements[j]] = std::move(shares[j]);
  }
  return out;
}

std::vector<ElementReading> TactileSensors::read(const mjData* d, Rng* noise) const {
  const auto per_element = contacts(d);
  std::vector<ElementReading> out;
  out.reserve(elements_.size());
  for (std::size_t k = 0; k < elements_.size(); ++k)
    out.push_back(read_element(params_, elements_[k].part, calibration_, per_element[k], noise));
  return out;
}

double array_force(const std::vector<ElementReading>& readings, const std::vector<int>& array) {
  double f = 0;
  for (int k : array) f += readings[k].element_force();
  return f;
}

}  // namespace oac::tactile
