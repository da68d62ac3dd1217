// The Karlsruhe hand's GraspIt-style grasp evaluation of Huebner et al. [C]
// §IV-B: the evaluation model, the approach, the auto-grasp and ε/V of the
// merged contacts (hand_evaluator.hpp).
#include "grasp/hand_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <utility>

#include <Eigen/Eigenvalues>

#include "core/paths.hpp"
#include "sim/model_builder.hpp"
#include "sim/model_hand.hpp"
#include "sim/model_parts.hpp"
#include "sim/world.hpp"

namespace oac::grasp {

namespace {

constexpr std::array<const char*, 5> kFingers = {"thumb", "index", "middle", "ring", "pinky"};

// The model's name of joint j (0..9: j0, j1 of thumb, index, middle, ring, pinky).
std::string finger_joint_name(std::size_t j) {
  return std::string("karlsruhe_") + kFingers[j / 2] + "_j" + std::to_string(j % 2);
}

// --- The evaluation model ---------------------------------------------------

// The Karlsruhe hand as a spec of its own, from its C++ builder
// (sim/model_hand.hpp), on the workcell's start (mjcf/scenes/workcell.xml:
// the compiler settings, the scene's default classes and materials the hand
// uses). Unless `pads_collide`, the pads' rubber tips are left out of the
// collisions (the distal links' boxes touch instead, 3 mm further in): 20
// geoms fewer per collision call.
sim::SpecPtr hand_spec(const HandGraspParams& params) {
  sim::SpecPtr hand = sim::parse_mjcf_file(mjcf_dir() / "scenes/workcell.xml");
  sim::set_string(hand->modelname, "karlsruhe_hand");
  sim::add_karlsruhe_hand(hand.get(), sim::world_body(hand.get()), params.pads_collide);
  return hand;
}

// The evaluation model: the object's patch meshes (none for the hand-only
// kinematics model) in a static body, then the hand on a free joint. The
// hand's part is the same with or without the object, so both models compute
// the same hand poses.
sim::SpecPtr evaluation_spec(const std::vector<std::vector<Eigen::Vector3d>>& patches, const HandGraspParams& params) {
  sim::SpecPtr model = sim::new_spec("hand_grasp");
  model->compiler.degree = 0;
  model->compiler.autolimits = 1;
  model->option.timestep = 0.001;
  sim::set3(model->option.gravity, {0, 0, 0});
  model->option.cone = mjCONE_ELLIPTIC;
  model->nconmax = 2000;
  model->njmax = 4000;
  mjsBody* world = sim::world_body(model.get());
  if (!patches.empty()) {
    mjsBody* object = sim::add_body(world, "grasp_object");
    for (std::size_t n = 0; n < patches.size(); ++n) {
      const std::string name = "patch_" + std::to_string(n);
      std::vector<double> xyz;
      // The vertices as the MJCF text gave them: the exact ones (up to
      // 2.3e-8 m off in single precision) gave thin patches hulls of other
      // faces, and the grasp results were measured on these.
      for (const auto& p : patches[n])
        for (const double c : {p.x(), p.y(), p.z()}) xyz.push_back(sim::rounded_as_mjcf_text(c));
      sim::add_vertex_mesh(model.get(), name, xyz);
      mjsGeom* geom = sim::add_geom(object, name, mjGEOM_MESH, {0, 0, 0});
      sim::set_string(geom->meshname, name);
      geom->contype = 1, geom->conaffinity = 1, geom->condim = 3;
      geom->margin = sim::rounded_as_mjcf_text(params.contact_margin);
      sim::set_friction(geom, sim::rounded_as_mjcf_text(params.object_friction));
      sim::set_rgba(geom->rgba, {0.7f, 0.6f, 0.4f, 1});
      geom->group = 2;
    }
  }
  mjsBody* hand_root = sim::add_body(world, "hand_root");
  sim::add_free_joint(hand_root, "hand_root");
  // The hand's body with its actuators, sensors, couplings, classes and
  // materials, at the free body's origin.
  const sim::SpecPtr hand = hand_spec(params);
  mjsBody* hand_body = mjs_findBody(hand.get(), "karlsruhe_hand");
  if (!hand_body) throw std::logic_error("hand model has no body karlsruhe_hand");
  mjsFrame* mount = mjs_addFrame(hand_root, nullptr);
  // A copy: `hand` ends here.
  mjs_setDeepCopy(model.get(), 1);
  if (!mjs_attach(mount->element, hand_body->element, "", ""))
    throw sim::ModelError(std::string("MuJoCo could not attach the hand: ") + mjs_getError(model.get()));
  return model;
}

// The hand alone, for the kinematics of direct_collision (mj_kinematics of
// the full model would also place every patch geom on every step). One per
// process and pads setting; read-only, shared.
std::shared_ptr<const mjModel> hand_kinematics_model(const HandGraspParams& params) {
  static std::mutex mutex;
  static std::map<bool, std::shared_ptr<const mjModel>> models;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& model = models[params.pads_collide];
  if (!model) model = sim::compile_spec(evaluation_spec({}, params).get(), "the hand kinematics model");
  return model;
}

// Whether a patch spans 3D, as MuJoCo's hull needs: a degenerate one (all on
// one line, or zero-area triangles) has (1 µm)^2 spread or less in its
// thinnest direction.
bool spans_three_dimensions(const std::vector<Eigen::Vector3d>& pts) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov / static_cast<double>(pts.size()));
  return eig.eigenvalues()(0) > 1e-12;
}

