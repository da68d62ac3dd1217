#include "learning/poking_world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "learning/top_view.hpp"
#include "sim/model_parts.hpp"

namespace oac::learning {

namespace {

constexpr double kSupportRadius = 0.003;    // m: the support spheres, touching the table at z = 0
constexpr double kPrismBottom = 0.004;      // m: the prism floats just above the table on its supports
constexpr double kMarkerRadius = 0.008;     // m
constexpr double kMarkerThickness = 0.0005;
const char* kRig = "topview";

}  // namespace

double wrap_angle(double a) { return std::remainder(a, 2 * M_PI); }

Outcome relative_motion(const Pose2& before, const Pose2& after) {
  const Vec2 d = rotate(Vec2(after.x - before.x, after.y - before.y), -before.theta);
  return {d.x(), d.y(), wrap_angle(after.theta - before.theta)};
}

Pose2 compose(const Pose2& pose, const Outcome& motion) {
  const Vec2 d = rotate(Vec2(motion.dx, motion.dy), pose.theta);
  return {pose.x + d.x(), pose.y + d.y(), wrap_angle(pose.theta + motion.dtheta)};
}

std::vector<Vec2> support_points(const PokingWorldSpec& spec, const Shape& shape) {
  constexpr double spacing = 0.02, inset = 0.006;
  std::vector<Vec2> grid;
  double lo_x = 1e9, lo_y = 1e9, hi_x = -1e9, hi_y = -1e9;
  for (const auto& p : shape.outline) {
    lo_x = std::min(lo_x, p.x()); hi_x = std::max(hi_x, p.x());
    lo_y = std::min(lo_y, p.y()); hi_y = std::max(hi_y, p.y());
  }
  // A grid centred on the bounding box, so symmetric shapes get symmetric supports.
  const int nx = static_cast<int>(std::floor((hi_x - lo_x) / spacing)), ny = static_cast<int>(std::floor((hi_y - lo_y) / spacing));
  const double x0 = 0.5 * (lo_x + hi_x) - 0.5 * nx * spacing, y0 = 0.5 * (lo_y + hi_y) - 0.5 * ny * spacing;
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j) {
      const Vec2 p(x0 + i * spacing, y0 + j * spacing);
      if (inside(shape.outline, p) && boundary_distance(shape.outline, p) >= inset) grid.push_back(p);
    }
  if (spec.support == "grid") return grid;
  if (spec.support != "tripod") throw std::invalid_argument("support must be 'grid' or 'tripod', not '" + spec.support + "'");
  // Three supports spanning the largest triangle: a statically determinate,
  // uneven pressure distribution.
  std::array<std::size_t, 3> best{0, 1, 2};
  double best_area = -1;
  for (std::size_t a = 0; a < grid.size(); ++a)
    for (std::size_t b = a + 1; b < grid.size(); ++b)
      for (std::size_t c = b + 1; c < grid.size(); ++c) {
        const Vec2 u = grid[b] - grid[a], v = grid[c] - grid[a];
        const double ar = std::abs(u.x() * v.y() - u.y() * v.x());
        // The centre of mass must stay inside, 5 mm from every side, or it tips.
        std::vector<Vec2> tri{grid[a], grid[b], grid[c]};
        if (learning::area(tri) < 0) std::swap(tri[1], tri[2]);
        if (!learning::inside(tri, spec.com_offset) || boundary_distance(tri, spec.com_offset) < 0.005) continue;
        if (ar > best_area + 1e-12) { best_area = ar; best = {a, b, c}; }
      }
  if (best_area < 0) throw std::invalid_argument("support tripod: no three supports around the centre of mass");
  return {grid[best[0]], grid[best[1]], grid[best[2]]};
}

const char* poking_camera_name() { return "topview_camera"; }

namespace {

// Every number of these models goes in as the MJCF text of the model gave it
// before (nine significant digits): the poking dynamics are chaotic enough
// that a 1e-9 change of the prism's inertia changes a path's final error by
// millimetres, and the results were measured on those models.
double text(double v) { return sim::rounded_as_mjcf_text(v); }

}  // namespace

