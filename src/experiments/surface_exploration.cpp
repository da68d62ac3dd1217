// `surface_exploration` ([D] §III-B and its appendix, Fig. 7): the probe's
// element explores an upside-down bowl fixed on the table by the appendix's
// cycle of three phases:
//   1. move along the sensor normal n until the reading exceeds a threshold;
//   2. two PI loops together: the total force f_c to f_d by a velocity along
//      n (e_n = f_d - f_c, v_n = a1 e_n + a2 ∫e_n), and the alignment by a
//      rotation about the sensor's centre, about the axis perpendicular to n
//      and e_r = p - p_c (θ̇ = b1 |e_r| + b2 ∫|e_r|), until e_n and |e_r| are
//      small; then p_c and n are the surface point and normal;
//   3. lift off until the contact is released, move a short distance
//      tangentially, and again from 1.
// Every reading comes from the sensor model (TactileSensors::read); the
// bowl's geometry only scores the points. docs/tactile.md: what differs
// from [D] (one element instead of the array of four).
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/numeric.hpp"
#include "experiments/experiments.hpp"
#include "experiments/tactile_rig.hpp"
#include "harness/typed_params.hpp"
#include "sim/workcell.hpp"

namespace oac::experiments {

namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const auto hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

Eigen::Matrix3d mat3(const mjtNum* m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[3 * i + j];
  return r;
}

Eigen::Vector3d vec3(const mjtNum* v) { return {v[0], v[1], v[2]}; }

// The true surface, for scoring only: the distance to the union of an
// object's collision geoms (boxes and cylinders: what the bowl, the plates
// and the boxes are made of) and the outward normals of the faces there. At
// an edge (the top disc's rim, a seam between wall boxes) every face within
// `kEdgeTolerance` counts: the normal there is any of theirs.
constexpr double kEdgeTolerance = 0.5e-3;  // m

struct SurfaceTruth {
  double distance = std::numeric_limits<double>::infinity();  // m, < 0 inside
  std::vector<Eigen::Vector3d> normals;                         // world frame
};

// A box's signed distance and the faces near the point, in the box frame.
SurfaceTruth box_surface(const Eigen::Vector3d& p, const Eigen::Vector3d& half) {
  const Eigen::Vector3d q = p.cwiseAbs() - half;
  SurfaceTruth t;
  const Eigen::Vector3d outside = q.cwiseMax(0.0);
  t.distance = outside.norm() > 0 ? outside.norm() : q.maxCoeff();
  for (int axis = 0; axis < 3; ++axis) {
    bool within = std::abs(q[axis]) <= kEdgeTolerance;
    for (int other = 0; other < 3; ++other)
      if (other != axis) within = within && q[other] <= kEdgeTolerance;
    if (!within) continue;
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[axis] = p[axis] >= 0 ? 1.0 : -1.0;
    t.normals.push_back(n);
  }
  return t;
}

// A cylinder's (axis z, radius r, half-height h) signed distance and faces.
SurfaceTruth cylinder_surface(const Eigen::Vector3d& p, double r, double h) {
  const double radial = std::hypot(p.x(), p.y());
  const Eigen::Vector2d q(radial - r, std::abs(p.z()) - h);
  SurfaceTruth t;
  const Eigen::Vector2d outside = q.cwiseMax(0.0);
  t.distance = outside.norm() > 0 ? outside.norm() : q.maxCoeff();
  if (std::abs(q.y()) <= kEdgeTolerance && q.x() <= kEdgeTolerance) t.normals.push_back({0, 0, p.z() >= 0 ? 1.0 : -1.0});
  if (std::abs(q.x()) <= kEdgeTolerance && q.y() <= kEdgeTolerance && radial > 1e-12)
    t.normals.push_back({p.x() / radial, p.y() / radial, 0});
  return t;
}

SurfaceTruth true_surface(const mjModel* m, const mjData* d, int body, const Eigen::Vector3d& x) {
  std::vector<std::pair<SurfaceTruth, Eigen::Matrix3d>> per_geom;
  double nearest = std::numeric_limits<double>::infinity();
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body || (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0)) continue;
    const Eigen::Matrix3d R = mat3(d->geom_xmat + 9 * g);
    const Eigen::Vector3d local = R.transpose() * (x - vec3(d->geom_xpos + 3 * g));
    const mjtNum* s = m->geom_size + 3 * g;
    SurfaceTruth t;
    if (m->geom_type[g] == mjGEOM_BOX) t = box_surface(local, Eigen::Vector3d(s[0], s[1], s[2]));
    else if (m->geom_type[g] == mjGEOM_CYLINDER) t = cylinder_surface(local, s[0], s[1]);
    else continue;
    nearest = std::min(nearest, t.distance);
    per_geom.emplace_back(std::move(t), R);
  }
  SurfaceTruth best;
  best.distance = nearest;
  for (const auto& [t, R] : per_geom)
    if (t.distance <= nearest + kEdgeTolerance)
      for (const auto& n : t.normals) best.normals.push_back(R * n);
  return best;
}