// The model's tables: body id -> hand link (hand_link_names) or -1, and
// geom id -> belongs to the object (the patches).
std::vector<int> hand_link_of_bodies(const mjModel* m) {
  std::vector<int> link_of_body(static_cast<std::size_t>(m->nbody), -1);
  const auto set_link = [&](const std::string& body, int link) {
    const int id = mj_name2id(m, mjOBJ_BODY, body.c_str());
    if (id < 0) throw std::runtime_error("hand model has no body " + body);
    link_of_body[static_cast<std::size_t>(id)] = link;
  };
  set_link("hand_root", 0);
  set_link("karlsruhe_hand", 0);
  set_link("karlsruhe_palm1", 0);
  set_link("karlsruhe_palm2", 1);
  for (std::size_t f = 0; f < kFingers.size(); ++f) {
    set_link(std::string("karlsruhe_") + kFingers[f] + "_proximal", 2 + 2 * static_cast<int>(f));
    set_link(std::string("karlsruhe_") + kFingers[f] + "_distal", 3 + 2 * static_cast<int>(f));
  }
  return link_of_body;
}

std::vector<bool> object_geoms_of(const mjModel* m) {
  std::vector<bool> object_geom(static_cast<std::size_t>(m->ngeom), false);
  for (int g = 0; g < m->ngeom; ++g) {
    const char* gname = mj_id2name(m, mjOBJ_GEOM, g);
    object_geom[static_cast<std::size_t>(g)] = gname != nullptr && std::string(gname).rfind("patch_", 0) == 0;
  }
  return object_geom;
}

// The GCP frame of a pose: columns x, y (the spread, made perpendicular to
// the approach), z (the approach).
Eigen::Matrix3d gcp_rotation(const GraspPose& pose) {
  Eigen::Matrix3d rot;
  const Eigen::Vector3d z = pose.approach.normalized();
  Eigen::Vector3d y = pose.spread - pose.spread.dot(z) * z;
  if (y.norm() < 1e-9) y = z.unitOrthogonal();
  y.normalize();
  rot.col(0) = y.cross(z);
  rot.col(1) = y;
  rot.col(2) = z;
  return rot;
}

double closest(const std::array<double, kHandLinks>& distances) { return *std::min_element(distances.begin(), distances.end()); }

}  // namespace

sim::SpecPtr HandGraspEvaluator::model_spec(const GraspTarget& target, const HandGraspParams& params) {
  // Each patch is thickened inward (against its triangles' normals) by a
  // fraction of the cell, so that flat patches still have a volume MuJoCo
  // can compile and collide; the outer surface stays where it is.
  const double thickness = 0.25 * params.patch_cell;
  std::vector<std::vector<Eigen::Vector3d>> patches;
  for (auto& pts : surface_patches(target.mesh, params.patch_cell, thickness))
    if (spans_three_dimensions(pts)) patches.push_back(std::move(pts));
  // All patches in one static body. (One body per patch was slower,
  // 2.2.2's broadphase sorts the bodies on every call, and its body boxes
  // ignore the margin, so contacts within the margin went missing.)
  return evaluation_spec(patches, params);
}

std::shared_ptr<const mjModel> HandGraspEvaluator::compile_model(const GraspTarget& target, const HandGraspParams& params) {
  return sim::compile_spec(model_spec(target, params).get(), "the hand grasp model");
}

// --- Construction -------------------------------------------------------------

HandGraspEvaluator::HandGraspEvaluator(const GraspTarget& target, const HandGraspParams& params)
    : HandGraspEvaluator(target, params, compile_model(target, params)) {}