void add_poking_object_meshes(mjSpec* model, const PokingWorldSpec& spec, const Shape& shape) {
  // Each convex piece a prism: its outline at the bottom, then at the top.
  for (std::size_t k = 0; k < shape.pieces.size(); ++k) {
    std::vector<double> xyz;
    for (const double z : {kPrismBottom, spec.height})
      for (const auto& p : shape.pieces[k]) xyz.insert(xyz.end(), {text(p.x()), text(p.y()), text(z)});
    sim::add_vertex_mesh(model, "piece" + std::to_string(k), xyz);
  }
}

mjsBody* add_poking_camera(mjsBody* world, const PokingWorldSpec& spec, const Eigen::Vector3d& origin, double yaw) {
  mjsBody* rig = sim::add_body(world, kRig, {text(origin.x()), text(origin.y()), text(origin.z() + spec.camera_height)});
  sim::set4(rig->quat, {text(std::cos(yaw / 2)), 0, 0, text(std::sin(yaw / 2))});
  mjsCamera* camera = mjs_addCamera(rig, nullptr);
  sim::set_name(camera->element, poking_camera_name());
  camera->fovy = text(spec.camera_fovy_deg);
  return rig;
}

mjsBody* add_poking_object(mjsBody* world, const PokingWorldSpec& spec, const Shape& shape, const Eigen::Vector3d& origin) {
  const double a = area(shape.outline);
  const double izz = spec.mass * polar_moment(shape.outline) / a;
  const double ixy = 0.5 * izz + spec.mass * spec.height * spec.height / 12.0;
  const auto supports = support_points(spec, shape);
  mjsBody* object = sim::add_body(world, "object", {text(origin.x()), text(origin.y()), text(origin.z())});
  sim::add_free_joint(object, "object");
  // The inertia is the prism's (with the centre of mass where the spec puts
  // it), not the geoms': they are all massless.
  object->explicitinertial = 1;
  object->mass = text(spec.mass);
  sim::set3(object->ipos, {text(spec.com_offset.x()), text(spec.com_offset.y()), text(0.5 * spec.height)});
  sim::set3(object->inertia, {text(ixy), text(ixy), text(izz)});
  for (std::size_t k = 0; k < shape.pieces.size(); ++k) {
    const std::string piece = "piece" + std::to_string(k);
    mjsGeom* geom = sim::add_geom(object, piece, mjGEOM_MESH, {0, 0, 0});
    sim::set_string(geom->meshname, piece);
    sim::set_rgba(geom->rgba, {0.8f, 0.12f, 0.1f, 1});
    geom->contype = 2, geom->conaffinity = 2;
    sim::set_friction(geom, text(spec.finger_friction));
    geom->mass = 0;
  }
  mjsGeom* marker = sim::add_geom(object, "marker", mjGEOM_CYLINDER, {text(kMarkerRadius), text(kMarkerThickness / 2), 0});
  sim::set3(marker->pos, {text(shape.marker.x()), text(shape.marker.y()), text(spec.height + kMarkerThickness / 2)});
  sim::set_rgba(marker->rgba, {0.1f, 0.15f, 0.85f, 1});
  marker->contype = 0, marker->conaffinity = 0;
  marker->mass = 0;
  for (std::size_t k = 0; k < supports.size(); ++k) {
    mjsGeom* support = sim::add_geom(object, "support" + std::to_string(k), mjGEOM_SPHERE, {text(kSupportRadius), 0, 0});
    sim::set3(support->pos, {text(supports[k].x()), text(supports[k].y()), text(kSupportRadius)});
    support->contype = 1, support->conaffinity = 1;
    sim::set_friction(support, text(spec.friction));
    sim::set_rgba(support->rgba, {0.3f, 0.3f, 0.3f, 1});
    support->mass = 0;
  }
  return object;
}