// The angle (deg) between a measured normal and the nearest true one.
double normal_error_deg(const SurfaceTruth& truth, const Eigen::Vector3d& n) {
  double best = 180.0;
  for (const auto& t : truth.normals) best = std::min(best, std::acos(std::clamp(t.dot(n), -1.0, 1.0)) * 180 / M_PI);
  return best;
}

// The probe on the mount as the controller commands it: the mount's pose is
// the arm's Cartesian set-point, and the element frame rides on it.
class ProbeCommand {
 public:
  ProbeCommand(harness::TrialContext& ctx, const tactile::Element& element) : ctx_(ctx), element_(element) {
    const mjModel* m = ctx.model();
    mocap_ = m->body_mocapid[mj_name2id(m, mjOBJ_BODY, "mount_target")];
    const int mount = mj_name2id(m, mjOBJ_BODY, "mount");
    mj_forward(m, ctx.data);
    const Eigen::Matrix3d Rm = mat3(ctx.data->xmat + 9 * mount);
    const Eigen::Matrix3d Rs = mat3(ctx.data->site_xmat + 9 * element.site);
    site_in_mount_ = Rm.transpose() * (vec3(ctx.data->site_xpos + 3 * element.site) - vec3(ctx.data->xpos + 3 * mount));
    site_rot_in_mount_ = Rm.transpose() * Rs;
    // The tip's apex on the element's z axis: the tool's own geometry (the
    // rubber dome's height above the sensing plane), from its mesh.
    const int g = element.tip_geom, mesh = m->geom_dataid[g];
    apex_ = 0;
    if (m->geom_type[g] == mjGEOM_MESH && mesh >= 0) {
      const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
      const Eigen::Matrix3d Rg = mat3(ctx.data->geom_xmat + 9 * g);
      const Eigen::Vector3d z = Rs.col(2), o = vec3(ctx.data->site_xpos + 3 * element.site);
      for (int i = 0; i < m->mesh_vertnum[mesh]; ++i) {
        const Eigen::Vector3d w = vec3(ctx.data->geom_xpos + 3 * g) + Rg * Eigen::Vector3d(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
        apex_ = std::max(apex_, z.dot(w - o));
      }
    }
  }

  Eigen::Vector3d mount_position() const { return vec3(ctx_.data->mocap_pos + 3 * mocap_); }
  Eigen::Quaterniond mount_orientation() const {
    const mjtNum* q = ctx_.data->mocap_quat + 4 * mocap_;
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  }
  // The commanded element frame in the world.
  Eigen::Matrix3d element_rotation() const { return mount_orientation().toRotationMatrix() * site_rot_in_mount_; }
  Eigen::Vector3d element_centre() const { return mount_position() + mount_orientation() * site_in_mount_; }
  // The sensor normal (out of the finger, toward what it touches).
  Eigen::Vector3d normal() const { return element_rotation().col(2); }

  void set(const Eigen::Vector3d& mount_pos, const Eigen::Quaterniond& mount_q) {
    for (int k = 0; k < 3; ++k) ctx_.data->mocap_pos[3 * mocap_ + k] = mount_pos[k];
    const Eigen::Quaterniond q = mount_q.normalized();
    ctx_.data->mocap_quat[4 * mocap_ + 0] = q.w();
    ctx_.data->mocap_quat[4 * mocap_ + 1] = q.x();
    ctx_.data->mocap_quat[4 * mocap_ + 2] = q.y();
    ctx_.data->mocap_quat[4 * mocap_ + 3] = q.z();
  }
  // Moves the set-point by `delta` and turns it by the rotation vector
  // `turn` (rad) about `pivot` (world).
  void move(const Eigen::Vector3d& delta, const Eigen::Vector3d& turn, const Eigen::Vector3d& pivot) {
    const Eigen::Vector3d c = pivot;
    const double angle = turn.norm();
    const Eigen::Quaterniond r = angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, turn / angle))
                                           : Eigen::Quaterniond::Identity();
    set(c + r * (mount_position() - c) + delta, r * mount_orientation());
  }
  // The mount pose of orientation `mount_q` that puts the element's centre at `centre`.
  std::pair<Eigen::Vector3d, Eigen::Quaterniond> pose_for(const Eigen::Vector3d& centre, const Eigen::Quaterniond& mount_q) const {
    return {centre - mount_q * site_in_mount_, mount_q};
  }

  // The measured element frame (the arm's own pose sensing).
  Eigen::Matrix3d measured_rotation() const { return mat3(ctx_.data->site_xmat + 9 * element_.site); }
  Eigen::Vector3d measured_centre() const { return vec3(ctx_.data->site_xpos + 3 * element_.site); }
  double apex() const { return apex_; }

 private:
  harness::TrialContext& ctx_;
  const tactile::Element& element_;
  int mocap_ = -1;
  Eigen::Vector3d site_in_mount_;
  Eigen::Matrix3d site_rot_in_mount_;
  double apex_ = 0;
};