HandGraspEvaluator::HandGraspEvaluator(const GraspTarget& target, const HandGraspParams& params,
                                       std::shared_ptr<const mjModel> model)
    : target_(target), params_(params), model_(std::move(model)) {
  const mjModel* m = model_.get();
  data_ = mj_makeData(m);
  index_finger_joints();
  std::vector<int> link_of_body = hand_link_of_bodies(m);
  std::vector<bool> object_geom = object_geoms_of(m);
  // The open hand at the origin: the object's geoms are where they stay.
  mj_resetData(m, data_);
  mj_kinematics(m, data_);
  contacts_.emplace(m, data_, std::move(link_of_body), std::move(object_geom), params_.direct_collision);
  measure_open_hand();
  if (params_.direct_collision) attach_kinematics_model();
}

HandGraspEvaluator::~HandGraspEvaluator() {
  contacts_.reset();  // it points into data_
  if (data_) mj_deleteData(data_);
  if (kin_data_) mj_deleteData(kin_data_);
}

void HandGraspEvaluator::index_finger_joints() {
  const mjModel* m = model_.get();
  free_qpos_ = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "hand_root")];
  for (std::size_t j = 0; j < joint_qpos_.size(); ++j) {
    const std::string name = finger_joint_name(j);
    const int id = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (id < 0) throw std::runtime_error("hand model has no joint " + name);
    joint_qpos_[j] = m->jnt_qposadr[id];
    joint_max_[j] = m->jnt_range[2 * id + 1];
  }
}

void HandGraspEvaluator::measure_open_hand() {
  // The GCP in the hand root's frame (the root is at the origin after the
  // reset), and the open hand's reach from it.
  const mjModel* m = model_.get();
  const int gcp = mj_name2id(m, mjOBJ_SITE, "karlsruhe_gcp");
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = data_->site_xmat[9 * gcp + 3 * i + j];
  const Eigen::Vector3d p(data_->site_xpos[3 * gcp], data_->site_xpos[3 * gcp + 1], data_->site_xpos[3 * gcp + 2]);
  root_from_gcp_.linear() = r;
  root_from_gcp_.translation() = p;
  hand_reach_ = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (contacts_->link_of_body(m->geom_bodyid[g]) < 0) continue;
    const Eigen::Vector3d c(data_->geom_xpos[3 * g], data_->geom_xpos[3 * g + 1], data_->geom_xpos[3 * g + 2]);
    hand_reach_ = std::max(hand_reach_, (c - p).norm() + m->geom_rbound[g]);
  }
}