void set_poking_view(mjSpec* model, const PokingWorldSpec& spec) {
  model->stat.extent = 2;
  sim::set3(model->stat.center, {0, 0, 0});
  sim::set_top_view_visual(model, spec.image_size);
  sim::set_rgb(model->visual.headlight.ambient, {0.4f, 0.4f, 0.4f});
  sim::set_rgb(model->visual.headlight.diffuse, {0.5f, 0.5f, 0.5f});
}

sim::SpecPtr build_poking_spec(const PokingWorldSpec& spec, const Shape& shape) {
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  sim::SpecPtr model = sim::new_spec("poking");
  model->compiler.degree = 0;
  model->option.timestep = text(spec.timestep);
  sim::set3(model->option.gravity, {0, 0, -9.81});
  model->option.cone = mjCONE_PYRAMIDAL;
  set_poking_view(model.get(), spec);
  add_poking_object_meshes(model.get(), spec, shape);

  mjsBody* world = sim::world_body(model.get());
  sim::add_top_light(world, 0.4f);
  // contype/conaffinity: table 1, supports 1, prism and finger 2: the prism
  // touches only the finger, the supports only the table.
  mjsGeom* table = sim::add_geom(world, "table", mjGEOM_PLANE, {2, 2, 0.1});
  sim::set_rgba(table->rgba, {0.55f, 0.55f, 0.55f, 1});
  table->contype = 1, table->conaffinity = 1;
  sim::set_friction(table, text(spec.friction));
  add_poking_camera(world, spec, origin);
  add_poking_object(world, spec, shape, origin);

  mjsBody* finger = sim::add_body(world, "finger");
  sim::add_slide_joint(finger, "finger_x", {1, 0, 0});
  sim::add_slide_joint(finger, "finger_y", {0, 1, 0});
  // The finger's top stays below the object's top face, so it never hides the outline from the camera.
  mjsGeom* tip = sim::add_geom(finger, "finger", mjGEOM_CYLINDER, {text(spec.finger_radius), text(0.35 * spec.height), 0});
  sim::set3(tip->pos, {0, 0, text(0.4 * spec.height + 0.002)});
  sim::set_rgba(tip->rgba, {0.1f, 0.7f, 0.2f, 1});
  tip->contype = 2, tip->conaffinity = 2;
  sim::set_friction(tip, text(spec.finger_friction));
  tip->mass = 1;
  return model;
}

PokingWorld::PokingWorld(PokingWorldSpec spec, Measurement measurement)
    : spec_(std::move(spec)), shape_(make_shape(spec_.shape)), measurement_(measurement) {
  perimeter_ = learning::perimeter(shape_.outline);
  model_ = sim::compile_spec(build_poking_spec(spec_, shape_).get(), "the poking world");
  data_ = sim::make_data(model_.get());
  const mjModel* m = model_.get();
  const int obj_joint = sim::require_id(m, mjOBJ_JOINT, "object");
  object_qpos_ = m->jnt_qposadr[obj_joint];
  object_dof_ = m->jnt_dofadr[obj_joint];
  const int fx = sim::require_id(m, mjOBJ_JOINT, "finger_x");
  finger_qpos_ = m->jnt_qposadr[fx];
  finger_dof_ = m->jnt_dofadr[fx];
  object_body_ = sim::require_id(m, mjOBJ_BODY, "object");
  finger_geom_ = sim::require_id(m, mjOBJ_GEOM, "finger");
  object_geom_first_ = sim::require_id(m, mjOBJ_GEOM, "piece0");
  object_geom_count_ = static_cast<int>(shape_.pieces.size());
  for (std::size_t k = 0; k < support_points(spec_, shape_).size(); ++k)
    support_geoms_.push_back(sim::require_id(m, mjOBJ_GEOM, "support" + std::to_string(k)));
  reset({});
}

PokingWorld::~PokingWorld() = default;

void PokingWorld::set_finger(const Vec2& p, const Vec2& v) {
  data_->qpos[finger_qpos_] = p.x();
  data_->qpos[finger_qpos_ + 1] = p.y();
  data_->qvel[finger_dof_] = v.x();
  data_->qvel[finger_dof_ + 1] = v.y();
}

