// `circle_grasp` ([B], Başeski et al.; deliverable §3.1): 3D circles from the
// stereo pair and the brim grasp. Every exploration cycle the robot renders
// its stereo pair, builds the early cognitive vision representation, detects
// 3D circles (vision/circles.hpp) and offers brim grasps on them (grasp/
// brim.hpp) to the same exploration cycle as the reflex and random grasping.
// The first look is scored against the scene's true circles (scoring only).
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>

#include "core/numeric.hpp"
#include "scoring/circle_scoring.hpp"
#include "experiments/experiments.hpp"
#include "experiments/grasp_params.hpp"
#include "scoring/object_truth.hpp"
#include "skills/session.hpp"
#include "skills/trial_rendering.hpp"
#include "grasp/brim.hpp"
#include "grasp/ega.hpp"
#include "render/stereo_renderer.hpp"
#include "vision/circles.hpp"
#include "vision/draw.hpp"
#include "vision/perceive.hpp"

namespace oac::experiments {

namespace {

// The two perception modes the circle detector runs on (it needs the 2D
// primitives of the left image, which oracle_edges has none of).
constexpr std::array<Choice<vision::PerceptionMode>, 2> kCirclePerceptionModes{
    {{"stereo", vision::PerceptionMode::stereo}, {"oracle_depth", vision::PerceptionMode::oracle_depth}}};

// The parameters of a circle run: the exploration group (the planner knows
// what the robot perceived), the perception, [B]'s circle detection and the
// brim grasp with its approach until touch.
struct CircleGraspParams {
  ExplorationParams exploring = perceiving_exploration_params();
  vision::PerceptionParams perception;
  vision::CircleParams circles;
  double alpha2_deg = 10.0;  // α2 as a scenario gives it; circles.significance.max_angle is in rad
  grasp::BrimParams brim;
  bool brim_touch = true;

  template <class Visitor>
  void visit(Visitor& v) {
    exploring.visit(v);
    v("perception", perception.mode,
      {.meaning = "stereo (the robot's own) or oracle_depth (3D from the true depth buffer)", .source = "ours"},
      kCirclePerceptionModes);
    v("alpha1_px", circles.significance.max_distance_px,
      {.unit = "px", .meaning = "α1 of [B] eq. (2): a supporting primitive's distance to the ellipse",
       .source = "[B] eq. (2); value ours ([B] names no value)", .min = 0.1, .max = 10.0});
    v("alpha2_deg", alpha2_deg,
      {.unit = "deg", .meaning = "α2 of [B] eq. (3): its orientation against the ellipse's tangent",
       .source = "[B] eq. (3); value ours ([B] names no value)", .min = 0.5, .max = 45.0});
    v("alpha3", circles.min_significance,
      {.meaning = "α3 of [B] §2.2: the covered share of the perimeter a true ellipse needs",
       .source = "[B] §2.2; value ours ([B] names no value)", .min = 0.05, .max = 1.0});
    v("min_projected_significance", circles.min_projected_significance,
      {.meaning = "[B] §2.4: the projected 3D circle's significance a group's best needs to be kept",
       .source = "ours, measured: docs/circles.md ([B] gives none)", .min = 0.0, .max = 1.0});
    v("merge_distance_px", circles.merge_distance_px,
      {.meaning = "[B] §2.1: contours are merged when their closest end points are this close",
       .source = "ours: 3 primitive spacings", .min = 1.0, .max = 100.0});
    v("brim_depth", brim.depth,
      {.unit = "m", .meaning = "h of [B] eq. (6): the finger ends this far below the brim", .source = "[B] eq. (6)",
       .min = 0.0, .max = 0.06});
    v("brim_touch", brim_touch,
      {.meaning = "the approach stops where the wrist F/T sensor first feels a touch (a closed lid, a bottom "
                  "nearer than h) and the grasp is made there; false: always h",
       .source = "ours ([B] §3.2 leaves h to \"the requirements of the scene\")"});
    v("brim_touch_force", exploring.exploration.attempt.touch_force,
      {.unit = "N", .meaning = "|F_d| on the straight approach that counts as a touch",
       .source = "ours: 1/5 of L_force", .min = 0.5, .max = 15.0});
    v("brim_touch_torque", exploring.exploration.attempt.touch_torque,
      {.unit = "N m", .meaning = "|T_d| that counts as a touch", .source = "ours: 1/5 of L_torque", .min = 0.02,
       .max = 0.5});
    v("brim_touch_backoff", exploring.exploration.attempt.touch_backoff,
      {.unit = "m", .meaning = "the fingers back off this far from where the touch stopped them", .source = "ours",
       .min = 0.0, .max = 0.01});
    v("brim_samples", brim.samples,
      {.meaning = "t sampled around each circle (the manifold of eq. 6)", .source = "ours", .min = 1.0, .max = 72.0});
  }