struct ExploredPoint {
  int line = 0, step = 0;
  Eigen::Vector3d point, normal;    // measured: p_c (on the tip's apex) and the outward surface normal
  double align_s = 0;               // s of phase 2
  double force_n = 0;               // f_c when stored (the reading)
  double true_force_n = 0;          // the tip's true normal load then (scoring)
  double point_error_mm = 0, normal_error_deg = 0;
};

// The parameters of a surface exploration run ([D]'s appendix gives the three
// phases and the PI loops, not their gains: the values are ours, for the
// mount's stiff contact).
struct SurfaceExplorationParams {
  MicronavParamGroup micronav;
  std::string surface_object;  // empty: the first object of the scene
  double f_d_n = 1.5;
  double a1_mm_s_per_n = 0.1;
  // 0.01 since MuJoCo 4.2 (0.02 before): with 0.02 the first alignment on
  // the 15 deg plate took 6.40 s (2.2.2: 5.37 s) while the reading sat under
  // f_d; with 0.01 it takes 0.59 s (2.2.2: 0.62 s), and the shipped
  // exploration stores as many points (docs/tactile.md).
  double a2_mm_s2_per_n = 0.01;
  double b1_deg_s_per_mm = 20.0;
  double b2_deg_s2_per_mm = 5.0;
  double contact_threshold_n = 0.3;
  double force_tolerance_n = 0.15;
  double alignment_tolerance_mm = 0.2;
  double control_hz = 100.0;
  double error_filter_s = 0.05;
  double max_turn_rate_deg_s = 30.0;
  double settle_s = 0.05;
  double max_align_s = 6.0;
  double approach_speed_mm_s = 1.0;
  double approach_max_mm = 30.0;
  double lift_speed_mm_s = 2.0;
  double release_margin_mm = 0.5;
  double step_mm = 8.0;
  double step_speed_mm_s = 20.0;
  int lines = 4;
  int steps_per_line = 16;
  double heading_deg = 0.0;
  double min_height_mm = 12.0;
  double start_x = 0.45;
  double start_y = 0.0;
  double start_z = -0.18;
  double start_tilt_deg = 0.0;

