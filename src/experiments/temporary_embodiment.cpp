// `temporary_embodiment` ([G] §4.1, Fig. 4; deliverable §4.2, Fig. 7): the
// RX60 learns its body image from the rendered stereo pair while it moves
// (processes D, B, C); an entering spoon is found by novelty (G) and grasped
// by the reflex's EGAs on its primitives (F); moving it around, the spoon's
// primitives join the body image step by step (C); it pushes a newcomer with
// the held spoon rather than grasping it (F, E); bored by moves the body
// image predicts (F, embodiment/boredom.hpp), it puts the spoon down and the
// spoon leaves the body image. Every label comes from the 3D
// primitives and the robot's own joint sensors (embodiment/body_image.hpp);
// what each primitive truly lies on (mj_ray) only scores. docs/embodiment.md.
#include <cmath>
#include <filesystem>
#include <functional>

#include <opencv2/imgcodecs.hpp>

#include "embodiment/body_image.hpp"
#include "embodiment/boredom.hpp"
#include "experiments/exploration.hpp"
#include "experiments/experiments.hpp"
#include "experiments/grasp_attempt.hpp"
#include "experiments/grasp_params.hpp"
#include "experiments/trial_rendering.hpp"
#include "grasp/ega.hpp"
#include "render/stereo_renderer.hpp"
#include "vision/draw.hpp"
#include "vision/perceive.hpp"

namespace oac::experiments {

namespace {

using harness::ParamKind;
using robot::Joints;

constexpr int kNone = -1, kRobot = -2, kFloor = -3;

// Scoring only: what a primitive truly lies on. A ray from the left camera
// towards it (and four rays 3 mm beside it, since edge primitives sit on an
// outline) names the geom whose hit lies closest to the primitive's depth.
int owner_of(const mjModel* m, const mjData* d, const Eigen::Vector3d& camera, const Eigen::Vector3d& p,
             const std::vector<int>& object_body, int robot_root) {
  const Eigen::Vector3d axis = (p - camera).normalized();
  Eigen::Vector3d u = axis.cross(Eigen::Vector3d::UnitZ());
  if (u.norm() < 1e-6) u = Eigen::Vector3d::UnitX();
  u.normalize();
  const Eigen::Vector3d v = axis.cross(u);
  const double depth = (p - camera).norm();
  int best_geom = -1;
  double best = 0.02;
  for (const Eigen::Vector3d& offset : {Eigen::Vector3d::Zero().eval(), (0.003 * u).eval(), (-0.003 * u).eval(),
                                        (0.003 * v).eval(), (-0.003 * v).eval()}) {
    const Eigen::Vector3d dir = (p + offset - camera).normalized();
    int geom = -1;
    const double hit = mj_ray(m, d, camera.data(), dir.data(), nullptr, 1, -1, &geom);
    if (geom < 0 || hit < 0) continue;
    if (std::abs(hit - depth) < best) best = std::abs(hit - depth), best_geom = geom;
  }
  if (best_geom < 0) return kNone;
  const int body = m->geom_bodyid[best_geom];
  for (std::size_t k = 0; k < object_body.size(); ++k)
    for (int b = body; b > 0; b = m->body_parentid[b])
      if (b == object_body[k]) return static_cast<int>(k);
  if (m->body_rootid[body] == robot_root && body != 0) return kRobot;
  return kFloor;
}

struct FrameRecord {
  int frame = 0;
  std::string phase;
  double time = 0;
  int primitives = 0, body = 0;
  int robot = 0, robot_body = 0;      // truth: on the robot near the TCP (gripper and wrist)
  int tool = 0, tool_body = 0;        // truth: on the held tool (while held)
  int world = 0, world_body = 0;      // truth: on anything else
  int drifting = 0, drifting_body = 0;
  int body_points = 0;
  bool evidence = false;
  double tool_height = 0;             // truth: the tool's height above the floor (scoring)
  // What the body image predicted of this motion, and the boredom (holding).
  int moving_near_body = 0, predicted = 0;
  double unpredictability = 0;
  int boredom_b = -1;                 // B after this frame's move (-1: not holding)
  std::string boredom_reason;
  int novel = 0;                      // primitives in the largest new group (process G)
};

nlohmann::json frame_json(const FrameRecord& f) {
  auto frac = [](int part, int whole) { return whole > 0 ? static_cast<double>(part) / whole : 0.0; };
  return {{"frame", f.frame},
          {"phase", f.phase},
          {"time", f.time},
          {"primitives", f.primitives},
          {"body", f.body},
          {"body_points", f.body_points},
          {"evidence", f.evidence},
          {"gripper_body_fraction", frac(f.robot_body, f.robot)},
          {"tool_integrated_fraction", frac(f.tool_body, f.tool)},
          {"false_body_fraction", frac(f.world_body, f.world)},
          {"drifting_body_fraction", frac(f.drifting_body, f.drifting)},
          {"tool_primitives", f.tool},
          {"tool_height_truth", f.tool_height},
          {"moving_near_body", f.moving_near_body},
          {"predicted", f.predicted},
          {"unpredictability", f.unpredictability},
          {"boredom_b", f.boredom_b},
          {"boredom_reason", f.boredom_reason},
          {"novel_primitives", f.novel}};
}

// A group of new primitives (process G): scene indices and centre.
struct NovelGroup {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  std::vector<int> members;  // indices into the frame's scene.primitives
};

class EmbodimentRun {
 public:
  EmbodimentRun(harness::TrialContext& ctx, RobotSession& robot, const embodiment::BodyImageParams& bp,
                double table_plane_margin)
      : ctx_(ctx), robot_(robot), body_(bp), motion_rng_(ctx.seed, "motions"), drift_rng_(ctx.seed, "drift"),
        table_plane_margin_(table_plane_margin) {
    const mjModel* m = ctx.model();
    robot_root_ = m->body_rootid[m->site_bodyid[robot.ids().tcp_site]];
    perception_.mode = vision::PerceptionMode::stereo;
  }

  double novelty_max_height = 0.12;  // m above the floor: where new objects are looked for
  int tool = -1;      // object index of the held tool, while held
  int tool_object = -1;  // the tool's object index (scoring its height)
  int drifting = -1;  // object index of the box that moves on its own
  std::vector<FrameRecord> frames;
  std::vector<std::string> images;

  Eigen::Isometry3d tcp_from_joints() const { return robot::fk_tcp(robot::arm_qpos(ctx_.data, robot_.ids())); }