void PokingWorld::reset(const Pose2& pose) {
  const mjModel* m = model_.get();
  mj_resetData(m, data_.get());
  double* q = data_->qpos + object_qpos_;
  // The supports sink a little into the soft contact; start them just touching.
  q[0] = pose.x; q[1] = pose.y; q[2] = 0.0;
  q[3] = std::cos(pose.theta / 2); q[4] = 0; q[5] = 0; q[6] = std::sin(pose.theta / 2);
  set_finger(Vec2(pose.x, pose.y) + Vec2(0.5, 0.5), Vec2(0, 0));
  mj_forward(m, data_.get());
  // Let the object settle on its supports so every poke starts from rest.
  const Vec2 park(data_->qpos[finger_qpos_], data_->qpos[finger_qpos_ + 1]);
  for (int i = 0; i < static_cast<int>(0.05 / m->opt.timestep); ++i) {
    set_finger(park, Vec2(0, 0));
    sim::step(m, data_.get());
    simulated_ += m->opt.timestep;
  }
  // Settling must not move the object in the plane (it starts at `pose`).
  q[0] = pose.x; q[1] = pose.y;
  q[3] = std::cos(pose.theta / 2); q[4] = 0; q[5] = 0; q[6] = std::sin(pose.theta / 2);
  mju_zero(data_->qvel, m->nv);
  mj_forward(m, data_.get());
}

Pose2 PokingWorld::true_pose() const {
  const double* q = data_->qpos + object_qpos_;
  // Yaw of the free joint's quaternion (w, x, y, z); tilt is negligible on a table.
  const double yaw = std::atan2(2 * (q[3] * q[6] + q[4] * q[5]), 1 - 2 * (q[5] * q[5] + q[6] * q[6]));
  return {q[0], q[1], yaw};
}

cv::Mat PokingWorld::top_view() {
  if (!renderer_) renderer_ = std::make_unique<TopViewRenderer>(model_.get(), poking_camera_name(), spec_.image_size, spec_.image_size);
  mj_forward(model_.get(), data_.get());
  renderer_->render(data_.get(), last_view_, last_depth_);
  return last_view_;
}