  template <class Visitor>
  void visit(Visitor& v) {
    micronav.visit(v);
    v("surface_object", surface_object,
      {.meaning = "the object whose true surface scores the points (empty: the scene's first)", .source = "ours"});
    v("f_d_n", f_d_n,
      {.unit = "N", .meaning = "the desired total force f_d", .source = "ours ([D] gives none)", .min = 0.3,
       .max = 10.0});
    v("a1_mm_s_per_n", a1_mm_s_per_n,
      {.unit = "(mm/s)/N", .meaning = "a1 of the force PI loop (for the mount's stiff contact)", .source = "ours",
       .min = 0.0, .max = 100.0});
    v("a2_mm_s2_per_n", a2_mm_s2_per_n,
      {.unit = "(mm/s^2)/N", .meaning = "a2 of the force PI loop", .source = "ours", .min = 0.0, .max = 1000.0});
    v("b1_deg_s_per_mm", b1_deg_s_per_mm,
      {.unit = "(deg/s)/mm", .meaning = "b1 of the alignment PI loop", .source = "ours", .min = 0.0, .max = 10000.0});
    v("b2_deg_s2_per_mm", b2_deg_s2_per_mm,
      {.unit = "(deg/s^2)/mm", .meaning = "b2 of the alignment PI loop", .source = "ours", .min = 0.0,
       .max = 100000.0});
    v("contact_threshold_n", contact_threshold_n,
      {.unit = "N", .meaning = "phase 1 stops when the element reads this", .source = "ours", .min = 0.0,
       .max = 10.0});
    v("force_tolerance_n", force_tolerance_n,
      {.unit = "N", .meaning = "|e_n| counted as small", .source = "ours", .min = 0.001, .max = 10.0});
    v("alignment_tolerance_mm", alignment_tolerance_mm,
      {.unit = "mm", .meaning = "|e_r| counted as small", .source = "ours", .min = 0.001, .max = 5.0});
    v("control_hz", control_hz,
      {.unit = "Hz",
       .meaning = "the controller's rate on the mean readings of its period (a sensor module on a serial line)",
       .source = "ours", .min = 1.0, .max = 1000.0});
    v("error_filter_s", error_filter_s,
      {.unit = "s", .meaning = "time constant of the low-pass on e_r (0: none)", .source = "ours", .min = 0.0,
       .max = 5.0});
    v("max_turn_rate_deg_s", max_turn_rate_deg_s,
      {.unit = "deg/s", .meaning = "the alignment's turn rate is limited to this", .source = "ours", .min = 0.1,
       .max = 1000.0});
    v("settle_s", settle_s,
      {.unit = "s", .meaning = "both errors small this long before storing", .source = "ours", .min = 0.001,
       .max = 5.0});
    v("max_align_s", max_align_s,
      {.unit = "s", .meaning = "phase 2 gives up after this (a failed alignment)", .source = "ours", .min = 0.05,
       .max = 60.0});
    v("approach_speed_mm_s", approach_speed_mm_s,
      {.unit = "mm/s", .meaning = "approach speed of phase 1 along the sensor normal", .source = "ours", .min = 0.01,
       .max = 100.0});
    v("approach_max_mm", approach_max_mm,
      {.unit = "mm", .meaning = "phase 1 gives up after this travel (the surface has ended)", .source = "ours",
       .min = 0.1, .max = 200.0});
    v("lift_speed_mm_s", lift_speed_mm_s,
      {.unit = "mm/s", .meaning = "lift speed of phase 3 off the surface", .source = "ours", .min = 0.01,
       .max = 100.0});
    v("release_margin_mm", release_margin_mm,
      {.unit = "mm", .meaning = "further off once the contact is released", .source = "ours", .min = 0.0,
       .max = 20.0});
    v("step_mm", step_mm,
      {.unit = "mm", .meaning = "the tangential step of phase 3", .source = "ours", .min = 0.1, .max = 100.0});
    v("step_speed_mm_s", step_speed_mm_s,
      {.unit = "mm/s", .meaning = "the tangential step's speed", .source = "ours", .min = 0.1, .max = 500.0});
    v("lines", lines,
      {.meaning = "lines of steps from the start point, at headings spread over 360 deg", .source = "ours",
       .min = 1.0, .max = 64.0});
    v("steps_per_line", steps_per_line,
      {.meaning = "cycles per line at most", .source = "ours", .min = 1.0, .max = 1000.0});
    v("heading_deg", heading_deg,
      {.unit = "deg", .meaning = "the first line's heading in the base frame", .source = "ours", .min = -360.0,
       .max = 360.0});
    v("min_height_mm", min_height_mm,
      {.unit = "mm", .meaning = "a line ends when a point lies this low above the table (the tool keeps clear of it)",
       .source = "ours", .min = 0.0, .max = 500.0});
    v("start_x", start_x,
      {.unit = "m", .meaning = "x of the given start point ([D]), base frame", .source = "ours", .min = -2.0,
       .max = 2.0});
    v("start_y", start_y,
      {.unit = "m", .meaning = "y of the given start point", .source = "ours", .min = -2.0, .max = 2.0});
    v("start_z", start_z,
      {.unit = "m", .meaning = "z of the given start point (above the surface: phase 1 finds it)", .source = "ours",
       .min = -0.25, .max = 1.0});
    v("start_tilt_deg", start_tilt_deg,
      {.unit = "deg", .meaning = "the start orientation's tilt from tool-down (toward N)", .source = "ours",
       .min = -80.0, .max = 80.0});
  }
};