  // The detection's parameters, with α2 in rad.
  vision::CircleParams circle_detection() const {
    vision::CircleParams c = circles;
    c.significance.max_angle = alpha2_deg * CV_PI / 180.0;
    return c;
  }
};

Eigen::Vector3d to_eigen(const cv::Vec3d& v) { return {v[0], v[1], v[2]}; }

// What the first cycle saw, scored against the scene's true circles.
struct FirstLook {
  bool done = false;
  std::vector<scoring::TrueCircle> truth;
  std::vector<scoring::CircleEstimate> estimates;
  scoring::CircleScore score;
  double circles_ms = 0, perception_ms = 0;
  vision::CircleTimings timings;
  std::size_t primitives_2d = 0, primitives_3d = 0;
};

nlohmann::json first_look_json(const FirstLook& f) {
  nlohmann::json truth = nlohmann::json::array(), detections = nlohmann::json::array();
  for (std::size_t i = 0; i < f.truth.size(); ++i) {
    const auto& t = f.truth[i];
    nlohmann::json j = {{"object", t.object},
                        {"circle", t.name},
                        {"brim", t.brim},
                        {"centre_m", {t.centre.x(), t.centre.y(), t.centre.z()}},
                        {"normal", {t.normal.x(), t.normal.y(), t.normal.z()}},
                        {"outer_radius_m", t.outer_radius},
                        {"inner_radius_m", t.inner_radius},
                        {"tilt_deg", t.tilt_deg},
                        {"visible_fraction", t.visible_fraction},
                        {"detection", f.score.detection_of_truth[i]}};
    truth.push_back(j);
  }
  for (std::size_t i = 0; i < f.estimates.size(); ++i) {
    const auto& e = f.estimates[i];
    const auto& m = f.score.detections[i];
    nlohmann::json j = {{"centre_m", {e.centre.x(), e.centre.y(), e.centre.z()}},
                        {"normal", {e.normal.x(), e.normal.y(), e.normal.z()}},
                        {"radius_m", e.radius},
                        {"truth", m.truth}};
    if (m.truth >= 0) {
      j["center_error_mm"] = 1000 * m.centre_error;
      j["radius_error_mm"] = 1000 * m.radius_error;
      j["normal_error_deg"] = m.normal_error_deg;
    }
    detections.push_back(j);
  }
  return {{"true_circles", truth}, {"detections", detections}};
}

harness::TrialResult run_circle_grasp(harness::TrialContext& ctx, const CircleGraspParams& p) {
  skills::RobotSession robot(ctx.stepper, robot::kHome);
  Rng sensor_noise(ctx.seed, "ft_noise");
  skills::ExplorationSettings settings = p.exploring.exploration;
  prepare_grasping(ctx, robot, p.exploring.setup, settings.attempt.detector, sensor_noise);

  const vision::PerceptionParams& perception = p.perception;
  const vision::CircleParams circles = p.circle_detection();
  const grasp::BrimParams& brim = p.brim;
  const bool brim_touch = p.brim_touch;
  scoring::CircleMatchParams matching;
  const grasp::RegionOfInterest roi;

  FirstLook first;
  std::vector<grasp::GraspHypothesis> cycle_hypotheses;
  std::vector<vision::DetectedCircle> last_circles;
  render::StereoCalibration last_calib;
  cv::Mat last_left;
  std::vector<std::string> images;
  int circles_detected_total = 0;

  skills::Strategy strategy;
  strategy.name = "circle_brim";
  strategy.perceive = [&](harness::TrialContext& c, int) {
    auto& renderer = skills::trial_renderer(c);
    const auto t0 = std::chrono::steady_clock::now();
    const render::StereoFrame frame = renderer.render(c.data);
    last_calib = renderer.calibration(c.data);
    const auto scene = vision::perceive(frame, last_calib, perception);
    const auto t1 = std::chrono::steady_clock::now();
    vision::CircleTimings timings;
    last_circles = vision::detect_circles(scene, last_calib, circles, &timings);
    const auto t2 = std::chrono::steady_clock::now();
    circles_detected_total += static_cast<int>(last_circles.size());

    // Brim grasps on every circle: the standard t of each circle (most
    // significant first), then the next t of each, and so on; planning
    // skips the unreachable and colliding ones (the paper's "standard t
    // unless it collides").
    cycle_hypotheses.clear();
    const double n_circles = static_cast<double>(last_circles.size());
    for (std::size_t i = 0; i < last_circles.size(); ++i) {
      grasp::BrimCircle b;
      b.centre = to_eigen(last_circles[i].circle.centre);
      b.normal = to_eigen(last_circles[i].circle.normal);
      b.radius = last_circles[i].circle.radius;
      if (!roi.contains(b.centre)) continue;
      auto grasps = grasp::brim_grasps(b, Eigen::Vector3d::Zero(), brim);
      for (std::size_t k = 0; k < grasps.size(); ++k) {
        grasps[k].score = -(static_cast<double>(k) * n_circles + static_cast<double>(i));
        grasps[k].approach_until_touch = brim_touch;
        cycle_hypotheses.push_back(grasps[k]);
      }
    }
    std::stable_sort(cycle_hypotheses.begin(), cycle_hypotheses.end(),
                     [](const auto& a, const auto& b) { return a.score > b.score; });

    if (!first.done) {
      first.done = true;
      first.truth = scoring::true_circles(c.workcell, c.data, last_calib, frame.left_depth);
      for (const auto& d : last_circles)
        first.estimates.push_back({to_eigen(d.circle.centre), to_eigen(d.circle.normal), d.circle.radius});
      first.score = scoring::score_circles(first.truth, first.estimates, matching);
      first.perception_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
      first.circles_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
      first.timings = timings;
      first.primitives_2d = scene.left.size();
      first.primitives_3d = scene.primitives.size();
    }
    if (!c.image_dir.empty()) last_left = frame.left.clone();

    // The planner's knowledge, as the reflex's: the perceived contour
    // primitives inside the region of interest, as small cubes.
    return perceived_contour_points(scene, roi);
  };
  strategy.propose = [&](harness::TrialContext&, int, int batch) {
    return batch == 0 ? cycle_hypotheses : std::vector<grasp::GraspHypothesis>{};
  };
  strategy.accepted = [&](harness::TrialContext& c, int cycle, const std::vector<grasp::GraspHypothesis>& chosen) {
    if (c.image_dir.empty() || last_left.empty()) return;
    cv::Mat img = last_left.clone();
    vision::draw_circles(img, last_circles, last_calib);
    draw_hypotheses(img, last_calib.left, chosen, {80, 255, 80});
    images.push_back(skills::save_trial_picture(c, skills::cycle_label(cycle, "circles"), img));
  };

  const robot::CollisionWorld cell = cell_collision_world(ctx, p.exploring.setup);
  const auto before = scoring::object_heights(ctx.workcell, ctx.data);
  const auto result = skills::explore(ctx, robot, strategy, settings, cell, sensor_noise);

  harness::TrialResult r = exploration_trial_result(ctx, robot, result, before, images);
  const auto& s = first.score;
  r.metrics["true_brims"] = s.visible_brims;
  r.metrics["brims_detected"] = s.detected_brims;
  if (s.visible_brims > 0) r.metrics["circle_recall"] = static_cast<double>(s.detected_brims) / s.visible_brims;
  r.metrics["false_circles"] = s.false_circles;
  r.metrics["duplicate_circles"] = s.duplicates;
  r.metrics["circles_detected"] = static_cast<double>(first.estimates.size());
  std::vector<double> centre, radius, normal;
  for (std::size_t ti = 0; ti < first.truth.size(); ++ti) {
    const int di = s.detection_of_truth[ti];
    if (di < 0 || !first.truth[ti].brim) continue;
    centre.push_back(1000 * s.detections[static_cast<std::size_t>(di)].centre_error);
    radius.push_back(1000 * s.detections[static_cast<std::size_t>(di)].radius_error);
    normal.push_back(s.detections[static_cast<std::size_t>(di)].normal_error_deg);
  }
  if (!centre.empty()) {
    r.metrics["center_error_mm"] = median(centre);
    r.metrics["radius_error_mm"] = median(radius);
    r.metrics["normal_error_deg"] = median(normal);
  }
  double max_tilt = 0;
  for (const auto& t : first.truth)
    if (t.brim) max_tilt = std::max(max_tilt, t.tilt_deg);
  r.metrics["max_brim_tilt_deg"] = max_tilt;
  r.metrics["primitives_2d"] = static_cast<double>(first.primitives_2d);
  r.metrics["primitives_3d"] = static_cast<double>(first.primitives_3d);
  r.metrics["wall_perception_ms"] = first.perception_ms;
  r.metrics["wall_circles_ms"] = first.circles_ms;
  int brim_attempts = 0, brim_successes = 0, touch_stops = 0;
  for (const auto& a : result.attempts)
    if (a.label == "brim") {
      ++brim_attempts;
      brim_successes += a.outcome == "success";
      touch_stops += a.stopped_at_touch;
    }
  r.metrics["brim_touch_stops"] = touch_stops;
  if (brim_attempts > 0) r.metrics["brim_success_rate"] = static_cast<double>(brim_successes) / brim_attempts;
  r.details["first_look"] = first_look_json(first);
  r.details["circle_stages"] = {{"contours", first.timings.contours}, {"merged", first.timings.merged},
                                {"fitted", first.timings.fitted},     {"verified", first.timings.verified},
                                {"with_3d", first.timings.with_3d},   {"groups", first.timings.groups}};
  return r;
}

}  // namespace

harness::Experiment circle_grasp_experiment() {
  harness::Experiment e;
  e.name = "circle_grasp";
  e.description = "3D circles from the stereo pair ([B]) and brim grasps on them, tried through the exploration cycle.";
  e.source = "[B] Başeski et al. 2008, §2-3; deliverable §3.1";
  harness::set_params<CircleGraspParams>(e);
  e.metrics = exploration_metric_names();
  for (const harness::MetricDecl& m : std::vector<harness::MetricDecl>{
           {"true_brims", "", "brims the left camera sees at least 80 % of in the first cycle (truth, scoring only)"},
           {"brims_detected", "", "of those, brims a detected circle matched (within 20 mm, 12 mm of radius, 20 deg)"},
           {"circle_recall", "", "brims_detected over true_brims: the share of visible brims found; none without a visible brim"},
           {"false_circles", "", "first-cycle detections matching no true circle of any kind"},
           {"duplicate_circles", "", "first-cycle detections of a true circle another detection already matched (e.g. a rim's inner face)"},
           {"circles_detected", "", "3D circles detected in the first cycle ([B] §2)"},
           {"center_error_mm", "mm", "median centre error of the matched brims"},
           {"radius_error_mm", "mm", "median radius error of the matched brims, to the nearer of the rim's outer and inner face"},
           {"normal_error_deg", "deg", "median angle between a matched brim's detected and true normal (a normal and its opposite alike)"},
           {"max_brim_tilt_deg", "deg", "largest tilt of a true brim's normal from the vertical in the first cycle"},
           {"primitives_2d", "", "2D primitives in the first cycle's left image"},
           {"primitives_3d", "", "3D primitives reconstructed from the first cycle's stereo pair"},
           {"wall_perception_ms", "ms", "wall time of the first cycle's rendering and perception (machine-dependent)"},
           {"wall_circles_ms", "ms", "wall time of the first cycle's circle detection (machine-dependent)"},
           {"brim_success_rate", "", "share of the brim grasp attempts ([B] §3.2) that were successful; none without one"},
           {"brim_touch_stops", "", "brim grasp attempts whose approach a touch at the F/T sensor stopped (`brim_touch`)"}})
    e.metrics.push_back(m);
  e.run_trial = harness::with_params<CircleGraspParams>(run_circle_grasp);
  e.default_camera = grasping_camera_rig();
  e.diagnose = diagnose_exploration_run;
  return e;
}

}  // namespace oac::experiments