void HandGraspEvaluator::attach_kinematics_model() {
  kin_model_ = hand_kinematics_model(params_);
  const mjModel* k = kin_model_.get();
  kin_data_ = mj_makeData(k);
  kin_free_qpos_ = k->jnt_qposadr[mj_name2id(k, mjOBJ_JOINT, "hand_root")];
  for (std::size_t j = 0; j < joint_qpos_.size(); ++j)
    kin_joint_qpos_[j] = k->jnt_qposadr[mj_name2id(k, mjOBJ_JOINT, finger_joint_name(j).c_str())];
  for (int g : contacts_->touching_hand_geoms()) {
    const char* name = mj_id2name(model_.get(), mjOBJ_GEOM, g);
    const int kg = name ? mj_name2id(k, mjOBJ_GEOM, name) : -1;
    if (kg < 0) throw std::runtime_error("hand grasp model: the kinematics model has no geom like " + std::to_string(g));
    kin_geoms_.emplace_back(g, kg);
  }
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

// --- The grasp ------------------------------------------------------------------

HandGraspResult HandGraspEvaluator::evaluate(const GraspPose& pose) {
  HandGraspResult r;
  const Eigen::Matrix3d rot = gcp_rotation(pose);
  const Eigen::Vector3d z = rot.col(2);
  const Eigen::Vector3d& com = target_.centre_of_mass;
  const double start = (pose.target - com).norm() + target_.r_max + params_.start_clearance;
  const Eigen::Vector3d gcp0 = pose.target - z * start;
  const std::optional<double> travel = approach(gcp0, rot, r);  // steps 1 and 2
  if (!travel) return r;
  const Eigen::Vector3d gcp = gcp0 + z * *travel;
  r.joints = close_fingers(gcp, rot, r.collision_calls);  // step 3

  // Step 4: ε and V of the closed hand's contacts, one per link.
  place(gcp, rot, r.joints);
  merge_link_contacts(contacts_->hand_object_contacts(), r);
  ++r.collision_calls;
  if (r.contacts.empty()) return r;
  if (params_.skip_hull_without_closure) {
    r.quality = force_closure_quality(r.contacts, com, target_.r_max, params_.quality);
    r.hull_skipped = r.quality.hull_skipped;  // not force closure for certain; V not computed
  } else {
    r.quality = grasp_quality(r.contacts, com, target_.r_max, params_.quality);
  }
  return r;
}

std::optional<double> HandGraspEvaluator::approach(const Eigen::Vector3d& gcp0, const Eigen::Matrix3d& rot, HandGraspResult& r) {
  const Eigen::Vector3d z = rot.col(2);
  const HandJoints open{};
  place(gcp0, rot, open);
  ++r.collision_calls;
  if (closest(contacts_->link_distances()) < 0) return std::nullopt;  // the start pose collides: no grasp
  r.start_free = true;

  // Travel that cannot touch: until the hand's bounding sphere meets the
  // object's (|gcp0 + z s - com| = r_max + reach).
  const Eigen::Vector3d w = gcp0 - target_.centre_of_mass;
  const double reach = target_.r_max + hand_reach_;
  const double b = w.dot(z), c = w.squaredNorm() - reach * reach;
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;  // the approach line misses the object
  const double s_enter = std::max(0.0, -b - std::sqrt(disc));
  const double s_leave = -b + std::sqrt(disc);
  // Coarse steps until a link is within the margin ...
  double s_free = s_enter, s = s_enter;
  bool hit = false;
  while (s <= s_leave) {
    place(gcp0 + z * s, rot, open);
    ++r.collision_calls;
    const double d = closest(contacts_->link_distances());
    if (d < params_.contact_margin) {
      hit = true;
      if (d >= 0) s_free = s;
      break;
    }
    s_free = s;
    s += params_.approach_step;
  }
  if (!hit) return std::nullopt;
  // ... then bisected between the last free position and the first
  // penetrating one.
  double s_bad = s;
  if (s_free < s_bad) {
    while (s_bad - s_free > params_.approach_tolerance) {
      const double mid = 0.5 * (s_free + s_bad);
      place(gcp0 + z * mid, rot, open);
      ++r.collision_calls;
      if (closest(contacts_->link_distances()) < 0)
        s_bad = mid;
      else
        s_free = mid;
    }
  }
  r.touched = true;
  r.travel = std::max(0.0, s_free - params_.retreat);
  return r.travel;
}

HandJoints HandGraspEvaluator::close_fingers(const Eigen::Vector3d& gcp, const Eigen::Matrix3d& rot, int& collision_calls) {
  const ClosingSteps steps{params_.close_step, params_.min_close_step, params_.contact_margin};
  HandJoints joints{};
  HandFingers fingers;
  for (auto& finger : fingers) finger.step = params_.close_step;
  for (int iter = 0; iter < 2000 && !all_fingers_done(fingers); ++iter) {
    const HandJoints trial = closing_step(joints, fingers, joint_max_);
    place(gcp, rot, trial);
    ++collision_calls;
    const auto d = contacts_->link_distances(moving_links(fingers));
    for (std::size_t f = 0; f < fingers.size(); ++f)
      if (fingers[f].phase != FingerPhase::Done)
        advance_finger(f, d[2 + 2 * f], d[3 + 2 * f], trial, joint_max_, steps, fingers[f], joints);
  }
  return joints;
}

void HandGraspEvaluator::merge_link_contacts(const std::vector<mjContact>& contacts, HandGraspResult& r) const {
  // One contact per hand link: the mean position, the normalised mean
  // normal, the mean μ.
  struct Sum {
    Eigen::Vector3d pos = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
    double friction = 0;
    int n = 0;
  };
  std::array<Sum, kHandLinks> sums;
  for (const mjContact& c : contacts) {
    const bool o1 = contacts_->is_object_geom(c.geom[0]), o2 = contacts_->is_object_geom(c.geom[1]);
    if (o1 == o2 || c.dist >= params_.contact_margin) continue;
    const int hand_geom = o1 ? c.geom[1] : c.geom[0];
    const int link = contacts_->link_of_body(model_->geom_bodyid[hand_geom]);
    if (link < 0) continue;
    ++r.raw_contacts;
    // frame[0..2] points from geom1 to geom2; the finger pushes into the object.
    Eigen::Vector3d n(c.frame[0], c.frame[1], c.frame[2]);
    if (o1) n = -n;
    auto& s = sums[static_cast<std::size_t>(link)];
    s.pos += Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]);
    s.normal += n;
    s.friction += c.friction[0];
    ++s.n;
  }
  for (int link = 0; link < kHandLinks; ++link) {
    const auto& s = sums[static_cast<std::size_t>(link)];
    if (s.n == 0 || s.normal.norm() < 1e-9) continue;
    Contact ct;
    ct.position = s.pos / s.n;
    ct.normal = s.normal.normalized();
    ct.friction = s.friction / s.n;
    r.contacts.push_back(ct);
    r.contact_links.push_back(link);
  }
}

}  // namespace oac::grasp
