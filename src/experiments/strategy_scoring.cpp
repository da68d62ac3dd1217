#include "experiments/strategy_scoring.hpp"

#include <algorithm>

#include "core/numeric.hpp"

namespace oac::experiments {

namespace {

Eigen::Vector3d to_eigen(const cv::Vec3d& v) { return {v[0], v[1], v[2]}; }

nlohmann::json first_look_json(const std::vector<scoring::TrueCircle>& truth_circles,
                               const std::vector<scoring::CircleEstimate>& estimates, const scoring::CircleScore& score) {
  nlohmann::json truth = nlohmann::json::array(), detections = nlohmann::json::array();
  for (std::size_t i = 0; i < truth_circles.size(); ++i) {
    const auto& t = truth_circles[i];
    nlohmann::json j = {{"object", t.object},
                        {"circle", t.name},
                        {"brim", t.brim},
                        {"centre_m", {t.centre.x(), t.centre.y(), t.centre.z()}},
                        {"normal", {t.normal.x(), t.normal.y(), t.normal.z()}},
                        {"outer_radius_m", t.outer_radius},
                        {"inner_radius_m", t.inner_radius},
                        {"tilt_deg", t.tilt_deg},
                        {"visible_fraction", t.visible_fraction},
                        {"detection", score.detection_of_truth[i]}};
    truth.push_back(j);
  }
  for (std::size_t i = 0; i < estimates.size(); ++i) {
    const auto& e = estimates[i];
    const auto& m = score.detections[i];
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

}  // namespace

skills::CycleScorer CircleFirstLookScorer::scorer() {
  return [this](harness::TrialContext& ctx, int cycle, const render::StereoFrame& frame,
                const render::StereoCalibration& calib) {
    if (cycle != 0 || taken_) return;
    taken_ = true;
    truth_ = scoring::true_circles(ctx.workcell, ctx.data, calib, frame.left_depth);
  };
}

void CircleFirstLookScorer::score(const strategies::CircleBrimStrategy& strategy, const skills::ExplorationResult& result,
                                  harness::TrialResult& r) const {
  std::vector<scoring::CircleEstimate> estimates;
  for (const auto& d : strategy.first_circles())
    estimates.push_back({to_eigen(d.circle.centre), to_eigen(d.circle.normal), d.circle.radius});
  const scoring::CircleScore s = scoring::score_circles(truth_, estimates, scoring::CircleMatchParams{});
  r.metrics["true_brims"] = s.visible_brims;
  r.metrics["brims_detected"] = s.detected_brims;
  if (s.visible_brims > 0) r.metrics["circle_recall"] = static_cast<double>(s.detected_brims) / s.visible_brims;
  r.metrics["false_circles"] = s.false_circles;
  r.metrics["duplicate_circles"] = s.duplicates;
  std::vector<double> centre, radius, normal;
  for (std::size_t ti = 0; ti < truth_.size(); ++ti) {
    const int di = s.detection_of_truth[ti];
    if (di < 0 || !truth_[ti].brim) continue;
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
  for (const auto& t : truth_)
    if (t.brim) max_tilt = std::max(max_tilt, t.tilt_deg);
  r.metrics["max_brim_tilt_deg"] = max_tilt;
  int brim_attempts = 0, brim_successes = 0, touch_stops = 0;
  for (const auto& a : result.attempts)
    if (a.label == "brim") {
      ++brim_attempts;
      brim_successes += a.outcome == "success";
      touch_stops += a.stopped_at_touch;
    }
  r.metrics["brim_touch_stops"] = touch_stops;
  if (brim_attempts > 0) r.metrics["brim_success_rate"] = static_cast<double>(brim_successes) / brim_attempts;
  r.details["first_look"] = first_look_json(truth_, estimates, s);
  if (r.details.contains("strategy_details") && r.details["strategy_details"].contains("circle_stages"))
    r.details["circle_stages"] = r.details["strategy_details"]["circle_stages"];
}

std::vector<harness::MetricDecl> circle_scoring_metric_decls() {
  return {
      {"true_brims", "", "brims the left camera sees at least 80 % of in the first cycle (truth, scoring only)"},
      {"brims_detected", "", "of those, brims a detected circle matched (within 20 mm, 12 mm of radius, 20 deg)"},
      {"circle_recall", "", "brims_detected over true_brims: the share of visible brims found; none without a visible brim"},
      {"false_circles", "", "first-cycle detections matching no true circle of any kind"},
      {"duplicate_circles", "", "first-cycle detections of a true circle another detection already matched (e.g. a rim's inner face)"},
      {"center_error_mm", "mm", "median centre error of the matched brims"},
      {"radius_error_mm", "mm", "median radius error of the matched brims, to the nearer of the rim's outer and inner face"},
      {"normal_error_deg", "deg", "median angle between a matched brim's detected and true normal (a normal and its opposite alike)"},
      {"max_brim_tilt_deg", "deg", "largest tilt of a true brim's normal from the vertical in the first cycle"},
      {"brim_success_rate", "", "share of the brim grasp attempts ([B] §3.2) that were successful; none without one"},
      {"brim_touch_stops", "", "brim grasp attempts whose approach a touch at the F/T sensor stopped (`brim_touch`)"}};
}

skills::CycleScorer BoxClusterScorer::scorer() {
  return [this](harness::TrialContext& ctx, int cycle, const render::StereoFrame&, const render::StereoCalibration&) {
    if (cycle != 0 || taken_) return;
    taken_ = true;
    truth_ = true_objects(ctx);
  };
}

void BoxClusterScorer::score(const strategies::BoxFacesStrategy& strategy, const skills::ExplorationResult& result,
                             harness::TrialResult& r) const {
  r.metrics["success_rate"] =
      result.attempts.empty() ? 0.0 : r.metrics["successful"] / static_cast<double>(result.attempts.size());
  const SceneScore score = score_clusters(strategy.first_clusters(), strategy.first_root_boxes(), truth_, workspace_);
  r.metrics["objects_truth"] = score.objects;
  r.metrics["objects_found"] = score.objects_found;
  r.metrics["cluster_count_error"] = static_cast<double>(strategy.first_clusters().size()) - score.objects;
  double centre_error = 0;
  int matched = 0;
  for (const auto& cs : score.clusters)
    if (cs.object >= 0) centre_error += cs.centre_error, ++matched;
  if (matched > 0) r.metrics["centre_error_mm"] = 1e3 * centre_error / matched;
  r.details["first_look"] = score.to_json();
}

ScoringBeside::ScoringBeside(const strategies::Strategy& strategy)
    : circles_(dynamic_cast<const strategies::CircleBrimStrategy*>(&strategy)),
      boxes_(dynamic_cast<const strategies::BoxFacesStrategy*>(&strategy)) {
  if (boxes_) box_scorer_.emplace(boxes_->params().camera.segmentation.workspace);
}

skills::CycleScorer ScoringBeside::scorer() {
  if (circles_) return circle_scorer_.scorer();
  if (box_scorer_) return box_scorer_->scorer();
  return {};
}

void ScoringBeside::score(const skills::ExplorationResult& result, harness::TrialResult& r) const {
  if (circles_) circle_scorer_.score(*circles_, result, r);
  if (boxes_) box_scorer_->score(*boxes_, result, r);
}

std::vector<harness::MetricDecl> box_scoring_metric_decls() {
  return {{"objects_truth", "", "true objects with their centre in the workspace (truth, scoring only)"},
          {"objects_found", "", "true objects that got at least one cluster (scoring only)"},
          {"cluster_count_error", "", "clusters minus objects_truth: positive for split or spurious clusters"},
          {"centre_error_mm", "mm", "mean distance of a matched cluster's root box centre from its object's centre (scoring only)"}};
}

}  // namespace oac::experiments