harness::TrialResult run_surface_exploration(harness::TrialContext& ctx, const SurfaceExplorationParams& p) {
  const mjModel* m = ctx.model();
  mjData* d = ctx.data;
  const double dt = m->opt.timestep;
  const tactile::MicronavParams model = p.micronav.model();
  const tactile::TactileSensors sensors(m, model, ctx.seed);
  const int probe = sensors.find("tac_probe_0");
  if (probe < 0) throw std::runtime_error("surface_exploration needs the tactile_probe robot");
  const auto& element = sensors.elements()[probe];
  Rng noise(ctx.seed, "tactile_noise");

  // The explored object: named, or the scene's first (scoring only).
  int body = -1;
  for (std::size_t i = 0; i < ctx.workcell.objects.size(); ++i)
    if (p.surface_object.empty() || ctx.workcell.objects[i].name == p.surface_object) {
      body = ctx.workcell.object_body[i];
      break;
    }
  if (body < 0) throw std::runtime_error("surface_exploration: no object '" + p.surface_object + "' in the scene");

  // The appendix's coefficients and thresholds ([D] gives no numbers: ours).
  const double f_d = p.f_d_n;
  const double a1 = p.a1_mm_s_per_n / 1000.0, a2 = p.a2_mm_s2_per_n / 1000.0;
  const double b1 = p.b1_deg_s_per_mm * M_PI / 180 * 1000.0, b2 = p.b2_deg_s2_per_mm * M_PI / 180 * 1000.0;
  const double contact_threshold = p.contact_threshold_n;
  const double force_tol = p.force_tolerance_n;
  const double align_tol = p.alignment_tolerance_mm / 1000.0;
  const int control_steps = std::max(1, static_cast<int>(std::lround(1.0 / (p.control_hz * dt))));
  const double control_dt = control_steps * dt;
  const double error_alpha = 1.0 - std::exp(-control_dt / std::max(p.error_filter_s, 1e-9));
  const double max_turn_rate = p.max_turn_rate_deg_s * M_PI / 180;
  const int settle_cycles = std::max(1, static_cast<int>(std::lround(p.settle_s / control_dt)));
  const double max_align = p.max_align_s;
  const double approach_speed = p.approach_speed_mm_s / 1000.0;
  const double approach_max = p.approach_max_mm / 1000.0;
  const double lift_speed = p.lift_speed_mm_s / 1000.0;
  const double release_margin = p.release_margin_mm / 1000.0;
  const double step_length = p.step_mm / 1000.0;
  const double step_speed = p.step_speed_mm_s / 1000.0;
  const int lines = p.lines;
  const int steps = p.steps_per_line;
  const double min_height = sim::CellLayout::floor_z + p.min_height_mm / 1000.0;
  // The centre of contact p on the sensing plane from the four readings: the
  // element's half width times P ([D]: "from the geometry of the sensor array
  // and the force readings"; P = ±1 is a load wholly on one side).
  const double half_width = model.half_width;

  MountRig rig(ctx);
  ProbeCommand cmd(ctx, element);
  // [D]: "the controller program needs to be provided with location and
  // orientation of a point on the surface of the bowl as starting point".
  const Eigen::Vector3d start(p.start_x, p.start_y, p.start_z);
  const Eigen::Quaterniond down = tilted_tool(p.start_tilt_deg * M_PI / 180, 0);

  auto reading = [&] { return sensors.read(d, &noise)[probe]; };

  std::vector<ExploredPoint> points;
  // The first alignment, per control cycle: s since contact, f_c (N), |e_r|
  // (mm), P_1, P_2, the tip's true contact force x, y, z in the element frame
  // (N, scoring), the commanded and the measured tilt of the sensor normal
  // from the vertical (deg), |θ̇| (deg/s).
  nlohmann::json trace = nlohmann::json::array();
  int failed_approach = 0, failed_align = 0;
  double align_time_sum = 0;
  for (int line = 0; line < lines; ++line) {
    const double heading = (p.heading_deg + 360.0 * line / lines) * M_PI / 180;
    const Eigen::Vector3d h(std::cos(heading), std::sin(heading), 0);
    // The tip's apex at the start point (the element faces along the mount's z).
    const auto [mp, mq] = cmd.pose_for(start - cmd.apex() * (down * Eigen::Vector3d::UnitZ()), down);
    rig.place(mp, mq);
    rig.hold(0.05);
    for (int step = 0; step < steps; ++step) {
      // 1. Along the sensor normal until the reading exceeds the threshold.
      const Eigen::Vector3d n0 = cmd.normal();
      const bool touched = rig.move_by(n0 * approach_max, approach_speed,
                                       [&] { return reading().element_force() >= contact_threshold; });
      if (!touched) {
        ++failed_approach;
        break;  // nothing within reach: the surface ends here
      }
      // 2. The two PI loops (appendix) until both errors are small.
      double int_en = 0;
      Eigen::Vector3d int_er = Eigen::Vector3d::Zero();
      int good = 0;
      const double t0 = d->time;
      tactile::ElementReading r;
      // The controller runs at the sensor module's rate on the mean of the
      // readings since its last cycle; its commands (v_n, θ̇) hold over the
      // cycle, applied at every physics step (zero-order hold).
      double v_n = 0;
      Eigen::Vector3d omega = Eigen::Vector3d::Zero(), e_r_filtered = Eigen::Vector3d::Zero();
      Eigen::Vector3d pivot_offset = Eigen::Vector3d::Zero();
      while (d->time - t0 < max_align) {
        tactile::ElementReading mean;
        for (int k = 0; k < control_steps; ++k) {
          // The turn is about the centre of contact on the tip's face: its apex
          // moved by e_r ([D]: "rotating around the array center point",
          // where the array's tips touch). The rubber dome then rolls on the
          // surface. About the sensing plane's centre, 2 mm behind the apex,
          // the tip slides, MuJoCo's friction takes µ F_n at once, and its
          // moment (the [D] §II footnote) throws P across the element; about
          // the apex, a contact on the dome's flank lifts off.
          cmd.move(cmd.normal() * (v_n * dt), omega * dt, cmd.element_centre() + cmd.apex() * cmd.normal() + pivot_offset);
          rig.step();
          const auto now = reading();
          for (int q = 0; q < 4; ++q) mean.force[q] += now.force[q] / control_steps;
        }
        r = mean;
        // One element: f_c is its f_m (the four elements' sum in [D]).
        const double e_n = f_d - r.element_force();
        // Anti-windup: the integral's share stays within what f_d alone asks for.
        int_en = a2 > 0 ? std::clamp(int_en + e_n * control_dt, -a1 * f_d / a2, a1 * f_d / a2) : 0.0;
        v_n = a1 * e_n + a2 * int_en;
        const Eigen::Vector2d P = r.contact_vector();
        const Eigen::Matrix3d R = cmd.element_rotation();
        const Eigen::Vector3d e_r_now = R * Eigen::Vector3d(half_width * P.x(), half_width * P.y(), 0);
        // e_r low-passed: turning the tip drags it over the surface, and the
        // friction's moment shows in P at once (the [D] §II footnote), which
        // at the controller's rate would ring; the tilt itself changes slowly.
        e_r_filtered = e_r_filtered.isZero() ? e_r_now : e_r_filtered + error_alpha * (e_r_now - e_r_filtered);
        const Eigen::Vector3d e_r = e_r_filtered - e_r_filtered.dot(R.col(2)) * R.col(2);
        // About n × e_r at b1 |e_r| + b2 ∫...: the integral is of the vector
        // error, since ∫|e_r| never falls and would keep turning past alignment.
        const Eigen::Vector3d axis_rate = R.col(2).cross(e_r);  // |n × e_r| = |e_r|
        int_er += axis_rate * control_dt;
        omega = b1 * axis_rate + b2 * int_er;
        // P means nothing without a firm contact: no turning below the threshold.
        if (r.element_force() < contact_threshold) omega.setZero(), int_er.setZero();
        if (omega.norm() > max_turn_rate) omega *= max_turn_rate / omega.norm();
        pivot_offset = e_r;
        if (points.empty() && trace.size() < 400) {
          Eigen::Vector3d ft = Eigen::Vector3d::Zero();
          for (const auto& c : tactile::tip_contacts(m, d, element)) ft += c.force;
          trace.push_back({d->time - t0, r.element_force(), e_r.norm() * 1000.0, P.x(), P.y(), ft.x(), ft.y(), ft.z(), std::acos(-cmd.normal().z()) * 180 / M_PI, std::acos(-cmd.measured_rotation().col(2).z()) * 180 / M_PI, omega.norm() * 180 / M_PI});
        }
        good = std::abs(e_n) < force_tol && e_r.norm() < align_tol && r.element_force() > 0 ? good + 1 : 0;
        if (good >= settle_cycles) break;
      }
      const double align_s = d->time - t0;
      if (good < settle_cycles) {
        ++failed_align;
      } else {
        ExploredPoint e;
        e.line = line, e.step = step, e.align_s = align_s;
        const Eigen::Matrix3d Rm = cmd.measured_rotation();
        e.normal = -Rm.col(2);
        e.point = cmd.measured_centre() + cmd.apex() * Rm.col(2);
        e.force_n = r.element_force();
        for (const auto& c : tactile::tip_contacts(m, d, element)) e.true_force_n += -c.force.z();
        const SurfaceTruth truth = true_surface(m, d, body, e.point);
        e.point_error_mm = std::abs(truth.distance) * 1000.0;
        e.normal_error_deg = normal_error_deg(truth, e.normal);
        points.push_back(e);
        align_time_sum += align_s;
      }
      // 3. Off the surface until the contact is released, then a short step
      // tangential to the normal just found (or to the sensor's, after a
      // failed alignment), along this line's heading.
      const Eigen::Vector3d n = cmd.normal();
      rig.move_by(-n * 0.01, lift_speed, [&] { return reading().element_force() <= 0; });
      rig.move_by(-n * release_margin, lift_speed);
      Eigen::Vector3d t = h - h.dot(n) * n;
      if (t.norm() < 1e-6) break;
      rig.move_by(t.normalized() * step_length, step_speed);
      // The table is the robot's own workspace: keep the tool clear of it.
      if (!points.empty() && points.back().line == line && points.back().point.z() < min_height) break;
    }
    rig.move_by(Eigen::Vector3d(0, 0, 0.03), 0.05);
  }

  std::vector<double> point_errors, normal_errors;
  nlohmann::json fig7 = nlohmann::json::array();
  for (const auto& e : points) {
    point_errors.push_back(e.point_error_mm);
    normal_errors.push_back(e.normal_error_deg);
    fig7.push_back({{"line", e.line}, {"step", e.step},
                    {"point_m", {e.point.x(), e.point.y(), e.point.z()}},
                    {"normal", {e.normal.x(), e.normal.y(), e.normal.z()}},
                    {"point_error_mm", e.point_error_mm}, {"normal_error_deg", e.normal_error_deg},
                    {"align_s", e.align_s}, {"force_n", e.force_n}, {"true_force_n", e.true_force_n}});
  }
  harness::TrialResult res;
  res.metrics["point_error_mm"] = median(point_errors);
  res.metrics["normal_error_deg"] = median(normal_errors);
  res.metrics["point_error_p90_mm"] = percentile(point_errors, 0.9);
  res.metrics["normal_error_p90_deg"] = percentile(normal_errors, 0.9);
  res.metrics["points"] = static_cast<double>(points.size());
  res.metrics["failed_alignments"] = failed_align;
  res.metrics["failed_approaches"] = failed_approach;
  res.metrics["align_s"] = points.empty() ? std::nan("") : align_time_sum / points.size();
  std::vector<double> true_forces;
  for (const auto& e : points) true_forces.push_back(e.true_force_n);
  res.metrics["true_force_n"] = median(true_forces);
  res.details["fig7"] = fig7;
  res.details["first_alignment"] = trace;
  const Eigen::Vector3d body_pos = vec3(d->xpos + 3 * body);
  res.details["object_position_m"] = {body_pos.x(), body_pos.y(), body_pos.z()};
  res.sim_time = d->time;
  return res;
}

}  // namespace