  // Moves the TCP to a random pose above the table (process D) and perceives.
  bool wander(const std::string& phase, const robot::TrajectoryLimits& limits = {0.5, 4.0}) {
    for (int tries = 0; tries < 20; ++tries) {
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      // Holding, the hand stays level and high: a tilted spoon turns in the
      // fingers and its end finds the floor.
      const double yaw = motion_rng_.uniform(-1.0, 1.0), tilt = tool >= 0 ? 0.0 : motion_rng_.uniform(-0.3, 0.3);
      T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI + tilt, Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
      T.translation() = Eigen::Vector3d(motion_rng_.uniform(0.36, 0.54), motion_rng_.uniform(-0.10, 0.12),
                                        sim::CellLayout::floor_z + motion_rng_.uniform(tool >= 0 ? 0.17 : 0.13, 0.26));
      // Holding a tool, no half-turn of the hand (it would swing the tool round).
      const auto q = robot::choose_closest(tool >= 0 ? robot::ik_tcp(T) : robot::ik_tcp_symmetric(T),
                                           robot::arm_qpos(ctx_.data, robot_.ids()));
      if (q && tool >= 0) {
        const Joints now = robot::arm_qpos(ctx_.data, robot_.ids());
        double largest = 0;
        for (int j = 0; j < 6; ++j) largest = std::max(largest, std::abs((*q)[j] - now[j]));
        if (largest > 1.2) continue;
      }
      if (!q) continue;
      robot_.move({*q}, limits);
      robot_.hold(0.3);
      perceive(phase);
      return true;
    }
    return false;
  }

  void hold_still(const std::string& phase) {
    robot_.hold(0.3);
    perceive(phase);
  }

  // One frame: render, perceive, update the body image, score.
  void perceive(const std::string& phase) {
    if (drifting >= 0 && phase == "learn_body") drift();
    mjData* d = ctx_.data;
    const mjModel* m = ctx_.model();
    mj_forward(m, d);
    auto& renderer = trial_renderer(ctx_);
    const render::StereoFrame frame = renderer.render(d);
    const render::StereoCalibration calib = renderer.calibration(d);
    const vision::SceneRepresentation scene = vision::perceive(frame, calib, perception_);
    // The table's own texture lies on the table plane, which the robot knows.
    std::vector<Eigen::Vector3d> points;
    std::vector<int> index;
    for (std::size_t i = 0; i < scene.primitives.size(); ++i)
      if (scene.primitives[i].position.z() > sim::CellLayout::floor_z + table_plane_margin_) {
        points.push_back(scene.primitives[i].position);
        index.push_back(static_cast<int>(i));
      }
    const Eigen::Isometry3d tcp = tcp_from_joints();
    auto in_view = [&](const Eigen::Vector3d& p) {
      const cv::Vec3d c = render::to_camera(calib.left, cv::Vec3d(p.x(), p.y(), p.z()));
      if (c[2] <= 0) return false;
      const cv::Point2d px = render::project(calib.left, cv::Vec3d(p.x(), p.y(), p.z()));
      return px.x >= 0 && px.y >= 0 && px.x < calib.image_size.width && px.y < calib.image_size.height;
    };
    const auto update = body_.update(points, tcp, in_view);

    FrameRecord f;
    f.frame = static_cast<int>(frames.size());
    f.phase = phase;
    f.time = d->time;
    f.primitives = static_cast<int>(points.size());
    f.evidence = update.evidence;
    f.body_points = body_.body_points();
    // The unpredictability of what the hand holds: the moving primitives near
    // the body at the fingers' height or below (TCP z points down from the
    // hand), not the arm above it, whose links move otherwise than the TCP.
    for (std::size_t k = 0; k < update.near_in_tcp.size(); ++k)
      if (update.near_in_tcp[k].z() > -0.02) ++f.moving_near_body, f.predicted += update.near_predicted[k];
    f.unpredictability = f.moving_near_body > 0 ? 1.0 - static_cast<double>(f.predicted) / f.moving_near_body : 0.0;
    if (tool_object >= 0) f.tool_height = d->xpos[3 * ctx_.workcell.object_body[tool_object] + 2] - sim::CellLayout::floor_z;
    const Eigen::Vector3d camera(calib.left.t_base_cam[0], calib.left.t_base_cam[1], calib.left.t_base_cam[2]);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const bool body = update.body[i];
      f.body += body;
      const int owner = owner_of(m, d, camera, points[i], ctx_.workcell.object_body, robot_root_);
      if (owner == kNone) continue;
      if (owner == kRobot) {
        if ((tcp.inverse() * points[i]).norm() < 0.12) f.robot++, f.robot_body += body;
      } else if (owner >= 0 && owner == tool) {
        f.tool++, f.tool_body += body;
      } else {
        f.world++, f.world_body += body;
        if (owner >= 0 && owner == drifting) f.drifting++, f.drifting_body += body;
      }
    }
    frames.push_back(f);
    last_scene_ = scene;
    last_body_ = update.body;
    last_index_ = index;
    // Process G's memory of the world: what it has seen so far, to tell new
    // primitives from known ones.
    // What moves with the body is the body's own business, not something new
    // in the world: primitives proximate to the TCP or to a body point
    // (the body image's proximity) are not novel.
    last_novel_.clear();
    std::vector<Eigen::Vector3d> body_now;
    for (const auto& b : body_.points())
      if (b.confidence >= body_.params().threshold) body_now.push_back(tcp * b.in_tcp);
    const double table_objects_top = sim::CellLayout::floor_z + novelty_max_height;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (update.body[i]) continue;
      // New objects are looked for on the table: the arm's links, which move
      // but are not body (they do not move rigidly with the TCP), rise above it.
      if (points[i].z() > table_objects_top) continue;
      if ((points[i] - tcp.translation()).norm() < body_.params().tcp_proximity) continue;
      bool near_body = false;
      for (const auto& b : body_now) near_body = near_body || (b - points[i]).norm() < body_.params().body_proximity;
      if (near_body) continue;
      bool known = false;
      for (const auto& w : world_memory_) known = known || (w - points[i]).squaredNorm() < 0.02 * 0.02;
      if (!known) last_novel_.push_back(index[i]);
    }
    for (std::size_t i = 0; i < points.size(); ++i)
      if (!update.body[i]) world_memory_.push_back(points[i]);
    if (!ctx_.image_dir.empty()) save_picture(frame.left);
  }

  // [G] Fig. 4 / deliverable Fig. 7: body primitives black-grey, the world's in their colours.
  void save_picture(const cv::Mat& left) {
    std::vector<vision::Primitive2D> drawn;
    for (std::size_t k = 0; k < last_index_.size(); ++k) {
      const auto& p3 = last_scene_.primitives[last_index_[k]];
      if (p3.left_index < 0 || p3.left_index >= static_cast<int>(last_scene_.left.size())) continue;
      vision::Primitive2D p = last_scene_.left[p3.left_index];
      if (last_body_[k]) {
        p.colour_left = vision::Colour(0.05f, 0.05f, 0.05f);
        p.colour_middle = vision::Colour(0.3f, 0.3f, 0.3f);
        p.colour_right = vision::Colour(0.6f, 0.6f, 0.6f);
      }
      drawn.push_back(p);
    }
    char name[64];
    std::snprintf(name, sizeof name, "trial%04d_frame%03d.png", ctx_.index, static_cast<int>(frames.size()) - 1);
    cv::imwrite((ctx_.image_dir / name).string(), vision::draw_primitives(left, drawn));
    images.push_back(std::filesystem::relative(ctx_.image_dir / name, ctx_.run_dir).string());
  }