Pose2 pose_from_top_view(const cv::Mat& bgr, const cv::Mat& depth, const PokingWorldSpec& spec, const Shape& shape) {
  const int n = spec.image_size;
  // Camera calibration (known, not ground truth of the object): pinhole looking
  // straight down from camera_height, image x = world x, image up = world y.
  const double f = 0.5 * n / std::tan(0.5 * spec.camera_fovy_deg * M_PI / 180.0);
  const double c = 0.5 * (n - 1);
  const double table_depth = spec.camera_height;
  const double highest = table_depth - spec.max_object_height;  // nearer than this is not the object
  // The top face: the nearest surface well above the table. The 30th nearest
  // pixel rather than the nearest: the depth buffer has the odd stray pixel at
  // silhouettes, and the marker alone has more than 30 pixels.
  // Pixels that see the table (their ray meets the table plane inside it).
  cv::Mat on_table(n, n, CV_8UC1, cv::Scalar(0));
  for (int r = 0; r < n; ++r)
    for (int k = 0; k < n; ++k) {
      const Vec2 p((k - c) * table_depth / f, -(r - c) * table_depth / f);
      if (p.x() >= spec.table_min.x() && p.x() <= spec.table_max.x() && p.y() >= spec.table_min.y() && p.y() <= spec.table_max.y())
        on_table.at<unsigned char>(r, k) = 1;
    }
  std::vector<float> near_pixels;
  for (int r = 0; r < n; ++r) {
    const float* d = depth.ptr<float>(r);
    const unsigned char* t = on_table.ptr<unsigned char>(r);
    for (int k = 0; k < n; ++k)
      if (t[k] && d[k] > highest && d[k] < table_depth - 0.005) near_pixels.push_back(d[k]);
  }
  if (near_pixels.size() < 50) throw std::runtime_error("poking: the object is not in the top view");
  std::nth_element(near_pixels.begin(), near_pixels.begin() + 30, near_pixels.end());
  const double top = near_pixels[30];
  cv::Mat band(n, n, CV_8UC1, cv::Scalar(0));
  for (int r = 0; r < n; ++r) {
    const float* d = depth.ptr<float>(r);
    unsigned char* b = band.ptr<unsigned char>(r);
    const unsigned char* t = on_table.ptr<unsigned char>(r);
    for (int k = 0; k < n; ++k)
      if (t[k] && d[k] > highest && d[k] < top + 0.0015 + kMarkerThickness) b[k] = 255;
  }
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(band, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) throw std::runtime_error("poking: no top face in the image");
  std::size_t biggest = 0;
  for (std::size_t i = 1; i < contours.size(); ++i)
    if (cv::contourArea(contours[i]) > cv::contourArea(contours[biggest])) biggest = i;
  cv::Mat face(n, n, CV_8UC1, cv::Scalar(0));
  cv::drawContours(face, contours, static_cast<int>(biggest), cv::Scalar(255), cv::FILLED);
  // The depth mask is aliased (one depth sample per pixel) and would cost up to
  // half a pixel; MuJoCo's multisampled colour is not, so edge pixels count by
  // their colour saturation relative to the face's (coverage), one pixel
  // around the depth outline.
  cv::Mat inner, region;
  cv::erode(face, inner, cv::Mat(), cv::Point(-1, -1), 2);
  cv::dilate(face, region, cv::Mat());
  auto saturation = [](const cv::Vec3b& p) {
    return static_cast<double>(std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}));
  };
  std::vector<double> face_sat;
  for (int r = 0; r < n; ++r) {
    const cv::Vec3b* p = bgr.ptr<cv::Vec3b>(r);
    const unsigned char* in = inner.ptr<unsigned char>(r);
    for (int k = 0; k < n; ++k)
      if (in[k]) face_sat.push_back(saturation(p[k]));
  }
  if (face_sat.size() < 10) throw std::runtime_error("poking: top face too small in the image");
  std::nth_element(face_sat.begin(), face_sat.begin() + face_sat.size() / 2, face_sat.end());
  const double sat_face = std::max(1.0, face_sat[face_sat.size() / 2]);
  // The marker: blue against the red face; its weight from B - R, scaled by the
  // marker's own contrast (found as the largest B - R inside the face).
  double contrast = 0;
  for (int r = 0; r < n; ++r) {
    const cv::Vec3b* p = bgr.ptr<cv::Vec3b>(r);
    const unsigned char* in = inner.ptr<unsigned char>(r);
    for (int k = 0; k < n; ++k)
      if (in[k]) contrast = std::max(contrast, static_cast<double>(p[k][0]) - p[k][2]);
  }
  if (contrast < 40) throw std::runtime_error("poking: the orientation marker is not visible");
  double su = 0, sv = 0, sn = 0, mu = 0, mv = 0, mn = 0;
  for (int r = 0; r < n; ++r) {
    const cv::Vec3b* p = bgr.ptr<cv::Vec3b>(r);
    const unsigned char* in = region.ptr<unsigned char>(r);
    const unsigned char* core = face.ptr<unsigned char>(r);
    for (int k = 0; k < n; ++k) {
      if (!in[k]) continue;
      const bool edge = !core[k] || !inner.ptr<unsigned char>(r)[k];
      const double w = edge ? std::clamp(saturation(p[k]) / sat_face, 0.0, 1.0) : 1.0;
      su += w * k; sv += w * r; sn += w;
      // Red face: B - R about -contrast_face; marker: +contrast. Map to [0, 1].
      const double b_r = static_cast<double>(p[k][0]) - p[k][2];
      const double wm = std::clamp((b_r + sat_face) / (contrast + sat_face), 0.0, 1.0);
      if (core[k] && b_r > 0) { mu += k; mv += r; mn += 1; }
      (void)wm;
    }
  }
  if (mn < 3) throw std::runtime_error("poking: the orientation marker is not visible");
  // Refine the marker with coverage weights in a disc around its binary centroid
  // (face pixels far from it would bias the weighted mean).
  const double depth_top = top + 0.5 * kMarkerThickness;  // the face (marker pixels are 0.5 mm nearer)
  const double marker_px = kMarkerRadius * f / depth_top + 2.0;
  const double bu = mu / mn, bv = mv / mn;
  mu = mv = mn = 0;
  for (int r = std::max(0, static_cast<int>(bv - marker_px)); r <= std::min(n - 1, static_cast<int>(bv + marker_px) + 1); ++r) {
    const cv::Vec3b* p = bgr.ptr<cv::Vec3b>(r);
    for (int k = std::max(0, static_cast<int>(bu - marker_px)); k <= std::min(n - 1, static_cast<int>(bu + marker_px) + 1); ++k) {
      if ((k - bu) * (k - bu) + (r - bv) * (r - bv) > marker_px * marker_px) continue;
      const double b_r = static_cast<double>(p[k][0]) - p[k][2];
      const double wm = std::clamp((b_r + sat_face) / (contrast + sat_face), 0.0, 1.0);
      mu += wm * k; mv += wm * r; mn += wm;
    }
  }
  const Vec2 centre((su / sn - c) * depth_top / f, -(sv / sn - c) * depth_top / f);
  const Vec2 marker((mu / mn - c) * depth_top / f, -(mv / mn - c) * depth_top / f);
  const Vec2 dir = marker - centre;
  const double theta = std::atan2(dir.y(), dir.x()) - std::atan2(shape.marker.y(), shape.marker.x());
  return {centre.x(), centre.y(), wrap_angle(theta)};
}

