#include "strategies/circle_brim.hpp"

#include <algorithm>
#include <chrono>

#include "strategies/builtin.hpp"
#include "strategies/cycle_views.hpp"
#include "vision/draw.hpp"

namespace oac::strategies {

namespace {

Eigen::Vector3d to_eigen(const cv::Vec3d& v) { return {v[0], v[1], v[2]}; }

}  // namespace

StrategyInfo CircleBrimStrategy::info() const {
  // oracle_depth reads the true depth buffer.
  return StrategyInfo{.name = "circle_brim",
                      .version = "1",
                      .needs = {.oracle = p_.perception.mode != vision::PerceptionMode::stereo},
                      .picture_kind = "circles"};
}

void CircleBrimStrategy::begin_trial(const TrialStart&) {
  first_ = {};
  last_circles_.clear();
}

Proposal CircleBrimStrategy::propose(const Observation& obs) {
  if (obs.batch > 0) return {};
  const grasp::RegionOfInterest roi;
  const render::StereoFrame frame = obs.stereo_frame();
  const auto t0 = std::chrono::steady_clock::now();
  const auto scene = vision::perceive(frame, obs.calibration, p_.perception);
  const auto t1 = std::chrono::steady_clock::now();
  vision::CircleTimings timings;
  last_circles_ = vision::detect_circles(scene, obs.calibration, circles_, &timings);
  const auto t2 = std::chrono::steady_clock::now();

  // Brim grasps on every circle: the standard t of each circle (most
  // significant first), then the next t of each, and so on; planning skips
  // the unreachable and colliding ones (the paper's "standard t unless it
  // collides").
  std::vector<grasp::GraspHypothesis> hypotheses;
  const double n_circles = static_cast<double>(last_circles_.size());
  for (std::size_t i = 0; i < last_circles_.size(); ++i) {
    grasp::BrimCircle b;
    b.centre = to_eigen(last_circles_[i].circle.centre);
    b.normal = to_eigen(last_circles_[i].circle.normal);
    b.radius = last_circles_[i].circle.radius;
    if (!roi.contains(b.centre)) continue;
    auto grasps = grasp::brim_grasps(b, Eigen::Vector3d::Zero(), p_.brim);
    for (std::size_t k = 0; k < grasps.size(); ++k) {
      grasps[k].score = -(static_cast<double>(k) * n_circles + static_cast<double>(i));
      grasps[k].approach_until_touch = p_.brim_touch;
      hypotheses.push_back(grasps[k]);
    }
  }
  std::stable_sort(hypotheses.begin(), hypotheses.end(), [](const auto& a, const auto& b) { return a.score > b.score; });

  if (!first_.done) {
    first_.done = true;
    first_.circles = last_circles_;
    first_.perception_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    first_.circles_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
    first_.timings = timings;
    first_.primitives_2d = scene.left.size();
    first_.primitives_3d = scene.primitives.size();
  }
  Proposal out;
  for (const auto& h : hypotheses) out.grasps.push_back(from_hypothesis(h));
  // The planner's knowledge, as the reflex's: the perceived contour
  // primitives inside the region of interest, as small cubes.
  out.perceived_points = perceived_contour_points(scene, roi);
  return out;
}

cv::Mat CircleBrimStrategy::accepted(const Observation& obs, const std::vector<ProposedGrasp>& chosen) {
  if (obs.left.empty()) return {};
  const std::vector<grasp::GraspHypothesis> hypotheses = to_hypotheses(chosen);
  cv::Mat img = obs.left.clone();
  vision::draw_circles(img, last_circles_, obs.calibration);
  draw_hypotheses(img, obs.calibration.left, hypotheses, {80, 255, 80});
  return img;
}

StrategyReport CircleBrimStrategy::end_trial() {
  StrategyReport r;
  r.metrics["circles_detected"] = static_cast<double>(first_.circles.size());
  r.metrics["primitives_2d"] = static_cast<double>(first_.primitives_2d);
  r.metrics["primitives_3d"] = static_cast<double>(first_.primitives_3d);
  r.metrics["wall_perception_ms"] = first_.perception_ms;
  r.metrics["wall_circles_ms"] = first_.circles_ms;
  r.details["circle_stages"] = {{"contours", first_.timings.contours}, {"merged", first_.timings.merged},
                                {"fitted", first_.timings.fitted},     {"verified", first_.timings.verified},
                                {"with_3d", first_.timings.with_3d},   {"groups", first_.timings.groups}};
  return r;
}

std::vector<harness::MetricDecl> circle_brim_metric_decls() {
  return {{"circles_detected", "", "3D circles detected in the first cycle ([B] §2)"},
          {"primitives_2d", "", "2D primitives in the first cycle's left image"},
          {"primitives_3d", "", "3D primitives reconstructed from the first cycle's stereo pair"},
          {"wall_perception_ms", "ms", "wall time of the first cycle's perception (machine-dependent)"},
          {"wall_circles_ms", "ms", "wall time of the first cycle's circle detection (machine-dependent)"}};
}

StrategyEntry circle_brim_strategy_entry() {
  StrategyEntry e = entry_with_params<CircleBrimStrategyParams>(
      "circle_brim",
      "3D circles from the stereo pair ([B]) and brim grasps on them, the perceived contour primitives as the "
      "planner's knowledge.",
      "[B] Başeski et al. 2008, §2-3; deliverable §3.1",
      [](const CircleBrimStrategyParams& p, const StrategySetup&) { return std::make_unique<CircleBrimStrategy>(p); });
  e.metrics = circle_brim_metric_decls();
  return e;
}

}  // namespace oac::strategies
