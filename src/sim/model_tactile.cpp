#include "sim/model_tactile.hpp"

#include "sim/model_builder.hpp"
#include "sim/world.hpp"  // ModelError

namespace oac::sim {

using namespace micronav;

namespace {

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// c + k o, component by component.
Vec3 along(const Vec3& c, double k, const Vec3& o) { return {c[0] + k * o[0], c[1] + k * o[1], c[2] + k * o[2]}; }

// The unit quaternion (w, x, y, z) of the rotation whose columns are the
// orthonormal axes x, y, z (the largest-diagonal branch for accuracy, w >= 0).
std::array<double, 4> axes_quat(const Vec3& x, const Vec3& y, const Vec3& z) {
  const double m[3][3] = {{x[0], y[0], z[0]}, {x[1], y[1], z[1]}, {x[2], y[2], z[2]}};
  const double t = m[0][0] + m[1][1] + m[2][2];
  std::array<double, 4> q;
  if (t > 0) {
    const double w = 0.5 * std::sqrt(1 + t);
    q = {w, (m[2][1] - m[1][2]) / (4 * w), (m[0][2] - m[2][0]) / (4 * w), (m[1][0] - m[0][1]) / (4 * w)};
  } else if (m[0][0] >= m[1][1] && m[0][0] >= m[2][2]) {
    const double a = 0.5 * std::sqrt(1 + m[0][0] - m[1][1] - m[2][2]);
    q = {(m[2][1] - m[1][2]) / (4 * a), a, (m[0][1] + m[1][0]) / (4 * a), (m[0][2] + m[2][0]) / (4 * a)};
  } else if (m[1][1] >= m[2][2]) {
    const double b = 0.5 * std::sqrt(1 - m[0][0] + m[1][1] - m[2][2]);
    q = {(m[0][2] - m[2][0]) / (4 * b), (m[0][1] + m[1][0]) / (4 * b), b, (m[1][2] + m[2][1]) / (4 * b)};
  } else {
    const double c = 0.5 * std::sqrt(1 - m[0][0] - m[1][1] + m[2][2]);
    q = {(m[1][0] - m[0][1]) / (4 * c), (m[0][2] + m[2][0]) / (4 * c), (m[1][2] + m[2][1]) / (4 * c), c};
  }
  if (q[0] < 0)
    for (double& v : q) v = -v;
  const double n = std::sqrt(0.0 + q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& v : q) v /= n;
  return q;
}

const mjsDefault* require_default(const mjSpec* spec, const char* classname) {
  const mjsDefault* def = mjs_findDefault(spec, classname);
  if (!def)
    throw ModelError(std::string("the spec has no default class '") + classname +
                     "' (mjcf/scenes/defaults.xml must be part of it)");
  return def;
}

void set_xyaxes(mjsOrientation& alt, const Vec3& x, const Vec3& y) {
  alt.type = mjORIENTATION_XYAXES;
  for (int i = 0; i < 3; ++i) alt.xyaxes[i] = six_digits(x[i]), alt.xyaxes[3 + i] = six_digits(y[i]);
}

// Neither collides nor is collided with: drawn, or carrying mass only.
void no_contact(mjsGeom* geom) { geom->contype = 0, geom->conaffinity = 0; }

// One element with a tip of its own: the package (drawn only, 0.3 g), the
// tip (collides; the dome mesh on the probe, a sphere cap on the Karlsruhe
// hand's fingertips) and a site for the element frame (x toward N, y toward
// W, z out). `centre` is the package's base centre.
enum class Tip { kDome, kSphere };
void add_element(mjSpec* spec, mjsBody* body, const std::string& name, const Vec3& centre, const Vec3& out,
                 const Vec3& north, Tip tip, std::optional<ContactBits> tip_contact) {
  const Vec3 west = cross(out, north);
  const Vec3 sensing = along(centre, kPackage, out);
  const Vec3 package_centre = along(centre, 0.5 * kPackage, out);

  mjsGeom* package = mjs_addGeom(body, nullptr);
  set_name(package->element, name + "_package");
  package->type = mjGEOM_BOX;
  set3(package->size, six_digits(Vec3{kHalf, kHalf, kPackage / 2}));
  set3(package->pos, six_digits(package_centre));
  set_xyaxes(package->alt, north, west);
  set_string(package->material, "fsr_package");
  no_contact(package);
  package->mass = 0.0003;
  package->group = 1;

  mjsGeom* tip_geom = mjs_addGeom(body, require_default(spec, "tactile_tip"));
  set_name(tip_geom->element, name + "_tip");
  if (tip_contact) tip_geom->contype = tip_contact->contype, tip_geom->conaffinity = tip_contact->conaffinity;
  if (tip == Tip::kDome) {
    tip_geom->type = mjGEOM_MESH;
    set_string(tip_geom->meshname, "micronav_tip");
    set3(tip_geom->pos, six_digits(sensing));
    set_xyaxes(tip_geom->alt, north, west);
  } else {
    tip_geom->type = mjGEOM_SPHERE;
    tip_geom->size[0] = six_digits(kFingerTipRadius);
    set3(tip_geom->pos, six_digits(along(sensing, kTipTop - kFingerTipRadius, out)));
  }

  mjsSite* site = mjs_addSite(body, nullptr);
  set_name(site->element, name);
  set3(site->pos, six_digits(sensing));
  set_xyaxes(site->alt, north, west);
  site->size[0] = 0.001;
  site->group = 5;
}

// The element frame of a finger element as a custom numeric (size 7): the
// sensing plane's centre in the finger body (3), the orientation (4; x toward
// N, y toward W, z out), as a site's pos and quat would be.
void add_element_frame(mjSpec* spec, const std::string& name, const Vec3& sensing, const Vec3& out,
                       const Vec3& north) {
  const Vec3 west = cross(out, north);
  const auto q = axes_quat(north, west, out);
  const Vec3 pos = six_digits(sensing);
  // + 0.0: a negative zero is stored as zero (the frames always were).
  const double data[7] = {pos[0] + 0.0, pos[1] + 0.0, pos[2] + 0.0, q[0] + 0.0, q[1] + 0.0, q[2] + 0.0, q[3] + 0.0};
  mjsNumeric* numeric = mjs_addNumeric(spec);
  set_name(numeric->element, name);
  mjs_setDouble(numeric->data, data, 7);
  numeric->size = 7;
}

// A 2 x 2 module on the inner face: elements with sphere tips of their own
// and numeric frames (no package geom, no site).
void add_numeric_sphere_module(mjSpec* spec, mjsBody* body, const std::string& array, const std::vector<Vec3>& centres,
                               const Vec3& out, const Vec3& north) {
  const mjsDefault* tip_class = require_default(spec, "tactile_tip");
  for (std::size_t k = 0; k < centres.size(); ++k) {
    const std::string name = "tac_" + array + "_" + std::to_string(k);
    const Vec3 sensing = along(centres[k], kPackage, out);
    add_element_frame(spec, name, sensing, out, north);
    mjsGeom* tip = mjs_addGeom(body, tip_class);
    set_name(tip->element, name + "_tip");
    tip->type = mjGEOM_SPHERE;
    tip->size[0] = six_digits(kFingerTipRadius);
    set3(tip->pos, six_digits(along(sensing, kTipTop - kFingerTipRadius, out)));
  }
}

// A 2 x 2 array module ([D] Fig. 1(b)), 16 sensing points, under rubber that
// stands kTipTop above their sensing plane: a face of the finger's shell, the
// box `geom`. Its elements get numeric frames, and a text tac_<array>_pad
// names the geom whose face carries them; the reading shares that face's
// contacts out to the elements (elements.cpp, docs/tactile.md, "The module pad").
void add_shell_module(mjSpec* spec, const std::string& array, const std::vector<Vec3>& centres, const Vec3& out,
                      const Vec3& north, const std::string& geom) {
  for (std::size_t k = 0; k < centres.size(); ++k)
    add_element_frame(spec, "tac_" + array + "_" + std::to_string(k), along(centres[k], kPackage, out), out, north);
  mjsText* pad = mjs_addText(spec);
  set_name(pad->element, "tac_" + array + "_pad");
  set_string(pad->data, geom);
}

// The five-sided finger of deliverable Fig. 1(a) on the PG70 jaw: the plain
// finger's 20 x 30 x 60 mm with its core recessed on the inner face and the
// tip by the elements' thickness, so the grasp geometry (jaw opening, TCP 18
// mm from the finger ends) stays that of the plain finger; the shell stands
// that thickness beyond the core's outer face and flanks. A 2 x 2 module (16
// sensing points, [D] Fig. 1(b)) on each of the inner face, outer face, both
// flanks and the tip, around the grasp zone at the TCP's height (z = 42 mm).
void add_tactile_finger(mjSpec* spec, mjsBody* finger, bool positive) {
  const double s = positive ? 1.0 : -1.0;
  const std::string tag = positive ? "fpos" : "fneg";
  const double x_in = s * kThickness, x_out = s * (kThickness + 0.020);
  const double z_tip = 0.060 - kThickness;
  const double zc = 0.042;
  const Vec3 up{0.0, 0.0, -1.0};  // N toward the gripper base: the lifting direction ([D] §III-C)
  const double mid_x = s * (kThickness + 0.010);

  finger->explicitinertial = true;
  finger->mass = kFingerInertia.mass;
  set3(finger->ipos, {s * kFingerInertia.centre[0], kFingerInertia.centre[1], kFingerInertia.centre[2]});
  set4(finger->iquat, {1, 0, 0, 0});
  set3(finger->inertia, kFingerInertia.principal);

  // The shell: the core with the rubber of the outer, flank and tip modules
  // over its whole faces, one box (its inner face is where the core's was,
  // behind the inner caps). One geom instead of the core and four pads saves
  // about 1,000 instructions a step each (docs/tactile.md, "The module pad").
  const double rubber = kPackage + kTipTop;
  const std::string shell_name = std::string("pg70_finger_") + (positive ? "pos" : "neg");
  const double x_far = s * (kThickness + 0.020 + rubber);
  mjsGeom* shell = mjs_addGeom(finger, require_default(spec, "tactile_tip"));
  set_name(shell->element, shell_name);
  shell->type = mjGEOM_BOX;
  set3(shell->size, six_digits(Vec3{(0.020 + rubber) / 2, 0.015 + rubber, (z_tip + rubber) / 2}));
  set3(shell->pos, six_digits(Vec3{(x_in + x_far) / 2, 0, (z_tip + rubber) / 2}));
  shell->mass = 0.05;

  std::vector<Vec3> inner, outer, flank_yp, flank_yn, tip;
  for (double z : {zc - 0.005, zc + 0.005})
    for (double y : {-0.005, 0.005}) inner.push_back({x_in, y, z}), outer.push_back({x_out, y, z});
  for (double z : {zc - 0.005, zc + 0.005})
    for (double dx : {-0.005, 0.005}) flank_yp.push_back({mid_x + dx, 0.015, z}), flank_yn.push_back({mid_x + dx, -0.015, z});
  for (double y : {-0.005, 0.005})
    for (double dx : {-0.005, 0.005}) tip.push_back({mid_x + dx, y, z_tip});
  add_numeric_sphere_module(spec, finger, tag + "_inner", inner, {-s, 0.0, 0.0}, up);
  add_shell_module(spec, tag + "_outer", outer, {s, 0.0, 0.0}, up, shell_name);
  add_shell_module(spec, tag + "_flank_yp", flank_yp, {0.0, 1.0, 0.0}, up, shell_name);
  add_shell_module(spec, tag + "_flank_yn", flank_yn, {0.0, -1.0, 0.0}, up, shell_name);
  add_shell_module(spec, tag + "_tip", tip, {0.0, 0.0, 1.0}, {s, 0.0, 0.0}, shell_name);
}

}  // namespace

double six_digits(double v) { return as_written(v, 6); }

Vec3 six_digits(const Vec3& v) { return {six_digits(v[0]), six_digits(v[1]), six_digits(v[2])}; }

void add_tactile_materials(mjSpec* spec) {
  struct Look {
    const char* name;
    std::array<float, 4> rgba;
    float specular;
  };
  for (const Look& look : {Look{"fsr_package", {0.75f, 0.65f, 0.25f, 1.0f}, 0.3f},
                           Look{"tactile_rubber", {0.08f, 0.08f, 0.09f, 1.0f}, 0.1f}}) {
    if (mjs_findElement(spec, mjOBJ_MATERIAL, look.name)) continue;
    mjsMaterial* material = mjs_addMaterial(spec, nullptr);
    set_name(material->element, look.name);
    for (int i = 0; i < 4; ++i) material->rgba[i] = look.rgba[i];
    material->specular = look.specular;
  }
}

void add_micronav_tip_mesh(mjSpec* spec) {
  if (mjs_findElement(spec, mjOBJ_MESH, "micronav_tip")) return;
  std::vector<float> vertices;
  const auto vertex = [&](double x, double y, double z) {
    for (double v : {x, y, z}) vertices.push_back(static_cast<float>(six_digits(v)));
  };
  for (int k = 0; k < kTipSegments; ++k) {
    const double a = 2 * M_PI * k / kTipSegments;
    vertex(kHalf * std::cos(a), kHalf * std::sin(a), 0.0);
  }
  for (int ring = kTipRings; ring > 0; --ring) {
    const double rho = kHalf * ring / kTipRings;
    const double z = kSlab + std::sqrt(kDomeRadius * kDomeRadius - rho * rho) - (kDomeRadius - kDomeHeight);
    for (int k = 0; k < kTipSegments; ++k) {
      const double a = 2 * M_PI * (k + 0.5 * (ring % 2)) / kTipSegments;
      vertex(rho * std::cos(a), rho * std::sin(a), z);
    }
  }
  vertex(0.0, 0.0, kSlab + kDomeHeight);
  mjsMesh* mesh = mjs_addMesh(spec, nullptr);
  set_name(mesh->element, "micronav_tip");
  mjs_setFloat(mesh->uservert, vertices.data(), static_cast<int>(vertices.size()));
}

void add_sphere_module(mjSpec* spec, mjsBody* body, const std::string& array, const std::vector<Vec3>& centres,
                       const Vec3& out, const Vec3& north, std::optional<ContactBits> tip_contact) {
  for (std::size_t k = 0; k < centres.size(); ++k)
    add_element(spec, body, "tac_" + array + "_" + std::to_string(k), centres[k], out, north, Tip::kSphere,
                tip_contact);
}

mjsBody* add_tactile_probe(mjSpec* spec, mjsBody* mount) {
  add_tactile_materials(spec);
  add_micronav_tip_mesh(spec);
  // A single MicroNav element at the end of a rod ([D] §II: one element on
  // one finger for the calibration; §III-A/B: one finger for the surface
  // experiments). The element faces +z of the mount (the tool axis), N along +x.
  mjsBody* probe = mjs_addBody(mount, nullptr);
  set_name(probe->element, "tactile_probe");
  mjsGeom* rod = mjs_addGeom(probe, nullptr);
  set_name(rod->element, "probe_rod");
  rod->type = mjGEOM_BOX;
  set3(rod->size, {0.005, 0.005, 0.030});
  set3(rod->pos, {0, 0, 0.030});
  set_string(rod->material, "finger_dark");
  rod->mass = 0.05;
  no_contact(rod);
  rod->group = 1;
  add_element(spec, probe, "tac_probe_0", {0.0, 0.0, 0.060}, {0.0, 0.0, 1.0}, {1.0, 0.0, 0.0}, Tip::kDome,
              std::nullopt);
  return probe;
}

void add_pg70_tactile_fingers(mjSpec* spec, mjsBody* pg70) {
  if (mjs_findChild(pg70, "pg70_finger_pos") || mjs_findChild(pg70, "pg70_finger_neg"))
    throw ModelError("add_pg70_tactile_fingers: the PG70 still has its plain fingers");
  add_tactile_materials(spec);
  // The tip mesh comes with the tactile assets though the fingers' tips are
  // spheres and boxes: the models have always had it, and the compiled model
  // stays what it was.
  add_micronav_tip_mesh(spec);
  const mjsDefault* jaw = require_default(spec, "pg70_finger");
  for (bool positive : {true, false}) {
    const std::string name = positive ? "pg70_finger_pos" : "pg70_finger_neg";
    mjsBody* finger = mjs_addBody(pg70, nullptr);
    set_name(finger->element, name);
    set3(finger->pos, {0, 0, 0.093});
    mjsJoint* joint = mjs_addJoint(finger, jaw);
    set_name(joint->element, name);
    set3(joint->axis, {positive ? 1.0 : -1.0, 0, 0});
    // The drive's velocity damping (400 N s/m on top of the guide's 20) lives
    // on the driven jaw rather than in the controller: MuJoCo integrates
    // joint damping implicitly, so it stays stable at any time step, where
    // the same term in the control law (explicit) is unstable above ~1.5 ms
    // for the jaw's 0.15 kg (mjcf/grippers/pg70.xml).
    if (positive) joint->damping[0] = 420;
    add_tactile_finger(spec, finger, positive);
  }
}

// The weld's torquescale (eq_data[10] of a weld), see add_cartesian_mount.
constexpr double kMountWeldTorqueScale = 52;

mjsBody* add_cartesian_mount(mjSpec* spec, mjsBody* parent) {
  // A tool carried without the arm: a free body welded to a mocap target that
  // the experiment moves (a Cartesian velocity command to an ideal arm;
  // docs/tactile.md says where this differs from the RX60). Its z axis, the
  // tool axis, points down at the start, as the RX60's at home.
  const Vec3 start{0.45, 0, 0.10};
  const std::array<double, 4> tool_down{0, 1, 0, 0};
  mjsBody* target = mjs_addBody(parent, nullptr);
  set_name(target->element, "mount_target");
  target->mocap = true;
  set3(target->pos, start);
  set4(target->quat, tool_down);
  mjsGeom* marker = mjs_addGeom(target, nullptr);
  set_name(marker->element, "mount_target");
  marker->type = mjGEOM_SPHERE;
  marker->size[0] = 0.004;
  no_contact(marker);
  marker->group = 5;
  const float green[4] = {0, 1, 0, 0.3f};
  for (int i = 0; i < 4; ++i) marker->rgba[i] = green[i];

  mjsBody* mount = mjs_addBody(parent, nullptr);
  set_name(mount->element, "mount");
  set3(mount->pos, start);
  set4(mount->quat, tool_down);
  mjsJoint* free_joint = mjs_addFreeJoint(mount);
  set_name(free_joint->element, "mount_free");
  mjsGeom* flange = mjs_addGeom(mount, nullptr);
  set_name(flange->element, "mount_flange");
  flange->type = mjGEOM_CYLINDER;
  flange->size[0] = 0.03, flange->size[1] = 0.006;
  set_string(flange->material, "ft_grey");
  flange->mass = 0.4;
  no_contact(flange);
  flange->group = 1;

  mjsEquality* weld = mjs_addEquality(spec, nullptr);
  set_name(weld->element, "mount_weld");
  weld->type = mjEQ_WELD;
  weld->objtype = mjOBJ_BODY;
  set_string(weld->name1, "mount_target");
  set_string(weld->name2, "mount");
  // The weld point at the mount's origin (anchor 0 0 0): the spec's default
  // data are shared by every equality type and put the joint coupling's
  // linear coefficient (1) where a weld's anchor y is. The relative pose is
  // left unset, so it is the one at qpos0 (the two bodies coincide).
  weld->data[0] = 0, weld->data[1] = 0, weld->data[2] = 0;
  weld->solref[0] = 0.002, weld->solref[1] = 1;
  weld->solimp[0] = 0.95, weld->solimp[1] = 0.99, weld->solimp[2] = 0.001;
  // The tool is carried as stiffly in rotation as in translation, as by the
  // RX60. MuJoCo 4 gives the weld's rotational rows the mount's rotational
  // inverse weight (6202 for the probe against 2.27 translational), so with
  // torquescale 1 they are about 2700 times softer and the mount tilts under
  // the tip's push. The rows' stiffness grows with torquescale squared (the
  // residual and the Jacobian are scaled, the regularisation is not), and
  // sqrt(6202 / 2.27) = 52 gives them the translational rows' stiffness
  // again, as MuJoCo 2.2.2's diagonal approximation did (docs/tactile.md).
  weld->data[10] = kMountWeldTorqueScale;
  return mount;
}

}  // namespace oac::sim