Pose2 PokingWorld::measure_from_image() {
  top_view();
  return pose_from_top_view(last_view_, last_depth_, spec_, shape_);
}

Pose2 PokingWorld::measure() { return measurement_ == Measurement::Image ? measure_from_image() : true_pose(); }

bool poke_feasible(const PokingWorldSpec& spec, const Shape& shape, const Poke& poke) {
  const BoundaryPoint bp = boundary_point(shape.outline, poke.s);
  const Vec2 d = rotate(bp.inward_normal, poke.angle);
  const double r = spec.finger_radius;
  // The finger centre runs along d to where the disc touches the outline at
  // the contact point (tangent there); every point before that must clear the
  // outline (neighbouring edges, the L's other arm).
  const Vec2 touch = bp.point - bp.inward_normal * r;
  const Vec2 start = touch - d * spec.approach;
  for (int i = 0; i <= 10; ++i) {
    const Vec2 p = start + (touch - start) * (0.09 * i);
    if (inside(shape.outline, p) || boundary_distance(shape.outline, p) < 0.98 * r) return false;
  }
  return true;
}

bool PokingWorld::feasible(const Poke& poke) const { return poke_feasible(spec_, shape_, poke); }

PokeLine poke_line(const PokingWorldSpec& spec, const Shape& shape, const Poke& poke, const Pose2& believed) {
  const BoundaryPoint bp = boundary_point(shape.outline, poke.s);
  const Vec2 d = rotate(rotate(bp.inward_normal, poke.angle), believed.theta);
  // The disc touches the outline at the contact point, then pushes along d:
  // its centre runs on the line through (contact - normal · r).
  const Vec2 touch = Vec2(believed.x, believed.y) + rotate(bp.point - bp.inward_normal * spec.finger_radius, believed.theta);
  return {touch - d * spec.approach, d};
}

bool lands_on_object(const PokingWorldSpec& spec, const Shape& shape, const Pose2& object, const Vec2& start) {
  const Vec2 local = rotate(start - Vec2(object.x, object.y), -object.theta);
  return inside(shape.outline, local) || boundary_distance(shape.outline, local) < spec.finger_radius;
}