  // Novelty (process G): the largest group of primitives of the last frame
  // that no earlier frame showed near them (single linkage, 3 cm), if it has
  // at least `min_size`; its centre.
  std::optional<NovelGroup> novel_object(int min_size, int* size = nullptr) const {
    const std::size_t n = last_novel_.size();
    auto at = [&](std::size_t k) -> const Eigen::Vector3d& { return last_scene_.primitives[last_novel_[k]].position; };
    std::vector<int> group(n, -1);
    int groups = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (group[i] >= 0) continue;
      std::vector<std::size_t> stack{i};
      group[i] = groups;
      while (!stack.empty()) {
        const std::size_t a = stack.back();
        stack.pop_back();
        for (std::size_t b = 0; b < n; ++b)
          if (group[b] < 0 && (at(a) - at(b)).squaredNorm() < 0.03 * 0.03) group[b] = groups, stack.push_back(b);
      }
      ++groups;
    }
    std::vector<int> count(groups, 0);
    for (int g : group) ++count[g];
    const auto best = std::max_element(count.begin(), count.end());
    if (size) *size = best == count.end() ? 0 : *best;
    if (best == count.end() || *best < min_size) return std::nullopt;
    const int g = static_cast<int>(best - count.begin());
    NovelGroup out;
    for (std::size_t i = 0; i < n; ++i)
      if (group[i] == g) out.centre += at(i), out.members.push_back(last_novel_[i]);
    out.centre /= *best;
    return out;
  }

  const embodiment::BodyImage& body() const { return body_; }
  const vision::SceneRepresentation& last_scene() const { return last_scene_; }
  const std::vector<bool>& last_body() const { return last_body_; }
  const std::vector<int>& last_index() const { return last_index_; }

 private:
  // The box that moves on its own: a few centimetres in a random direction
  // between frames, whatever the robot does.
  // The object that moves on its own: before every learning frame it is put
  // beside the gripper, 8 cm off the TCP at a new random bearing and turn,
  // at rest; between frames it falls where physics takes it. It is near the
  // body (proximity holds) but its motion has nothing to do with the robot's.
  void drift() {
    mjData* d = ctx_.data;
    const mjModel* m = ctx_.model();
    const int body = ctx_.workcell.object_body[drifting];
    const int jnt = m->body_jntadr[body];
    if (jnt < 0) return;
    mj_forward(m, d);
    const Eigen::Isometry3d tcp = tcp_from_joints();
    const double bearing = drift_rng_.uniform(0.0, 2.0 * M_PI);
    const double turn = drift_rng_.uniform(-M_PI, M_PI);
    const Eigen::Vector3d at = tcp * Eigen::Vector3d(0.08 * std::cos(bearing), 0.08 * std::sin(bearing), 0.0);
    const Eigen::Quaterniond q_world(Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()));
    double* q = d->qpos + m->jnt_qposadr[jnt];
    q[0] = at.x(), q[1] = at.y(), q[2] = at.z();
    q[3] = q_world.w(), q[4] = q_world.x(), q[5] = q_world.y(), q[6] = q_world.z();
    double* v = d->qvel + m->jnt_dofadr[jnt];
    for (int k = 0; k < 6; ++k) v[k] = 0;
    mj_forward(m, d);
  }

  harness::TrialContext& ctx_;
  RobotSession& robot_;
  embodiment::BodyImage body_;
  Rng motion_rng_, drift_rng_;
  int robot_root_ = 0;
  vision::PerceptionParams perception_;
  vision::SceneRepresentation last_scene_;
  std::vector<bool> last_body_;
  std::vector<int> last_index_;
  double table_plane_margin_ = 0.008;
  std::vector<Eigen::Vector3d> world_memory_;
  std::vector<int> last_novel_;  // scene indices of the last frame's new primitives
};

int object_named(const sim::Workcell& wc, const std::string& name) {
  for (std::size_t i = 0; i < wc.objects.size(); ++i)
    if (wc.objects[i].name == name) return static_cast<int>(i);
  return -1;
}

// An object enters the scene: it is put at (x, y) on the table at once.
void enter_scene(harness::TrialContext& ctx, int body, double x, double y) {
  double* q = ctx.data->qpos + ctx.model()->jnt_qposadr[ctx.model()->body_jntadr[body]];
  q[0] = x;
  q[1] = y;
  mj_forward(ctx.model(), ctx.data);
}

// The joint waypoints of a push: down from `drop` above `from` over the first
// quarter of the `steps`, then `along` from there; each pose (`pose_at` a
// position) solved closest to the one before. The path ends where the arm
// can no longer follow.
std::vector<Joints> push_path(const Eigen::Vector3d& from, const Eigen::Vector3d& along, double drop, int steps,
                              const std::function<Eigen::Isometry3d(const Eigen::Vector3d&)>& pose_at, Joints last) {
  std::vector<Joints> path;
  for (int k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    const Eigen::Vector3d at = t < 0.25 ? Eigen::Vector3d(from + Eigen::Vector3d(0, 0, drop * (1 - 4 * t)))
                                        : Eigen::Vector3d(from + along * ((t - 0.25) / 0.75));
    const auto q = robot::choose_closest(robot::ik_tcp(pose_at(at)), last);
    if (!q) break;
    path.push_back(*q);
    last = *q;
  }
  return path;
}

// The part of the body image a held tool added: points born after the grasp,
// at the height of the fingers or below (TCP z is the approach direction) and
// farther from the TCP's axis than the gripper reaches - what the robot can
// tell from its own image, not from the truth.
std::vector<Eigen::Vector3d> tool_part(const embodiment::BodyImage& body, int born_from, double gripper_reach) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& b : body.points())
    if (b.confidence >= body.params().threshold && b.born >= born_from && b.in_tcp.z() > -0.02 &&
        b.in_tcp.head<2>().norm() > gripper_reach)
      out.push_back(b.in_tcp);
  return out;
}

std::optional<Eigen::Vector3d> farthest_tool_point(const embodiment::BodyImage& body, int born_from, double gripper_reach) {
  std::optional<Eigen::Vector3d> best;
  for (const auto& q : tool_part(body, born_from, gripper_reach))
    if (!best || q.head<2>().norm() > best->head<2>().norm()) best = q;
  return best;
}

// What the reflex ([A]'s EGAs, process F) makes of a new object: the
// hypotheses whose TCP lies within `radius` of the novel group, best
// verticality first, and what became of the group's primitives on the way
// (the region of interest, [A] §8's large groups): the log says why a
// newcomer got no hypothesis.
struct ReflexChoice {
  std::vector<grasp::GraspHypothesis> near;
  nlohmann::json log = nlohmann::json::object();
};

// The fingers end this far along Z_TCP past the TCP (mjcf/grippers/pg70.xml;
// grasp/ega.hpp's file comment).
constexpr double kTcpToFingerEnd = 0.018;