harness::Experiment surface_exploration_experiment() {
  harness::Experiment e;
  e.name = "surface_exploration";
  e.description = "The probe's element explores an upside-down bowl by the appendix's cycle: approach along the "
                  "sensor normal, PI control of force and alignment, store point and normal, lift, step tangentially.";
  e.source = "[D] section III-B and appendix, Figs. 6-7";
  e.robots = {"tactile_probe"};
  harness::set_params<SurfaceExplorationParams>(e);
  e.metrics = {
      {"point_error_mm", "mm", "median distance of the stored surface points from the object's true surface ([D] §III-B, Fig. 7)"},
      {"normal_error_deg", "deg", "median angle between a stored normal and the true surface's normal there"},
      {"point_error_p90_mm", "mm", "90th percentile of the point errors"},
      {"normal_error_p90_deg", "deg", "90th percentile of the normal errors"},
      {"points", "", "surface points stored: phase 2's force and alignment loops settled"},
      {"failed_alignments", "", "phase 2 runs that did not settle within `max_align_s`"},
      {"failed_approaches", "", "phase 1 runs that met no surface within `approach_max_mm`, each ending its line"},
      {"align_s", "s", "mean simulated time phase 2 took per stored point"},
      {"true_force_n", "N", "median true normal contact force at the stored points (the loop holds f_d on the sensor's reading)"},
  };
  e.run_trial = harness::with_params<SurfaceExplorationParams>(run_surface_exploration);
  return e;
}

}  // namespace oac::experiments
