#include "sim/model_hand.hpp"

#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "sim/model_builder.hpp"
#include "sim/model_tactile.hpp"
#include "sim/world.hpp"  // ModelError

namespace oac::sim {

namespace {

constexpr double kMm = 0.001;

constexpr double kPalm1Z = 36 * kMm;
constexpr Vec3 kPalm2Pos{-8.7 * kMm, -13.5 * kMm, 29.25 * kMm};
constexpr std::array<std::pair<const char*, double>, 4> kFingerBases{
    {{"index", 0.0}, {"middle", 27 * kMm}, {"ring", 51 * kMm}, {"pinky", 73 * kMm}}};
// Simox: 40.2 mm for the index, 40.4 for the others.
constexpr double kIndexBaseZ = 40.2 * kMm, kFingerBaseZ = 40.4 * kMm;
constexpr Vec3 kThumbBase{-48.9 * kMm, 0.0, 29.25 * kMm};
constexpr double kProximal = 40.2 * kMm;  // between a finger's two joints
constexpr double kDistal = 32 * kMm;      // ours: the distal link's length
constexpr double kFingerRadius = 9 * kMm; // ours: half the finger's width
constexpr double kThumbRadius = 10 * kMm;
constexpr double kJointMax = M_PI / 2;    // ours (Simox: 0-180 deg); 90 deg per joint closes a fist
constexpr double kLinkMass = 0.02;

// The hand's geoms collide with objects (contype 1, conaffinity 1: the
// object's contype meets the hand's conaffinity) but not with each other
// (contype 2 never meets conaffinity 1): no self-collision. Ours: a fist
// would otherwise need the links' exact shapes.
constexpr ContactBits kHandContact{2, 1};
void hand_contact(mjsGeom* geom) {
  geom->contype = kHandContact.contype, geom->conaffinity = kHandContact.conaffinity;
  geom->condim = 3;
  geom->friction[0] = 0.5, geom->friction[1] = 0.005, geom->friction[2] = 0.0001;
  geom->solref[0] = 0.004, geom->solref[1] = 1;
  geom->solimp[0] = 0.95, geom->solimp[1] = 0.99, geom->solimp[2] = 0.001;
}

mjsGeom* add_link_geom(mjsBody* body, const std::string& name, mjtGeom type, const char* material, double mass) {
  mjsGeom* geom = mjs_addGeom(body, nullptr);
  set_name(geom->element, name);
  geom->type = type;
  set_string(geom->material, material);
  geom->mass = six_digits(mass);
  hand_contact(geom);
  geom->group = 1;
  return geom;
}

// A box between the corners lo and hi.
void add_box(mjsBody* body, const std::string& name, const Vec3& lo, const Vec3& hi, double mass) {
  mjsGeom* geom = add_link_geom(body, name, mjGEOM_BOX, "pg70_grey", mass);
  for (int i = 0; i < 3; ++i) {
    geom->pos[i] = six_digits((lo[i] + hi[i]) / 2);
    geom->size[i] = six_digits((hi[i] - lo[i]) / 2);
  }
}

mjsJoint* add_hinge(mjsBody* body, const std::string& name, const Vec3& axis) {
  mjsJoint* joint = mjs_addJoint(body, nullptr);
  set_name(joint->element, name);
  joint->type = mjJNT_HINGE;
  set3(joint->axis, axis);
  joint->range[0] = 0, joint->range[1] = six_digits(kJointMax);
  joint->damping[0] = 0.05;
  joint->armature = 0.0005;
  return joint;
}

mjsBody* add_body(mjsBody* parent, const std::string& name, const Vec3& pos) {
  mjsBody* body = mjs_addBody(parent, nullptr);
  set_name(body->element, name);
  set3(body->pos, six_digits(pos));
  return body;
}

void add_finger(mjSpec* spec, mjsBody* palm2, const std::string& name, double y, ContactBits pads) {
  const std::string prefix = "karlsruhe_" + name;
  const double z0 = name == "index" ? kIndexBaseZ : kFingerBaseZ;
  mjsBody* proximal = add_body(palm2, prefix + "_proximal", {0, y, z0});
  add_hinge(proximal, prefix + "_j0", {0, -1, 0});
  mjsGeom* bone = add_link_geom(proximal, prefix + "_proximal", mjGEOM_CAPSULE, "finger_dark", kLinkMass);
  bone->size[0] = six_digits(kFingerRadius);
  const double fromto[6] = {0, 0, 0, 0, 0, six_digits(kProximal)};
  for (int i = 0; i < 6; ++i) bone->fromto[i] = fromto[i];

  mjsBody* distal = add_body(proximal, prefix + "_distal", {0, 0, kProximal});
  add_hinge(distal, prefix + "_j1", {0, -1, 0});
  mjsGeom* tip = add_link_geom(distal, prefix + "_distal", mjGEOM_BOX, "finger_dark", kLinkMass);
  set3(tip->size, six_digits(Vec3{kFingerRadius, kFingerRadius, kDistal / 2}));
  set3(tip->pos, {0, 0, six_digits(kDistal / 2)});
  // The pads on the palm side (-x) of the distal link, N toward the hand base.
  const double zc = kDistal * 0.6;
  std::vector<Vec3> centres;
  for (double z : {zc - 0.005, zc + 0.005})
    for (double yy : {-0.005, 0.005}) centres.push_back({-kFingerRadius, yy, z});
  add_sphere_module(spec, distal, name + "_tip", centres, {-1.0, 0.0, 0.0}, {0.0, 0.0, -1.0}, pads);
}

void add_thumb(mjSpec* spec, mjsBody* palm1, ContactBits pads) {
  mjsBody* proximal = add_body(palm1, "karlsruhe_thumb_proximal", kThumbBase);
  add_hinge(proximal, "karlsruhe_thumb_j0", {0, 1, 0});
  mjsGeom* bone = add_link_geom(proximal, "karlsruhe_thumb_proximal", mjGEOM_CAPSULE, "finger_dark", kLinkMass);
  bone->size[0] = six_digits(kThumbRadius);
  const double fromto[6] = {0, 0, 0, six_digits(-kProximal), 0, 0};
  for (int i = 0; i < 6; ++i) bone->fromto[i] = fromto[i];

  mjsBody* distal = add_body(proximal, "karlsruhe_thumb_distal", {-kProximal, 0, 0});
  add_hinge(distal, "karlsruhe_thumb_j1", {0, 1, 0});
  mjsGeom* tip = add_link_geom(distal, "karlsruhe_thumb_distal", mjGEOM_BOX, "finger_dark", kLinkMass);
  set3(tip->size, six_digits(Vec3{kDistal / 2, kFingerRadius, kFingerRadius}));
  set3(tip->pos, {six_digits(-kDistal / 2), 0, 0});
  // The pads on the +z side of the distal link (toward the fingers), N toward the thumb's base.
  const double xc = -kDistal * 0.6;
  std::vector<Vec3> centres;
  for (double x : {xc + 0.005, xc - 0.005})
    for (double yy : {-0.005, 0.005}) centres.push_back({x, yy, kFingerRadius});
  add_sphere_module(spec, distal, "thumb_tip", centres, {0.0, 0.0, 1.0}, {1.0, 0.0, 0.0}, pads);
}

void add_site(mjsBody* body, const char* name, const Vec3& pos) {
  mjsSite* site = mjs_addSite(body, nullptr);
  set_name(site->element, name);
  set3(site->pos, pos);
  site->size[0] = 0.004;
  const float red[4] = {1, 0, 0, 1};
  for (int i = 0; i < 4; ++i) site->rgba[i] = red[i];
  site->group = 5;
}

// The real hand is fluidic with fewer actuators than joints. Ours: one
// actuator per finger on its proximal joint (5 actuators, 10 joints), the
// distal joint coupled 1:1 to the proximal one by a joint equality
// (docs/boxes.md says why and what is chosen).
void add_drive(mjSpec* spec) {
  const std::array<const char*, 5> fingers{"thumb", "index", "middle", "ring", "pinky"};
  for (const char* finger : fingers) {
    const std::string prefix = std::string("karlsruhe_") + finger;
    mjsEquality* coupling = mjs_addEquality(spec, nullptr);
    set_name(coupling->element, prefix + "_coupling");
    // The type names the objects (joints); objtype stays unset, as MJCF's
    // <joint> equality leaves it (the compiled eq_objtype is 0).
    coupling->type = mjEQ_JOINT;
    set_string(coupling->name1, prefix + "_j1");
    set_string(coupling->name2, prefix + "_j0");
    const double polycoef[5] = {0, 1, 0, 0, 0};
    for (int i = 0; i < 5; ++i) coupling->data[i] = polycoef[i];
    coupling->solref[0] = 0.004, coupling->solref[1] = 1;
  }
  for (const char* finger : fingers) {
    const std::string prefix = std::string("karlsruhe_") + finger;
    mjsActuator* actuator = mjs_addActuator(spec, nullptr);
    set_name(actuator->element, prefix);
    // No kv, dampratio or timeconst: MJCF's <position> without them leaves
    // the bias's velocity term and the dynamics parameters at their defaults
    // (a given kv of 0 would store -0, a given timeconst of 0 would zero dynprm[0]).
    if (const char* error = mjs_setToPosition(actuator, 0.5, nullptr, nullptr, nullptr, 0))
      if (*error) throw ModelError(prefix + ": " + error);
    actuator->trntype = mjTRN_JOINT;
    set_string(actuator->target, prefix + "_j0");
    actuator->ctrlrange[0] = 0, actuator->ctrlrange[1] = six_digits(kJointMax);
    actuator->forcerange[0] = -1, actuator->forcerange[1] = 1;
  }
  for (const char* finger : fingers)
    for (const char* joint : {"_j0", "_j1"}) {
      const std::string name = std::string("karlsruhe_") + finger + joint;
      mjsSensor* sensor = mjs_addSensor(spec);
      set_name(sensor->element, name);
      sensor->type = mjSENS_JOINTPOS;
      sensor->objtype = mjOBJ_JOINT;
      set_string(sensor->objname, name);
    }
}

}  // namespace

mjsBody* add_karlsruhe_hand(mjSpec* spec, mjsBody* mount, bool pads_collide) {
  if (spec->compiler.degree)
    throw ModelError("add_karlsruhe_hand: the spec reads angles in degrees; the hand's are radians");
  add_tactile_materials(spec);
  mjsBody* hand = mjs_addBody(mount, nullptr);
  set_name(hand->element, "karlsruhe_hand");

  mjsSite* gcp = mjs_addSite(hand, nullptr);
  set_name(gcp->element, "karlsruhe_gcp");
  set3(gcp->pos, {-0.040, 0.020, 0.090});
  gcp->alt.type = mjORIENTATION_EULER;
  set3(gcp->alt.euler, {0, -0.785398, 0});
  gcp->size[0] = 0.004;
  const float red[4] = {1, 0, 0, 1};
  for (int i = 0; i < 4; ++i) gcp->rgba[i] = red[i];
  gcp->group = 5;
  add_site(hand, "tcp", {0, 0, 0.130});

  mjsGeom* wrist = add_link_geom(hand, "karlsruhe_wrist", mjGEOM_CYLINDER, "ft_grey", 0.10);
  wrist->size[0] = 0.030, wrist->size[1] = 0.018;
  set3(wrist->pos, {0, six_digits(23 * kMm), 0.018});

  // The palm side flush with the fingers' palm side.
  const double palm_x[2] = {-kFingerRadius - 8.7 * kMm, 21 * kMm - 8.7 * kMm};
  mjsBody* palm1 = add_body(hand, "karlsruhe_palm1", {0, 0, kPalm1Z});
  add_box(palm1, "karlsruhe_palm1", {palm_x[0], -23.5 * kMm, 0.0}, {palm_x[1], 69.5 * kMm, 29.25 * kMm}, 0.15);
  add_box(palm1, "karlsruhe_thenar", {-45 * kMm, -12 * kMm, 14 * kMm}, {palm_x[0], 12 * kMm, 33 * kMm}, 0.03);
  mjsBody* palm2 = add_body(palm1, "karlsruhe_palm2", kPalm2Pos);
  add_box(palm2, "karlsruhe_palm2", {-kFingerRadius, -10 * kMm, 0.0}, {21 * kMm, 83 * kMm, 40.4 * kMm}, 0.15);
  const ContactBits pads = pads_collide ? kHandContact : ContactBits{0, 0};
  for (const auto& [name, y] : kFingerBases) add_finger(spec, palm2, name, y, pads);
  add_thumb(spec, palm1, pads);

  add_drive(spec);
  return hand;
}

}  // namespace oac::sim