// A grasp goes no deeper than the table plane the robot knows: when its
// finger ends would lie less than `clearance` above the floor, the TCP backs
// off along its approach until they do. Returns how far (0: untouched, or an
// approach too flat to back off from the floor).
double stop_short_of_table(grasp::GraspHypothesis& g, double clearance) {
  const Eigen::Vector3d z = g.tcp.linear().col(2);
  const double end = g.tcp.translation().z() + kTcpToFingerEnd * z.z();
  const double lowest = sim::CellLayout::floor_z + clearance;
  if (end >= lowest || z.z() > -0.5) return 0.0;
  const double back = (lowest - end) / -z.z();
  g.tcp.translation() -= back * z;
  return back;
}

ReflexChoice reflex_hypotheses(const vision::SceneRepresentation& scene, const Eigen::Vector3d& camera,
                               const NovelGroup& novel, const grasp::EgaParams& ega, double radius,
                               double finger_floor_clearance) {
  ReflexChoice out;
  const auto& roi = ega.aarno.roi;
  std::vector<bool> keep(scene.primitives.size());
  for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = roi.contains(scene.primitives[i].position);
  const grasp::Grouping groups = grasp::group_primitives(scene, ega.aarno.grouping, keep);
  int in_roi = 0, grouped = 0;
  double lowest = 1e9, highest = -1e9;
  for (int i : novel.members) {
    const double h = scene.primitives[i].position.z() - sim::CellLayout::floor_z;
    lowest = std::min(lowest, h), highest = std::max(highest, h);
    in_roi += keep[i];
    grouped += groups.large_group[i] >= 0;
  }
  auto generation = grasp::generate_egas(scene, camera, ega);
  for (const auto& h : generation.hypotheses) {
    if ((h.grasp.tcp.translation() - novel.centre).head<2>().norm() >= radius) continue;
    out.near.push_back(h.grasp);
    if (stop_short_of_table(out.near.back(), finger_floor_clearance) > 0) out.log["raised"] = out.log.value("raised", 0) + 1;
  }
  std::stable_sort(out.near.begin(), out.near.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  out.log["novel_primitives"] = static_cast<int>(novel.members.size());
  out.log["novel_height_min_m"] = lowest;
  out.log["novel_height_max_m"] = highest;
  out.log["novel_in_region_of_interest"] = in_roi;
  out.log["novel_in_large_groups"] = grouped;
  out.log["hypotheses_scene"] = static_cast<int>(generation.hypotheses.size());
  out.log["hypotheses"] = static_cast<int>(out.near.size());
  return out;
}

struct MeetResult {
  bool grasped = false;  // the reflex's grasp succeeded (and, with keep_holding, is held)
  bool pushed = false;   // it failed, and the push moved the object more than 1 cm
  nlohmann::json log = nlohmann::json::object();
};

// Processes G, F and E on an object that has just entered ([G] §4.1): novelty
// finds it, the reflex tries to grasp it, and if the fingers (or the wrist's
// F/T sensor) say that failed, the robot pushes it with its closed fingers,
// from the robot's side through its centre.
MeetResult meet_newcomer(harness::TrialContext& ctx, RobotSession& robot, EmbodimentRun& run, int object,
                         const grasp::EgaParams& ega, const AttemptSettings& settings, const robot::CollisionWorld& cell,
                         Rng& sensor_noise, int attempts_allowed, std::uint64_t seed_offset) {
  const auto& p = ctx.params;
  MeetResult out;
  const int body = ctx.workcell.object_body[object];
  int novel_size = 0;
  const auto novel = run.novel_object(p.integer("novel_min_primitives"), &novel_size);
  out.log["novel_primitives"] = novel_size;
  if (!novel) return out;
  const Eigen::Vector3d centre = novel->centre;
  out.log["novel_centre"] = {centre.x(), centre.y(), centre.z()};
  const cv::Vec3d cam = trial_renderer(ctx).calibration(ctx.data).left.t_base_cam;
  const ReflexChoice choice =
      reflex_hypotheses(run.last_scene(), Eigen::Vector3d(cam[0], cam[1], cam[2]), *novel, ega, p.num("reflex_radius"),
                        p.num("finger_floor_clearance"));
  out.log["reflex"] = choice.log;
  nlohmann::json attempts = nlohmann::json::array();
  int tried = 0;
  nlohmann::json planned = nlohmann::json::array();
  for (std::size_t k = 0; k < choice.near.size() && tried < attempts_allowed; ++k) {
    GraspPlan plan;
    // The planner knows the other objects as they are (oracle), not the new one.
    const auto status = plan_grasp(choice.near[k], cell.with_oracle_objects(ctx.data, {body}), robot::kHome, settings,
                                   stream_seed(ctx.seed, seed_offset + k), plan);
    planned.push_back(choice.near[k].label + " " + to_string(status));
    out.log["planned"] = planned;
    if (status != GraspPlanStatus::ok) continue;
    ++tried;
    const auto a = execute_grasp(ctx, robot, plan, choice.near[k], settings, sensor_noise);
    auto j = a.to_json();
    j["hypothesis_rank"] = static_cast<int>(k);
    attempts.push_back(j);
    if (a.outcome == "success") {
      out.grasped = true;
      break;
    }
  }
  out.log["attempts"] = attempts;
  if (out.grasped) return out;
  // The fingers felt no object (or the arm was stopped): push it instead.
  robot.gripper().command(0.0);
  robot.hold(1.0);
  Eigen::Vector3d dir(centre.x() - 0.30, centre.y(), 0);
  dir.normalize();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(std::atan2(dir.y(), dir.x()), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  const double tcp_height = sim::CellLayout::floor_z + p.num("push_height") + 0.02;
  const Eigen::Vector3d from = Eigen::Vector3d(centre.x(), centre.y(), tcp_height) - dir * p.num("first_push_start");
  const Eigen::Vector3d object_before(ctx.data->xpos + 3 * body);
  auto last = robot::choose_closest(robot::ik_tcp(Eigen::Translation3d(from + Eigen::Vector3d(0, 0, 0.10)) * T),
                                    robot::arm_qpos(ctx.data, robot.ids()));
  if (last) {
    robot.move({*last}, {0.5, 4.0});
    const auto line = push_path(from, dir * (p.num("first_push_start") + p.num("push_length")), 0.10, 20,
                                [&](const Eigen::Vector3d& at) { return Eigen::Isometry3d(Eigen::Translation3d(at) * T); },
                                *last);
    if (!line.empty()) last = line.back();
    if (!line.empty()) robot.move_along(line, settings.tool_motion, 0.05);
    robot.hold(0.3);
    const auto up = robot::choose_closest(
        robot::ik_tcp(Eigen::Translation3d(robot::fk_tcp(*last).translation() + Eigen::Vector3d(0, 0, 0.10)) * T), *last);
    if (up) robot.move({*up}, {0.5, 4.0});
  }
  const double moved = (Eigen::Vector3d(ctx.data->xpos + 3 * body) - object_before).head<2>().norm();
  out.log["pushed_m"] = moved;
  out.pushed = moved > 0.01;
  robot.move({robot::kHome}, {0.5, 4.0});
  robot.gripper().command(robot::PG70::max_jaw);
  robot.hold(1.0);
  return out;
}

// The grasp given in the scenario (`oracle`): across the tool's axis at
// tool_grasp_x along it, from the true pose of the tool.
bool oracle_tool_grasp(harness::TrialContext& ctx, RobotSession& robot, int tool, const AttemptSettings& settings,
                       const robot::CollisionWorld& cell, nlohmann::json& log) {
  const auto& p = ctx.params;
  mj_forward(ctx.model(), ctx.data);
  const Eigen::Isometry3d spoon = body_pose(ctx.data, ctx.workcell.object_body[tool]);
  const double spoon_yaw = std::atan2(spoon.linear()(1, 0), spoon.linear()(0, 0));
  grasp::GraspHypothesis g;
  g.tcp.linear() = (Eigen::AngleAxisd(spoon_yaw + M_PI / 2, Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
  g.tcp.translation() = spoon * Eigen::Vector3d(p.num("tool_grasp_x"), 0.0, p.num("tool_grasp_z"));
  g.type = grasp::GraspType::closing;
  g.initial_opening = robot::PG70::max_opening;
  g.label = "tool";
  GraspPlan plan;
  const auto status = plan_grasp(g, cell.with_oracle_objects(ctx.data, {ctx.workcell.object_body[tool]}), robot::kHome,
                                 settings, stream_seed(ctx.seed, 1), plan);
  log["plan"] = to_string(status);
  if (status != GraspPlanStatus::ok) return false;
  robot.gripper().force_limit = settings.grip_force;
  robot.gripper().command(robot::PG70::max_jaw);
  robot.move(plan.home_to_approach, settings.free_motion);
  robot.move_along(plan.approach_to_grasp, settings.tool_motion, settings.tool_line_speed);
  robot.gripper().command(0.0);
  robot.hold(1.5);
  std::vector<Joints> back(plan.approach_to_grasp.rbegin(), plan.approach_to_grasp.rend());
  robot.move_along(back, settings.tool_motion, settings.tool_line_speed);
  return robot::finger_distance(ctx.data, robot.ids()) > settings.empty_margin;
}

// Process E with the tool: push the novel group's centre, led by the tool's
// end (the body point born after the grasp farthest from the TCP's axis).
// Returns whether the newcomer moved more than 1 cm, the tool touched it and
// the gripper did not; `push` gets the details.
bool push_with_tool(harness::TrialContext& ctx, RobotSession& robot, const EmbodimentRun& run, const NovelGroup& novel,
                    int newcomer, int tool, int tool_born, const AttemptSettings& settings,
                    const robot::TrajectoryLimits& gentle, nlohmann::json& push) {
  const auto& p = ctx.params;
  const int body = ctx.workcell.object_body[newcomer];
  const auto tip = farthest_tool_point(run.body(), tool_born, p.num("gripper_reach"));
  const Eigen::Vector3d centre = novel.centre;
  push["novel_centre"] = {centre.x(), centre.y(), centre.z()};
  if (!tip) return false;
  push["tool_end_in_tcp"] = {tip->x(), tip->y(), tip->z()};
  Eigen::Vector3d dir(centre.x() - 0.30, centre.y(), 0);
  dir.normalize();
  const double yaw = std::atan2(dir.y(), dir.x());
  // Fingers down, turned so the tool's end leads along the push.
  const double tip_yaw = std::atan2(tip->y(), tip->x());
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(-tip_yaw, Eigen::Vector3d::UnitZ()))
                   .toRotationMatrix();
  const double push_height = sim::CellLayout::floor_z + p.num("push_height");
  auto tcp_for_tip = [&](const Eigen::Vector3d& tip_world) {
    Eigen::Isometry3d X = T;
    X.translation() = tip_world - T.linear() * *tip;
    return X;
  };
  const Eigen::Vector3d before_tip = Eigen::Vector3d(centre.x(), centre.y(), push_height) - dir * p.num("push_start");
  const Eigen::Vector3d after_tip = before_tip + dir * (p.num("push_start") + p.num("push_length"));
  const auto above = robot::choose_closest(robot::ik_tcp(tcp_for_tip(before_tip + Eigen::Vector3d(0, 0, 0.08))),
                                           robot::arm_qpos(ctx.data, robot.ids()));
  if (!above) {
    push["reachable"] = false;
    return false;
  }
  const Eigen::Vector3d newcomer_before(ctx.data->xpos + 3 * body);
  robot.move({*above}, gentle);
  const int steps = 24;
  const auto line = push_path(before_tip, after_tip - before_tip, 0.08, steps, tcp_for_tip, *above);
  // Out of reach before the end, the push ends where the arm can go, if it
  // got past the way down.
  const bool ok = static_cast<int>(line.size()) > steps / 4;
  // Who touches the newcomer during the push (scoring): the tool, or the
  // robot's own gripper.
  bool tool_touched = false, robot_touched = false;
  if (ok) {
    robot.start_path(line, settings.tool_motion, 0.05);
    const mjModel* m = ctx.model();
    const int tool_body = ctx.workcell.object_body[tool];
    const int robot_root = m->body_rootid[m->site_bodyid[robot.ids().tcp_site]];
    auto check = [&] {
      for (int c = 0; c < ctx.data->ncon; ++c) {
        const int b1 = m->geom_bodyid[ctx.data->contact[c].geom1], b2 = m->geom_bodyid[ctx.data->contact[c].geom2];
        if (b1 != body && b2 != body) continue;
        const int other = b1 == body ? b2 : b1;
        if (other == tool_body) tool_touched = true;
        else if (other != 0 && m->body_rootid[other] == robot_root) robot_touched = true;
      }
    };
    while (robot.moving()) {
      robot.step();
      check();
    }
    robot.hold(0.3);
  }
  const Eigen::Vector3d newcomer_after(ctx.data->xpos + 3 * body);
  const double moved = (newcomer_after - newcomer_before).head<2>().norm();
  push["reachable"] = ok;
  push["push_steps"] = static_cast<int>(line.size());
  push["newcomer_moved_m"] = moved;
  push["tool_touched"] = tool_touched;
  push["gripper_touched"] = robot_touched;
  // Back up before looking again.
  const auto up = robot::choose_closest(robot::ik_tcp(tcp_for_tip(after_tip + Eigen::Vector3d(0, 0, 0.10))),
                                        robot::arm_qpos(ctx.data, robot.ids()));
  if (up) robot.move({*up}, gentle);
  return ok && moved > 0.01 && tool_touched && !robot_touched;
}

harness::TrialResult run_temporary_embodiment(harness::TrialContext& ctx) {
  const auto& p = ctx.params;
  harness::TrialResult r;
  RobotSession robot(ctx.stepper, robot::kHome);
  settle_scene(ctx, robot);
  embodiment::BodyImageParams bp;
  bp.threshold = p.num("body_threshold");
  EmbodimentRun run(ctx, robot, bp, p.num("table_plane_margin"));
  run.novelty_max_height = p.num("novelty_max_height");
  run.drifting = p.str("drifting_object").empty() ? -1 : object_named(ctx.workcell, p.str("drifting_object"));
  const int tool = object_named(ctx.workcell, p.str("tool"));
  const int newcomer = object_named(ctx.workcell, p.str("newcomer"));
  if (tool < 0) throw std::runtime_error("temporary_embodiment: no object named '" + p.str("tool") + "'");
  const std::string tool_grasp = p.str("tool_grasp");
  run.tool_object = tool;

  // 1. Process D and C: the arm moves around (or, to show that motion is what
  // teaches, stays where it is) and learns its body.
  const int learn = p.integer("learn_frames");
  const bool move = p.flag("learn_by_moving");
  run.wander("learn_body");
  for (int k = 1; k < learn; ++k) move ? (void)run.wander("learn_body") : run.hold_still("learn_body");
  const FrameRecord learned = run.frames.back();

  Rng sensor_noise(ctx.seed, "ft_noise");
  robot.move({robot::kHome}, {0.5, 4.0});
  AttemptSettings settings = attempt_settings(p);
  settings.detector = prepare_grasping(ctx, robot, p, sensor_noise);
  settings.place_in_storage = false;
  const robot::CollisionWorld cell = cell_collision_world(ctx, p);
  // The reflex: [A]'s EGAs with grouping and the relations pl+col; its
  // region of interest starts `reflex_floor_clearance` above the floor.
  grasp::EgaParams ega;
  ega.definition = grasp::EgaDefinition::aarno2007;
  ega.aarno.grouping.min_large_group_size = p.integer("aarno_min_group_size");
  ega.aarno.roi.min.z() = sim::CellLayout::floor_z + p.num("reflex_floor_clearance");

  // 2. Processes G, F, E on an object that enters first ([G] Fig. 4B: the
  // upside-down cup): novelty, a reflex grasp, felt to fail, then a push.
  const int first = p.str("first_newcomer").empty() ? -1 : object_named(ctx.workcell, p.str("first_newcomer"));
  double first_grasped = 0, pushed_after_failure = 0;
  if (first >= 0) {
    enter_scene(ctx, ctx.workcell.object_body[first], p.num("first_newcomer_x"), p.num("first_newcomer_y"));
    robot.hold(1.0);
    run.wander("novelty");
    robot.move({robot::kHome}, {0.5, 4.0});
    const MeetResult met = meet_newcomer(ctx, robot, run, first, ega, settings, cell, sensor_noise,
                                         p.integer("first_grasp_attempts"), 100);
    first_grasped = met.grasped ? 1.0 : 0.0;
    pushed_after_failure = met.pushed ? 1.0 : 0.0;
    r.details["first_newcomer"] = met.log;
    // It looks again: what it moved is known where it now lies.
    run.hold_still("looked_again");
  }

  // 3. Process F: the tool. It enters the scene (if it is not there yet) and
  // the reflex grasps it from its primitives, felt by the fingers; or
  // (`oracle`) the grasp given in the scenario takes it.
  bool held = false;
  double grasped_at = 0;
  nlohmann::json tool_log = nlohmann::json::object();
  tool_log["mode"] = tool_grasp;
  if (p.flag("tool_enters")) {
    enter_scene(ctx, ctx.workcell.object_body[tool], p.num("tool_x"), p.num("tool_y"));
    robot.hold(1.0);
    run.wander("tool_enters");
    robot.move({robot::kHome}, {0.5, 4.0});
  } else if (tool_grasp != "oracle") {
    // A tool that lay there all along is not new: the reflex has no trigger.
    run.hold_still("tool_seen");
  }
  if (tool_grasp == "oracle") {
    held = oracle_tool_grasp(ctx, robot, tool, settings, cell, tool_log);
  } else {
    AttemptSettings keep = settings;
    keep.keep_holding = true;
    const MeetResult met =
        meet_newcomer(ctx, robot, run, tool, ega, keep, cell, sensor_noise, p.integer("tool_grasp_attempts"), 200);
    tool_log["reflex"] = met.log;
    held = met.grasped && robot::finger_distance(ctx.data, robot.ids()) > settings.empty_margin;
    // The attempt ends at home. Holding, the arm goes to the level hand above
    // the table the moves start from, gently.
    if (held) {
      const auto start = robot::choose_closest(
          robot::ik_tcp(Eigen::Translation3d(0.45, 0.0, sim::CellLayout::floor_z + 0.20) *
                        Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())),
          robot::arm_qpos(ctx.data, robot.ids()));
      if (start) robot.move({*start}, {p.num("holding_speed_fraction"), 1.0});
      held = robot::finger_distance(ctx.data, robot.ids()) > settings.empty_margin;
    }
  }
  grasped_at = ctx.data->time;
  tool_log["held"] = held;
  r.details["tool_grasp"] = tool_log;

  // 4. Process D with the tool, and C: it joins the body image step by step.
  // Every move is a performance of the OAC "move with it held"; boredom grows
  // with each move the body image predicted (F). A newcomer enters after
  // `newcomer_after_moves`; novelty (G) makes the robot push it with the held
  // tool, reluctant to let go (F, E). Bored, it lets the tool go.
  double integration_time = -1;
  // Holding, the arm moves gently: the light grip that keeps the spoon's
  // round bowl from popping out does not hold it through hard accelerations.
  const robot::TrajectoryLimits gentle{p.num("holding_speed_fraction"), 1.0};
  const int tool_born = run.body().frames();
  embodiment::BoredomParams boredom_params;
  boredom_params.success_threshold = p.num("success_threshold");
  boredom_params.boredom_threshold = p.integer("boredom_threshold");
  embodiment::Boredom boredom(boredom_params);
  double push_success = 0;
  int pushes = 0, moves = 0, bored_after = -1, push_move = -1;
  nlohmann::json push = nlohmann::json::object();
  nlohmann::json boredom_log = nlohmann::json::object();
  bool newcomer_entered = false;
  if (held) {
    run.tool = tool;
    for (; moves < p.integer("max_holding_moves"); ) {
      const bool enters = newcomer >= 0 && !newcomer_entered && moves == p.integer("newcomer_after_moves");
      if (enters) {
        enter_scene(ctx, ctx.workcell.object_body[newcomer], p.num("newcomer_x"), p.num("newcomer_y"));
        robot.hold(1.0);
        newcomer_entered = true;
      }
      ++moves;
      if (!run.wander(enters ? "newcomer" : "holding", gentle)) continue;  // no pose reachable: no frame
      FrameRecord& f = run.frames.back();
      if (integration_time < 0 && f.tool > 0 && static_cast<double>(f.tool_body) / f.tool >= 0.5)
        integration_time = f.time - grasped_at;
      int novel_size = 0;
      const auto novel = run.novel_object(p.integer("novel_min_primitives"), &novel_size);
      f.novel = novel_size;
      if (novel && newcomer >= 0 && pushes == 0) {
        // Novelty (G): holding, another grasp is inhibited (F); push with the tool (E).
        push["novel_primitives"] = novel_size;
        push["at_move"] = moves;
        push_success = push_with_tool(ctx, robot, run, *novel, newcomer, tool, tool_born, settings, gentle, push) ? 1.0 : 0.0;
        ++pushes;
        push_move = moves;
        boredom.other_oac();  // box lines 17-18
        f.boredom_b = boredom.b();
        f.boredom_reason = "novelty: push";
        continue;
      }
      if (novel) {
        // Something new that is not pushed (the pushed newcomer, seen at its
        // new place): the holding is not boring, B starts again.
        boredom.other_oac();
        f.boredom_b = boredom.b();
        f.boredom_reason = "novelty";
        continue;
      }
      const auto step = boredom.after_move(f.unpredictability, f.moving_near_body > 0);
      f.boredom_b = step.b;
      f.boredom_reason = step.reason;
      if (step.bored) {
        bored_after = moves;
        boredom_log["fired_at_move"] = moves;
        boredom_log["fired_at_frame"] = f.frame;
        boredom_log["why"] = std::to_string(step.b) + " moves in a row predicted by the body image (P < " +
                             std::to_string(boredom_params.success_threshold) + "), no novelty";
        break;
      }
    }
  }
  boredom_log["moves"] = moves;
  boredom_log["b_final"] = boredom.b();

  // 5. Bored: the robot puts the tool down and, moving on, the tool leaves
  // the body image. Never bored (max_holding_moves reached), it keeps it.
  double deintegration_time = -1, release_time = -1;
  if (held && bored_after > 0) {
    release_time = ctx.data->time - grasped_at;
    const auto down = robot::choose_closest(
        robot::ik_tcp_symmetric(Eigen::Translation3d(0.45, -0.12, sim::CellLayout::floor_z + 0.05) *
                                Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())),
        robot::arm_qpos(ctx.data, robot.ids()));
    if (down) robot.move({*down}, gentle);
    robot.gripper().command(robot::PG70::max_jaw);
    robot.hold(1.5);
    const double released_at = ctx.data->time;
    run.tool = -1;
    auto tool_points = [&] { return static_cast<int>(tool_part(run.body(), tool_born, p.num("gripper_reach")).size()); };
    for (int k = 0; k < p.integer("after_frames"); ++k) {
      run.wander("released");
      if (deintegration_time < 0 && tool_points() == 0) deintegration_time = ctx.data->time - released_at;
    }
  }
  r.details["boredom"] = boredom_log;
  r.metrics["released_by_boredom"] = bored_after > 0 ? 1.0 : 0.0;
  r.metrics["bored_after_moves"] = bored_after;
  r.metrics["moves_after_push_to_boredom"] = bored_after > 0 && push_move > 0 ? bored_after - push_move : -1;
  r.metrics["holding_time_s"] = release_time;
  r.metrics["tool_pushes"] = pushes;

  // Metrics over the phases.
  auto mean_over = [&](const std::string& phase, auto fraction) {
    double s = 0;
    int n = 0;
    for (const auto& f : run.frames)
      if (f.phase == phase) s += fraction(f), ++n;
    return n ? s / n : 0.0;
  };
  auto frac = [](int part, int whole) { return whole > 0 ? static_cast<double>(part) / whole : 0.0; };
  int world = 0, world_body = 0, drifting = 0, drifting_body = 0;
  for (const auto& f : run.frames) {
    world += f.world, world_body += f.world_body;
    if (f.phase == "learn_body") drifting += f.drifting, drifting_body += f.drifting_body;  // where it drifts
  }
  r.metrics["drifting_primitives"] = drifting;
  r.metrics["body_points_learned"] = learned.body_points;
  // Over the last three learning frames: how much of the gripper one view shows varies.
  {
    int robot = 0, robot_body = 0, seen = 0;
    for (auto it = run.frames.rbegin(); it != run.frames.rend(); ++it)
      if (it->phase == "learn_body" && seen < 3) robot += it->robot, robot_body += it->robot_body, ++seen;
    r.metrics["gripper_body_fraction"] = frac(robot_body, robot);
  }
  r.metrics["false_body_fraction"] = frac(world_body, world);
  r.metrics["drifting_body_fraction"] = frac(drifting_body, drifting);
  r.metrics["tool_held"] = held ? 1.0 : 0.0;
  r.metrics["first_grasp_success"] = first_grasped;
  r.metrics["pushed_after_failed_grasp"] = pushed_after_failure;
  r.metrics["tool_integrated_fraction_final"] = 0;
  for (const auto& f : run.frames)
    if (f.phase == "holding") r.metrics["tool_integrated_fraction_final"] = frac(f.tool_body, f.tool);
  r.metrics["tool_integrated_fraction_mean"] = mean_over("holding", [&](const FrameRecord& f) { return frac(f.tool_body, f.tool); });
  r.metrics["tool_integration_time_s"] = integration_time;
  r.metrics["tool_push_success"] = push_success;
  r.metrics["deintegration_time_s"] = deintegration_time;
  nlohmann::json frames = nlohmann::json::array();
  for (const auto& f : run.frames) frames.push_back(frame_json(f));
  r.details["frames"] = frames;
  r.details["push"] = push;
  r.images = run.images;
  r.events = robot.events();
  return r;
}

}  // namespace