void PokingWorld::step_finger(const Vec2& from, const Vec2& velocity, double duration, PokeRecord* rec, int record_every) {
  const mjModel* m = model_.get();
  const int steps = static_cast<int>(std::lround(duration / m->opt.timestep));
  for (int i = 0; i < steps; ++i) {
    set_finger(from + velocity * (i * m->opt.timestep), velocity);
    sim::step(m, data_.get());
    simulated_ += m->opt.timestep;
    if (rec && !rec->touched)
      for (int c = 0; c < data_->ncon; ++c) {
        const mjContact& con = data_->contact[c];
        if (con.exclude) continue;  // in a gap: found, but pushes nothing
        if (con.geom[0] == finger_geom_ || con.geom[1] == finger_geom_) rec->touched = true;
      }
    if (rec && record_every > 0 && i % record_every == 0) {
      rec->finger_path.emplace_back(data_->qpos[finger_qpos_], data_->qpos[finger_qpos_ + 1]);
      const Pose2 p = true_pose();
      rec->object_path.emplace_back(p.x, p.y);
    }
  }
  set_finger(from + velocity * (steps * m->opt.timestep), velocity);
}

PokeRecord PokingWorld::poke(const Poke& poke, const Pose2& believed, bool record_paths, int record_every, bool measure_end) {
  PokeRecord rec;
  rec.poke = poke;
  rec.start_true = true_pose();
  rec.start_measured = believed;
  const PokeLine line = poke_line(spec_, shape_, poke, believed);
  const Vec2 start = line.start, d = line.direction;
  const double v = spec_.push_speed;
  // Physics of the approach, not the strategy: the finger comes down at
  // `start`; on the object it would land on its top face.
  if (lands_on_object(spec_, shape_, rec.start_true, start)) {
    rec.blocked = true;
    rec.end_true = rec.start_true;
    rec.end_measured = measure_end && measurement_ == Measurement::Image ? measure_from_image() : rec.end_true;
    rec.measured = relative_motion(rec.start_measured, rec.end_measured);
    return rec;
  }
  set_finger(start, Vec2(0, 0));
  mj_forward(model_.get(), data_.get());
  const int every = record_paths ? record_every : 0;
  step_finger(start, d * v, (spec_.approach + spec_.push_length) / v, &rec, every);
  const Vec2 end = start + d * (spec_.approach + spec_.push_length);
  step_finger(end, -d * v, spec_.retract / v, &rec, every);
  step_finger(end - d * spec_.retract, Vec2(0, 0), spec_.settle_time, &rec, every);
  // Park the finger so it cannot disturb the next measurement or poke.
  set_finger(end - d * spec_.retract, Vec2(0, 0));
  rec.end_true = true_pose();
  rec.end_measured = measure_end && measurement_ == Measurement::Image ? measure_from_image() : rec.end_true;
  rec.truth = relative_motion(rec.start_true, rec.end_true);
  rec.measured = relative_motion(rec.start_measured, rec.end_measured);
  return rec;
}

PokeRecord PokingWorld::execute(const Poke& poke, const Pose2& believed, bool measure_end) {
  const int every = std::max(1, static_cast<int>(std::lround(0.02 / model_->opt.timestep)));
  return this->poke(poke, believed, true, every, measure_end);
}

std::vector<SupportLoad> PokingWorld::support_loads() {
  const mjModel* m = model_.get();
  const auto points = support_points(spec_, shape_);
  std::vector<SupportLoad> loads;
  for (const auto& p : points) loads.push_back({p, 0.0});
  mj_forward(m, data_.get());
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& con = data_->contact[c];
    if (con.exclude) continue;  // in a gap: no force
    for (std::size_t k = 0; k < support_geoms_.size(); ++k)
      if (con.geom[0] == support_geoms_[k] || con.geom[1] == support_geoms_[k]) {
        mjtNum force[6];
        mj_contactForce(m, data_.get(), c, force);
        loads[k].normal_force += std::abs(force[0]);
      }
  }
  return loads;
}

}  // namespace oac::learning
