#include "learning/clearing_world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "learning/top_view.hpp"
#include "sim/model_builder.hpp"
#include "sim/model_parts.hpp"

namespace oac::learning {

namespace {

constexpr const char* kCamera = "corridor_camera";
constexpr float kFloorGrey = 0.62f;
constexpr double kPusherLift = 0.004;  // m: the disc floats above the floor (no floor friction on the robot)
constexpr double kSettle = 0.25;       // s of rest after each motion
constexpr double kHeldLag = 0.01;      // m: a walking drive this far behind its reference is held by something
// The pusher's drives: stiff PD servos, critically damped for the disc,
// whose force saturates (so a push against more than the limit stalls). The
// disc is light, so that touching a box does not kick it away: the pushes
// are quasi-static, as a position-controlled robot's are.
constexpr double kPusherMass = 0.2;  // kg
constexpr double kServoKp = 1000.0;
const double kServoKv = 2.0 * std::sqrt(kServoKp * kPusherMass);

// The corridor: the floor, the camera rig over the corridor's middle, the
// pusher disc on two slide joints and `box_count` free boxes parked off the
// corridor (reset puts them on their cells).
sim::SpecPtr build_clearing_spec(const ClearingWorldSpec& s, int box_count, double cam_x, double cam_y) {
  // The numbers as the MJCF text gave them (nine significant digits), so the
  // model stays the one measured (poking_world.cpp says why that matters).
  const auto text = sim::rounded_as_mjcf_text;
  sim::SpecPtr spec = sim::new_spec("clearing");
  spec->compiler.degree = 0;
  spec->option.timestep = text(s.timestep);
  sim::set3(spec->option.gravity, {0, 0, -9.81});
  spec->option.cone = mjCONE_ELLIPTIC;
  spec->option.noslip_iterations = 10;
  sim::set_top_view_visual(spec.get(), s.image_size);
  sim::set_rgb(spec->visual.headlight.ambient, {0.35f, 0.35f, 0.35f});
  sim::set_rgb(spec->visual.headlight.diffuse, {0.3f, 0.3f, 0.3f});
  sim::set_rgb(spec->visual.headlight.specular, {0, 0, 0});

  mjsBody* world = sim::world_body(spec.get());
  const float no_specular[3] = {0, 0, 0};
  sim::add_top_light(world, 0.3f, no_specular);
  mjsGeom* floor = sim::add_geom(world, "floor", mjGEOM_PLANE, {3, 3, 0.1});
  sim::set_rgba(floor->rgba, {kFloorGrey, kFloorGrey, kFloorGrey, 1});
  sim::set_friction(floor, text(s.box_friction));

  mjsBody* rig = sim::add_body(world, "rig", {text(cam_x), text(cam_y), text(s.camera_height)});
  mjsCamera* camera = mjs_addCamera(rig, nullptr);
  sim::set_name(camera->element, kCamera);
  camera->fovy = text(s.camera_fovy_deg);

  mjsBody* pusher = sim::add_body(world, "pusher", {0, 0, text(kPusherLift)});
  sim::add_slide_joint(pusher, "pusher_x", {1, 0, 0});
  sim::add_slide_joint(pusher, "pusher_y", {0, 1, 0});
  mjsGeom* disc = sim::add_geom(pusher, "pusher", mjGEOM_CYLINDER, {text(s.pusher_radius), 0.025, 0});
  sim::set3(disc->pos, {0, 0, 0.025});
  sim::set_rgba(disc->rgba, {0.1f, 0.3f, 0.85f, 1});
  sim::set_friction(disc, 0.2);
  disc->mass = text(kPusherMass);

  for (int k = 0; k < box_count; ++k) {
    const std::string name = "box" + std::to_string(k);
    mjsBody* box = sim::add_body(world, name, {text(-1.0 - 0.2 * k), 1.5, text(s.box_height / 2)});
    sim::add_free_joint(box, name);
    mjsGeom* geom = sim::add_geom(box, name, mjGEOM_BOX, {text(s.box_size / 2), text(s.box_size / 2), text(s.box_height / 2)});
    sim::set_rgba(geom->rgba, {0.45f, 0.22f, 0.08f, 1});
    geom->mass = text(s.box_mass);
    sim::set_friction(geom, text(s.box_friction));
    geom->solref[0] = 0.004, geom->solref[1] = 1;
    sim::set3(geom->solimp, {0.99, 0.995, 0.001});
  }
  return spec;
}

}  // namespace

const char* action_name(PushAction a) {
  switch (a) {
    case PushAction::go: return "Go";
    case PushAction::push_from_right: return "PFR";
    case PushAction::push_left: return "PL";
  }
  return "?";
}

ClearingWorld::ClearingWorld(ClearingWorldSpec spec) : spec_(std::move(spec)) {
  if (spec_.rows < 3) throw std::invalid_argument("clearing world: at least 3 rows");
  camera_x_ = 0.5 * (spec_.rows - 1) * spec_.cell_length;
  camera_y_ = 0.0;
  model_ = sim::compile_spec(build_clearing_spec(spec_, 2 * spec_.rows, camera_x_, camera_y_).get(), "the clearing world");
  data_ = sim::make_data(model_.get());
  const mjModel* m = model_.get();
  pusher_qpos_x_ = m->jnt_qposadr[sim::require_id(m, mjOBJ_JOINT, "pusher_x")];
  pusher_qpos_y_ = m->jnt_qposadr[sim::require_id(m, mjOBJ_JOINT, "pusher_y")];
  pusher_dof_x_ = m->jnt_dofadr[sim::require_id(m, mjOBJ_JOINT, "pusher_x")];
  pusher_dof_y_ = m->jnt_dofadr[sim::require_id(m, mjOBJ_JOINT, "pusher_y")];
  force_limit_ = spec_.pusher_force;
  for (int k = 0; k < 2 * spec_.rows; ++k)
    box_qpos_.push_back(m->jnt_qposadr[sim::require_id(m, mjOBJ_JOINT, "box" + std::to_string(k))]);
  renderer_ = std::make_unique<TopViewRenderer>(m, kCamera, spec_.image_size, spec_.image_size);
  reset(LaneGrid(spec_.rows, {false, false}));
}

ClearingWorld::~ClearingWorld() = default;

void ClearingWorld::reset(const LaneGrid& boxes) {
  const mjModel* m = model_.get();
  mj_resetData(m, data_.get());
  std::size_t k = 0;
  for (std::size_t row = 0; row < boxes.size(); ++row)
    for (int lane = 0; lane < 2; ++lane) {
      if (!boxes[row][lane]) continue;
      if (k >= box_qpos_.size()) throw std::invalid_argument("clearing world: more boxes than the model has");
      double* q = data_->qpos + box_qpos_[k++];
      q[0] = static_cast<double>(row) * spec_.cell_length;
      q[1] = lane * spec_.lane_width;
    }
  // The others stay parked off the corridor (their bodies' default poses).
  reference_x_ = reference_y_ = 0;
  mj_forward(m, data_.get());
  settle(0.3);
}

LaneGrid ClearingWorld::random_arrangement(const ClearingWorldSpec& spec, double p_path, double p_left, Rng& rng) {
  LaneGrid g(spec.rows, {false, false});
  for (int row = 1; row < spec.rows - 1; ++row) {
    g[row][0] = rng.uniform() < p_path;
    // At most one box beside the path, and none right after a path box:
    // "PL" pushes it along its lane from the cell behind it, where a second
    // box, or the one "PFR" pushed there, would stop it (both draws are made
    // either way).
    const bool beside = rng.uniform() < p_left;
    bool first = true;
    for (int before = 1; before < row; ++before) first = first && !g[before][1];
    g[row][1] = g[row][0] && beside && first && !g[row - 1][0];
  }
  return g;
}

int ClearingWorld::robot_row() const {
  return static_cast<int>(std::lround(data_->qpos[pusher_qpos_x_] / spec_.cell_length));
}

cv::Rect2d ClearingWorld::cell_pixels(int row, int lane) const {
  // The camera looks straight down: image right is +x, image up is +y.
  const double f = 0.5 * spec_.image_size / std::tan(0.5 * spec_.camera_fovy_deg * M_PI / 180.0);
  const double depth = spec_.camera_height - spec_.box_height;
  const double cx = row * spec_.cell_length, cy = lane * spec_.lane_width;
  // The central part of the cell: a box standing on it covers all of it.
  const double hx = 0.45 * spec_.box_size, hy = 0.45 * spec_.box_size;
  const double col0 = 0.5 * spec_.image_size + f * (cx - hx - camera_x_) / depth;
  const double col1 = 0.5 * spec_.image_size + f * (cx + hx - camera_x_) / depth;
  const double row0 = 0.5 * spec_.image_size - f * (cy + hy - camera_y_) / depth;
  const double row1 = 0.5 * spec_.image_size - f * (cy - hy - camera_y_) / depth;
  return {col0, row0, col1 - col0, row1 - row0};
}

std::vector<std::array<CellView, 2>> ClearingWorld::perceive() {
  mj_forward(model_.get(), data_.get());
  renderer_->render(data_.get(), last_view_, last_depth_);
  const cv::Rect bounds(0, 0, last_view_.cols, last_view_.rows);
  std::vector<std::array<CellView, 2>> cells(spec_.rows);
  for (int row = 0; row < spec_.rows; ++row)
    for (int lane = 0; lane < 2; ++lane) {
      const cv::Rect2d r = cell_pixels(row, lane);
      const cv::Rect px = cv::Rect(cv::Point(static_cast<int>(std::ceil(r.x)), static_cast<int>(std::ceil(r.y))),
                                   cv::Point(static_cast<int>(std::floor(r.x + r.width)),
                                             static_cast<int>(std::floor(r.y + r.height)))) &
                          bounds;
      CellView& c = cells[row][lane];
      int box = 0, robot = 0;
      for (int v = px.y; v < px.y + px.height; ++v)
        for (int u = px.x; u < px.x + px.width; ++u) {
          const cv::Vec3b bgr = last_view_.at<cv::Vec3b>(v, u);
          // Colour, not brightness: the floor is grey, the boxes brown, the robot blue.
          if (bgr[2] > bgr[0] + 40) ++box;
          else if (bgr[0] > bgr[2] + 60) ++robot;
        }
      const double area = std::max(1, px.area());
      c.box = box / area;
      c.robot = robot / area;
      c.occupied = c.box > spec_.occupied_fraction;
    }
  return cells;
}

void ClearingWorld::step() {
  const double* q = data_->qpos;
  const double* v = data_->qvel;
  const double fx = kServoKp * (reference_x_ - q[pusher_qpos_x_]) - kServoKv * v[pusher_dof_x_];
  const double fy = kServoKp * (reference_y_ - q[pusher_qpos_y_]) - kServoKv * v[pusher_dof_y_];
  data_->qfrc_applied[pusher_dof_x_] = std::clamp(fx, -force_limit_, force_limit_);
  data_->qfrc_applied[pusher_dof_y_] = std::clamp(fy, -force_limit_, force_limit_);
  mj_step(model_.get(), data_.get());
  simulated_ += spec_.timestep;
}

void ClearingWorld::settle(double seconds) {
  const int n = static_cast<int>(std::lround(seconds / spec_.timestep));
  for (int i = 0; i < n; ++i) step();
}

bool ClearingWorld::move_to(double x, double y, bool stop_when_held) {
  // The reference runs at `speed` from where it is; the servo follows it as
  // far as its force allows.
  const double x0 = reference_x_, y0 = reference_y_;
  const double length = std::hypot(x - x0, y - y0);
  const int n = std::max(1, static_cast<int>(std::ceil(length / spec_.speed / spec_.timestep)));
  for (int i = 1; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    reference_x_ = x0 + t * (x - x0);
    reference_y_ = y0 + t * (y - y0);
    step();
    const double lag = std::hypot(reference_x_ - data_->qpos[pusher_qpos_x_], reference_y_ - data_->qpos[pusher_qpos_y_]);
    if (stop_when_held && lag > kHeldLag) {
      // The drive feels it is held: stop where the disc is.
      reference_x_ = data_->qpos[pusher_qpos_x_];
      reference_y_ = data_->qpos[pusher_qpos_y_];
      settle(kSettle);
      return false;
    }
  }
  // Then until the disc has come to rest (its force-limited drive lags the
  // reference), at most a second.
  const int most = static_cast<int>(std::lround(1.0 / spec_.timestep));
  for (int i = 0; i < most; ++i) {
    step();
    const bool there = std::hypot(reference_x_ - data_->qpos[pusher_qpos_x_], reference_y_ - data_->qpos[pusher_qpos_y_]) < 0.002;
    const bool still = std::hypot(data_->qvel[pusher_dof_x_], data_->qvel[pusher_dof_y_]) < 0.002;
    if (still && (there || i > most / 4)) break;
  }
  settle(kSettle);
  return true;
}

void ClearingWorld::set_drive_force(double force) { force_limit_ = force; }

double ClearingWorld::pusher_x() const { return data_->qpos[pusher_qpos_x_]; }

double ClearingWorld::perform(PushAction a) {
  const double t0 = simulated_;
  const int row = robot_row();
  const double c = spec_.cell_length, w = spec_.lane_width;
  const double x = row * c;
  // Pusher centre to box centre at contact (plus 1 cm of air before a push).
  const double reach = 0.5 * spec_.box_size + spec_.pusher_radius;
  switch (a) {
    case PushAction::go:
      // Walking, not pushing: stopped by a box, the robot steps back to where
      // it started (it feels its own position through its drives).
      set_drive_force(spec_.walk_force);
      if (!move_to(x + c, 0.0, true)) move_to(x, 0.0);
      set_drive_force(spec_.pusher_force);
      break;
    case PushAction::push_from_right:
      // Round the box ahead on its right and push it one lane to the left.
      // The push is force-guarded: held by more than one box's resistance,
      // the robot stops and goes back the way it came.
      move_to(x, -w);
      move_to(x + c, -w);
      if (move_to(x + c, w - reach, true)) {
        move_to(x + c, 0.0);
      } else {
        move_to(x + c, -w);
        move_to(x, -w);
      }
      move_to(x, 0.0);
      break;
    case PushAction::push_left:
      // Push the box ahead-left two cells along the corridor, out of the way
      // of a push from the right.
      move_to(x, w);
      move_to(x + 2 * c + c - reach, w, true);
      move_to(x, w);
      move_to(x, 0.0);
      break;
  }
  return simulated_ - t0;
}

LaneGrid ClearingWorld::true_occupancy() const {
  LaneGrid g(spec_.rows, {false, false});
  for (int q : box_qpos_) {
    const int row = static_cast<int>(std::lround(data_->qpos[q] / spec_.cell_length));
    const int lane = static_cast<int>(std::lround(data_->qpos[q + 1] / spec_.lane_width));
    if (row >= 0 && row < spec_.rows && (lane == 0 || lane == 1)) g[row][lane] = true;
  }
  return g;
}

}  // namespace oac::learning