harness::Experiment temporary_embodiment_experiment() {
  harness::Experiment e;
  e.name = "temporary_embodiment";
  e.description = "The body image learned from motion; a held spoon joins it, pushes a newcomer, and leaves it again ([G] §4.1).";
  e.source = "[G] Wörgötter et al. §4.1, Fig. 4, seed lines 2128-2477; deliverable §4.2, Fig. 7";
  e.params = attempt_param_decls();
  for (auto& d : e.params)
    if (d.name == "grip_force") d.default_value = 10.0;
  auto num = [&](const char* n, double v, const char* unit, const char* meaning, const char* source, double lo, double hi) {
    e.params.push_back({n, ParamKind::Number, v, unit, meaning, source, lo, hi, {}});
  };
  auto integer = [&](const char* n, int v, const char* unit, const char* meaning, const char* source, int lo, int hi) {
    e.params.push_back({n, ParamKind::Integer, static_cast<double>(v), unit, meaning, source, lo, hi, {}});
  };
  auto text = [&](const char* n, const char* v, const char* unit, const char* meaning, const char* source) {
    e.params.push_back({n, ParamKind::String, std::string(v), unit, meaning, source, std::nullopt, std::nullopt, {}});
  };
  integer("learn_frames", 10, "", "frames while the arm learns its body (process D, C)", "ours", 1, 200);
  e.params.push_back({"learn_by_moving", ParamKind::Bool, true,
                      "", "move between the learning frames (false: hold still, and no body can be learned)",
                      "ours", std::nullopt,
                      std::nullopt, {}});
  integer("max_holding_moves", 30,
          "", "moves with the tool held at most: a robot that never gets bored keeps it this long",
          "ours", 0, 500);
  integer("newcomer_after_moves", 4, "", "moves with the tool held before the newcomer enters", "ours", 0, 500);
  num("success_threshold", 0.25,
      "", "Phi_S: a move whose unpredicted share of moving primitives near the body is below this was predicted",
      "[G] §5; value ours", 0.0, 1.0);
  integer("boredom_threshold", 5,
          "", "Phi_B on B: predicted moves in a row after which the robot is bored and lets go",
          "[G] §4.1 F, §5 box line 4; value ours", 1, 500);
  integer("after_frames", 8, "", "frames moving after the tool is put down", "ours", 0, 200);
  text("tool", "spoon", "", "the object taken as the tool", "ours");
  text("newcomer", "", "", "the object that enters later and is pushed with the tool (empty: none)", "ours");
  text("first_newcomer", "",
       "", "an object that enters before the tool is taken: grasped by the reflex, or pushed when that fails (empty: "
       "none)",
       "ours");
  num("first_newcomer_x", 0.45, "m", "where the first newcomer enters", "ours", 0.2, 0.8);
  num("first_newcomer_y", -0.15, "m", "where the first newcomer enters", "ours", -0.5, 0.5);
  integer("first_grasp_attempts", 3, "", "reflex grasps tried on the first newcomer before pushing it", "ours", 0, 30);
  num("first_push_start", 0.12,
      "m", "distance before the first newcomer's centre where the push with the fingers starts",
      "ours", 0.0, 0.3);
  text("drifting_object", "",
       "", "an object that moves on its own beside the gripper between frames (empty: none; a test device)",
       "ours");
  num("newcomer_x", 0.50, "m", "where the newcomer enters", "ours", 0.2, 0.8);
  num("newcomer_y", -0.10, "m", "where the newcomer enters", "ours", -0.5, 0.5);
  text("tool_grasp", "reflex",
       "", "how the tool is grasped: reflex ([A]'s EGAs on its primitives) or oracle (tool_grasp_x/z from its true "
       "pose)",
       "ours");
  e.params.back().choices = {"reflex", "oracle"};
  e.params.push_back({"tool_enters", ParamKind::Bool, true,
                      "", "the tool enters the scene at (tool_x, tool_y) after the first newcomer, and novelty finds "
                      "it (false: it lies where the scene put it, is not new, and only the oracle grasp takes it)",
                      "ours",
                      std::nullopt, std::nullopt, {}});
  num("tool_x", 0.42, "m", "where the tool enters", "ours", 0.2, 0.8);
  num("tool_y", 0.10, "m", "where the tool enters", "ours", -0.5, 0.5);
  integer("tool_grasp_attempts", 3, "", "reflex grasps tried on the tool", "ours", 0, 30);
  num("reflex_radius", 0.08,
      "m", "the reflex takes EGAs whose TCP lies this close (in the table plane) to the novel group's centre",
      "ours", 0.01, 0.5);
  integer("aarno_min_group_size", 10,
          "", "primitives a large group needs ('sufficiently large')",
          "[A] §8; value ours", 1, 1000);
  num("reflex_floor_clearance", 0.005,
      "m", "the reflex's region of interest starts this far above the floor (grasp_reflex: 10 mm; here 5 mm, above the "
      "floor's edges, measured within 4 mm, and below the 8 mm handle's, docs/embodiment.md)",
      "ours", -0.05, 0.1);
  num("finger_floor_clearance", 0.003,
      "m", "the reflex's grasps stop with the finger ends this far above the floor (the table plane the robot knows; "
      "negative: into it)",
      "ours", -0.05, 0.05);
  num("table_plane_margin", 0.005,
      "m", "primitives lower than this above the floor lie on the table plane, which the robot knows (not body, not "
      "novel)",
      "ours", 0.0, 0.05);
  // Oracle mode only. Across the spoon's flat handle next to the bowl: flat faces hold it
  // against turning about the grasp axis, which a point contact on the round
  // bowl does not (the spoon swung down and fell).
  num("tool_grasp_x", 0.02,
      "m", "the grasp along the tool's axis (the spoon's handle next to its bowl)",
      "ours", -0.2, 0.2);
  num("tool_grasp_z", 0.021,
      "m", "TCP height above the tool's frame (the finger ends 3 mm above the floor)",
      "ours", -0.1, 0.2);
  num("push_height", 0.02, "m", "height above the floor at which the tool's end pushes", "ours", 0.0, 0.2);
  num("push_start", 0.07, "m", "distance before the newcomer's centre where the push starts", "ours", 0.0, 0.3);
  num("push_length", 0.08, "m", "push length past that start", "ours", 0.0, 0.3);
  num("holding_speed_fraction", 0.15, "", "fraction of the joint speeds while the tool is held", "ours", 0.01, 1.0);
  num("novelty_max_height", 0.12,
      "m", "height above the floor up to which new primitives are looked for as new objects on the table (the arm "
      "rises above)",
      "ours", 0.01, 1.0);
  integer("novel_min_primitives", 10,
          "", "primitives a new group needs to count as a new object (process G)",
          "ours", 1, 1000);
  num("body_threshold", 0.6, "", "confidence from which a body-image point is body", "ours", 0.05, 1.0);
  num("gripper_reach", 0.06,
      "m", "distance from the TCP's axis beyond which a new body point at finger height is the tool's, not the "
      "gripper's",
      "ours", 0.0, 0.5);
  e.metrics = {
      {"body_points_learned", "", "body-image points at `body_threshold` confidence or more at the end of the learning phase ([G] §4.1, processes D and C)"},
      {"gripper_body_fraction", "", "share of the gripper's and wrist's primitives (truth: robot within 12 cm of the TCP) labelled body, last three learning frames"},
      {"false_body_fraction", "", "share of the primitives on the floor and the objects other than a held tool (truth) labelled body, all frames"},
      {"drifting_body_fraction", "", "share of `drifting_object`'s primitives labelled body while learning (a test device: moved beside the gripper every frame)"},
      {"drifting_primitives", "", "`drifting_object`'s primitives seen while learning"},
      {"tool_held", "", "1 when the grasp of the tool held (finger distance), else 0 (process F)"},
      {"first_grasp_success", "", "1 when the reflex grasped the first newcomer ([G] Fig. 4B)"},
      {"pushed_after_failed_grasp", "", "1 when the reflex grasp of the first newcomer failed and the push moved it more than 1 cm (processes F, E)"},
      {"tool_integrated_fraction_final", "", "share of the held tool's primitives labelled body in the last holding frame ([G] Fig. 4)"},
      {"tool_integrated_fraction_mean", "", "share of the held tool's primitives labelled body, mean over the holding frames"},
      {"tool_integration_time_s", "s", "simulated time from the grasp until half of the tool's primitives in a frame were body (-1: never)"},
      {"tool_push_success", "", "1 when the push with the held tool moved the newcomer more than 1 cm, the tool touched it and the gripper did not"},
      {"deintegration_time_s", "s", "simulated time from putting the tool down until no tool point was left in the body image (-1: never)"},
      {"released_by_boredom", "", "1 when boredom fired and the tool was put down"},
      {"bored_after_moves", "", "held moves until boredom fired (-1: never)"},
      {"moves_after_push_to_boredom", "", "held moves from the push until boredom fired (-1: never, or no push)"},
      {"holding_time_s", "s", "simulated time from the grasp until boredom fired (-1: never)"},
      {"tool_pushes", "", "pushes with the held tool"},
  };
  e.run_trial = run_temporary_embodiment;
  return e;
}

}  // namespace oac::experiments
