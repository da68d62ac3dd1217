#include "strategies/reflex.hpp"

#include <opencv2/imgproc.hpp>

#include <chrono>

#include "strategies/builtin.hpp"
#include "strategies/cycle_views.hpp"
#include "vision/draw.hpp"
#include "vision/oracle_edges.hpp"

namespace oac::strategies {

namespace {

// [A] Table 2's columns as metric names.
const std::vector<std::pair<std::string, std::pair<bool, grasp::RelationCombination>>>& aarno_count_columns() {
  static const std::vector<std::pair<std::string, std::pair<bool, grasp::RelationCombination>>> columns = {
      {"aarno_count_no_grouping", {false, {false, false}}}, {"aarno_count_pl", {false, {true, false}}},
      {"aarno_count_col", {false, {false, true}}},          {"aarno_count_pl_col", {false, {true, true}}},
      {"aarno_count_gr", {true, {false, false}}},           {"aarno_count_gr_pl", {true, {true, false}}},
      {"aarno_count_gr_col", {true, {false, true}}},        {"aarno_count_gr_pl_col", {true, {true, true}}}};
  return columns;
}

// What a column of aarno_count_columns() counts, as its metric's meaning.
std::string aarno_count_meaning(bool grouped, grasp::RelationCombination relations) {
  std::string column = grouped ? "gr" : "(no gr)";
  if (relations.coplanarity) column += "+pl";
  if (relations.cocolority) column += "+col";
  const char* pairs = relations.coplanarity && relations.cocolority ? "co-planar and co-colour pairs only"
                      : relations.coplanarity                      ? "co-planar pairs only"
                      : relations.cocolority                       ? "co-colour pairs only"
                                                                   : "no relation required";
  return "[A] Table 2, column " + column + ": hypotheses of [A]'s EGAs (8 per pair) from the first cycle's primitives, " +
         (grouped ? "one relating pair per pair of [A] §8's large groups" : "every primitive pair (no grouping)") + ", " +
         pairs + "; counted under either ega_definition";
}

// The cycle's picture, as the thesis's WandererX figures: the left image with
// the primitives, the 3D contours (projected) and the chosen grasps.
cv::Mat cycle_picture(const cv::Mat& left_bgr, const vision::SceneRepresentation& scene,
                      const render::StereoCalibration& calib, const std::vector<grasp::GraspHypothesis>& chosen) {
  cv::Mat img = vision::draw_primitives(left_bgr, scene.left);
  static const cv::Scalar palette[] = {{255, 80, 80}, {80, 255, 80}, {80, 80, 255}, {255, 255, 0}, {255, 0, 255},
                                       {0, 255, 255}, {255, 160, 0}, {160, 0, 255}};
  int k = 0;
  for (const auto& c : scene.contours) {
    std::vector<cv::Point2d> pts;
    for (int i : c.primitives) pts.push_back(project_or_nan(calib.left, scene.primitives[i].position));
    vision::draw_contour(img, pts, palette[k++ % 8]);
  }
  draw_hypotheses(img, calib.left, chosen, {255, 255, 255});
  return img;
}

}  // namespace

ReflexStrategy::ReflexStrategy(ReflexStrategyParams p) : p_(std::move(p)), ega_(p_.generation()) {}

StrategyInfo ReflexStrategy::info() const {
  // The perception modes other than stereo read the true depth buffer or the true edges.
  return StrategyInfo{
      .name = "reflex", .version = "1", .needs = {.oracle = p_.perception.mode != vision::PerceptionMode::stereo},
                      .picture_kind = ""};
}

void ReflexStrategy::begin_trial(const TrialStart&) {
  first_ = {};
  cycle_.clear();
  tried_.clear();
  last_scene_ = {};
  generated_by_type_.clear();
  successful_by_type_.clear();
}

Proposal ReflexStrategy::propose(const Observation& obs) {
  // One ranked list per cycle: the representation gives what it gives.
  if (obs.batch > 0) return {};
  const auto t0 = std::chrono::steady_clock::now();
  const render::StereoFrame frame = obs.stereo_frame();
  vision::PerceptionTimings timings;
  last_scene_ = p_.perception.mode == vision::PerceptionMode::oracle_edges
                    ? vision::oracle_edge_representation(obs.oracle->model, obs.oracle->data, obs.oracle->object_body,
                                                         frame, obs.calibration)
                    : vision::perceive(frame, obs.calibration, p_.perception, &timings);
  const auto t1 = std::chrono::steady_clock::now();
  const cv::Vec3d centre = obs.calibration.left.t_base_cam;
  auto generation = grasp::generate_egas(last_scene_, Eigen::Vector3d(centre[0], centre[1], centre[2]), ega_);
  const auto t2 = std::chrono::steady_clock::now();

  std::vector<grasp::GraspHypothesis> hypotheses;
  for (const auto& h : generation.hypotheses) {
    ++generated_by_type_[h.grasp.label];
    if (p_.only_ega == "all" || h.grasp.label == p_.only_ega) hypotheses.push_back(h.grasp);
  }
  // The chosen ranking (verticality, or the diversity-aware one); the
  // proposal's order is the rank, its score the rank from the bottom.
  const auto order = grasp::rank_hypotheses(hypotheses, p_.selection, tried_);
  Proposal out;
  out.grasps.reserve(order.size());
  for (std::size_t r = 0; r < order.size(); ++r) {
    out.grasps.push_back(from_hypothesis(hypotheses[order[r]]));
    out.grasps.back().score = static_cast<double>(order.size() - r);
  }

  if (!first_.done) {
    first_.done = true;
    first_.primitives_2d = static_cast<double>(last_scene_.left.size());
    first_.primitives_3d = static_cast<double>(last_scene_.primitives.size());
    first_.contours = static_cast<double>(last_scene_.contours.size());
    first_.similar_contour_pairs = generation.popovic_stats.similar_contour_pairs;
    first_.hypotheses = static_cast<double>(generation.hypotheses.size());
    first_.hypotheses_no_grouping = static_cast<double>(generation.hypotheses_no_grouping);
    first_.perception_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    first_.hypotheses_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
    // aarno2007 counted them while generating; popovic2008 counts here (Table 2 columns for every scene).
    first_.aarno_counts = ega_.definition == grasp::EgaDefinition::aarno2007
                              ? generation.aarno_counts
                              : grasp::count_aarno_hypotheses(last_scene_, ega_.aarno);
  }
  // The planner's knowledge: every contour primitive in the region of
  // interest (outside it lie the robot's own arm and the background).
  out.perceived_points = perceived_contour_points(last_scene_, ega_.popovic.roi);
  return out;
}

cv::Mat ReflexStrategy::accepted(const Observation& obs, const std::vector<ProposedGrasp>& chosen) {
  for (const auto& g : chosen) tried_.push_back(g.tcp);
  if (obs.left.empty()) return {};
  return cycle_picture(obs.left, last_scene_, obs.calibration, to_hypotheses(chosen));
}

void ReflexStrategy::outcome(const AttemptFeedback& f) {
  if (f.outcome == "success") ++successful_by_type_[f.label];
}

StrategyReport ReflexStrategy::end_trial() {
  StrategyReport r;
  r.metrics["primitives_2d"] = first_.primitives_2d;
  r.metrics["primitives_3d"] = first_.primitives_3d;
  r.metrics["contours"] = first_.contours;
  r.metrics["similar_contour_pairs"] = first_.similar_contour_pairs;
  r.metrics["hypotheses_first_cycle"] = first_.hypotheses;
  r.metrics["hypotheses_no_grouping"] = first_.hypotheses_no_grouping;
  r.metrics["wall_perception_ms"] = first_.perception_ms;
  r.metrics["wall_hypotheses_ms"] = first_.hypotheses_ms;
  for (const auto& [name, column] : aarno_count_columns())
    r.metrics[name] = static_cast<double>(first_.aarno_counts.count(column.first, column.second));
  // Thesis Table 7.22: the EGA types of the successful grasps.
  for (int type = 1; type <= 5; ++type)
    r.metrics["successful_ega" + std::to_string(type)] = successful_by_type_["EGA" + std::to_string(type)];
  r.details["generated_by_type"] = generated_by_type_;
  return r;
}

std::vector<harness::MetricDecl> reflex_metric_decls() {
  std::vector<harness::MetricDecl> metrics{{"primitives_2d", "", "2D primitives in the first cycle's left image, before the robot touched the scene (thesis §4.1)"},
           {"primitives_3d", "", "3D primitives reconstructed from the first cycle's stereo pair"},
           {"contours", "", "3D contours (three or more primitives) of the first cycle (thesis Table 7.3: number of contours)"},
           {"similar_contour_pairs", "", "pairs of similar contours of the first cycle, popovic2008 only (thesis §4.4; Table 7.3: similar contours pairs)"},
           {"hypotheses_first_cycle", "", "EGA hypotheses of every type generated in the first cycle (thesis Table 7.1: number of GHs)"},
           {"hypotheses_no_grouping", "", "aarno2007: the first cycle's hypotheses without [A] §8's grouping for the same relations; popovic2008: hypotheses_first_cycle"},
           {"wall_perception_ms", "ms", "wall time of the first cycle's rendering and perception (machine-dependent)"},
           {"wall_hypotheses_ms", "ms", "wall time of the first cycle's hypothesis generation (machine-dependent)"},
           {"successful_ega1", "", "successful attempts with an EGA1 hypothesis (thesis Table 7.22)"},
           {"successful_ega2", "", "successful attempts with an EGA2 hypothesis (thesis Table 7.22)"},
           {"successful_ega3", "", "successful attempts with an EGA3 hypothesis (thesis Table 7.22)"},
           {"successful_ega4", "", "successful attempts with an EGA4 hypothesis (thesis Table 7.22)"},
           {"successful_ega5", "", "successful attempts with an EGA5 hypothesis (aarno2007 only: [A] §5)"}};
  for (const auto& [name, column] : aarno_count_columns())
    metrics.push_back({name, "", aarno_count_meaning(column.first, column.second)});
  return metrics;
}

StrategyEntry reflex_strategy_entry() {
  StrategyEntry e = entry_with_params<ReflexStrategyParams>(
      "reflex",
      "The early grasping reflex: EGA hypotheses from the stereo pair's 3D contours (either EGA definition, either "
      "ranking), the perceived contour primitives as the planner's knowledge.",
      "[A] Aarno et al. 2007; thesis [F] ch. 4-5, §7.1-7.2, Tables 7.1-7.22",
      [](const ReflexStrategyParams& p, const StrategySetup&) { return std::make_unique<ReflexStrategy>(p); });
  e.metrics = reflex_metric_decls();
  return e;
}

}  // namespace oac::strategies
