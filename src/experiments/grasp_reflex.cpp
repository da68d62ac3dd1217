// `grasp_reflex` ([A]; thesis [F] ch. 4, 5, 7): the early grasping reflex.
// Every exploration cycle the robot renders its stereo pair, builds the early
// cognitive vision representation (2D primitives, stereo, 3D contours), makes
// EGA hypotheses from pairs of co-planar, co-colour contours (or primitive
// pairs, [A]), ranks them and tries them through the same exploration cycle
// as random grasping. It knows nothing of the objects but what it perceived:
// the planner models each perceived contour primitive as a small cube
// (thesis Fig. 5.7) unless `scene_knowledge` says otherwise.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cstdio>
#include <string>

#include "experiments/experiments.hpp"
#include "experiments/grasp_params.hpp"
#include "scoring/object_truth.hpp"
#include "skills/session.hpp"
#include "skills/trial_rendering.hpp"
#include "grasp/ega.hpp"
#include "grasp/selection.hpp"
#include "render/stereo_renderer.hpp"
#include "vision/draw.hpp"
#include "vision/oracle_edges.hpp"
#include "vision/perceive.hpp"

namespace oac::experiments {

namespace {

// The reflex's grasp generation as this testbed runs it: [A]'s large groups
// need 5 primitives here, not the grouping's general 10 (our contours break
// at facet and shadow edges; 5 keeps an object's rim pieces).
grasp::EgaParams reflex_ega_defaults() {
  grasp::EgaParams ega;
  ega.aarno.grouping.min_large_group_size = 5;
  return ega;
}

// The parameters of a reflex run: the exploration group (the planner knows
// what the robot perceived), the perception, the EGA generation and the
// ranking.
struct GraspReflexParams {
  ExplorationParams exploring = perceiving_exploration_params();
  vision::PerceptionParams perception;
  grasp::EgaParams ega = reflex_ega_defaults();
  grasp::SelectionParams selection;
  std::string only_ega = "all";

  template <class Visitor>
  void visit(Visitor& v) {
    exploring.visit(v);
    v("perception", perception.mode,
      {.meaning = "stereo (the robot's own), oracle_depth (3D from the true depth buffer) or oracle_edges (3D "
                  "primitives sampled from the true object edges)",
       .source = "ours"},
      vision::kPerceptionModeNames);
    v("ega_definition", ega.definition,
      {.meaning = "popovic2008 (thesis §5.1, EGA1-4 from similar contours) or aarno2007 ([A] §5-8, EGA1-5)",
       .source = "thesis §5.1"},
      grasp::kEgaDefinitionNames);
    v("selection", selection.method,
      {.meaning = "verticality (the thesis's ranking) or diverse (verticality, near-duplicates of earlier ones "
                  "last)",
       .source = "thesis §7"},
      grasp::kSelectionMethodNames);
    v("orthogonality_c", ega.popovic.ega.orthogonality_c,
      {.meaning = "C of eq. 5.5, |Θ·D| < C for EGA1/2", .source = "thesis eq. 5.5; value ours (the thesis gives no C)",
       .min = 0.0, .max = 1.0});
    v("min_coplanarity", ega.popovic.similarity.min_coplanarity,
      {.meaning = "co-planarity threshold", .source = "ours (the source gives none)", .min = 0.0, .max = 1.0});
    v("min_cocolority", ega.popovic.similarity.min_cocolority,
      {.meaning = "co-colority threshold", .source = "ours (the source gives none)", .min = 0.0, .max = 1.0});
    v("min_similar_share", ega.popovic.similarity.min_similar_share,
      {.meaning = "N_s/N_t above which two contours are similar",
       .source = "thesis §4.4; value ours (\"a threshold value\")", .min = 0.0, .max = 1.0});
    v("aarno_relations", ega.aarno.combination,
      {.meaning = "aarno2007: relations a pair must fulfil (pl co-planarity, col co-colority)",
       .source = "[A] Table 1"},
      grasp::kRelationCombinationNames);
    v("aarno_grouping", ega.aarno.use_grouping, {.meaning = "aarno2007: use [A] §8's grouping", .source = "[A] §8"});
    v("aarno_min_group_size", ega.aarno.grouping.min_large_group_size,
      {.meaning = "aarno2007: primitives a large group needs to be kept (our contours break at facet and "
                  "shadow edges, 5 keeps an object's rim pieces)",
       .source = "ours ([A] §8: \"sufficiently large\", no number)", .min = 1.0, .max = 1000.0});
    v("only_ega", only_ega,
      {.meaning = "try only this EGA type's hypotheses (all are still generated and counted), to study one "
                  "type as [A] Figs. 8-9 do",
       .source = "ours"},
      {"all", "EGA1", "EGA2", "EGA3", "EGA4", "EGA5"});
  }

  // The generation's parameters: [A]'s relations between primitives take the
  // thresholds of the thesis's contour similarity (min_coplanarity,
  // min_cocolority), one pair for both definitions.
  grasp::EgaParams generation() const {
    grasp::EgaParams g = ega;
    g.aarno.relations.min_coplanarity = ega.popovic.similarity.min_coplanarity;
    g.aarno.relations.min_cocolority = ega.popovic.similarity.min_cocolority;
    return g;
  }
};

// What the first cycle saw: the scene before the robot touched it.
struct FirstLook {
  bool done = false;
  double primitives_2d = 0, primitives_3d = 0, contours = 0, similar_contour_pairs = 0;
  double hypotheses = 0, hypotheses_no_grouping = 0;
  double perception_ms = 0, hypotheses_ms = 0;
  grasp::AarnoCounts aarno_counts;  // [A] Table 2, every combination of relations
};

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

harness::TrialResult run_grasp_reflex(harness::TrialContext& ctx, const GraspReflexParams& p) {
  skills::RobotSession robot(ctx.stepper, robot::kHome);
  Rng sensor_noise(ctx.seed, "ft_noise");
  skills::ExplorationSettings settings = p.exploring.exploration;
  prepare_grasping(ctx, robot, p.exploring.setup, settings.attempt.detector, sensor_noise);

  const vision::PerceptionParams& perception = p.perception;
  const grasp::EgaParams ega = p.generation();
  const grasp::SelectionParams& selection = p.selection;
  const grasp::RegionOfInterest roi = ega.popovic.roi;
  const std::string& only_ega = p.only_ega;

  FirstLook first;
  std::vector<grasp::GraspHypothesis> cycle_hypotheses;
  std::vector<Eigen::Isometry3d> tried;
  vision::SceneRepresentation last_scene;
  render::StereoCalibration last_calib;
  cv::Mat last_left;
  std::vector<std::string> images;
  std::map<std::string, int> generated_by_type;

  skills::Strategy strategy;
  strategy.name = "reflex";
  strategy.perceive = [&](harness::TrialContext& c, int) {
    auto& renderer = skills::trial_renderer(c);
    const auto t0 = std::chrono::steady_clock::now();
    const render::StereoFrame frame = renderer.render(c.data);
    last_calib = renderer.calibration(c.data);
    vision::PerceptionTimings timings;
    last_scene = perception.mode == vision::PerceptionMode::oracle_edges
                     ? vision::oracle_edge_representation(c.model(), c.data, c.workcell.object_body, frame, last_calib)
                     : vision::perceive(frame, last_calib, perception, &timings);
    const auto t1 = std::chrono::steady_clock::now();
    const cv::Vec3d centre = last_calib.left.t_base_cam;
    auto generation = grasp::generate_egas(last_scene, Eigen::Vector3d(centre[0], centre[1], centre[2]), ega);
    const auto t2 = std::chrono::steady_clock::now();

    cycle_hypotheses.clear();
    for (const auto& h : generation.hypotheses) {
      ++generated_by_type[h.grasp.label];
      if (only_ega == "all" || h.grasp.label == only_ega) cycle_hypotheses.push_back(h.grasp);
    }
    // The exploration cycle takes hypotheses by decreasing score; encode the
    // chosen ranking (verticality, or the diversity-aware one) in the score.
    const auto order = grasp::rank_hypotheses(cycle_hypotheses, selection, tried);
    std::vector<grasp::GraspHypothesis> ranked;
    ranked.reserve(order.size());
    for (std::size_t r = 0; r < order.size(); ++r) {
      ranked.push_back(cycle_hypotheses[order[r]]);
      ranked.back().score = static_cast<double>(order.size() - r);
    }
    cycle_hypotheses = std::move(ranked);

    if (!first.done) {
      first.done = true;
      first.primitives_2d = static_cast<double>(last_scene.left.size());
      first.primitives_3d = static_cast<double>(last_scene.primitives.size());
      first.contours = static_cast<double>(last_scene.contours.size());
      first.similar_contour_pairs = generation.popovic_stats.similar_contour_pairs;
      first.hypotheses = static_cast<double>(generation.hypotheses.size());
      first.hypotheses_no_grouping = static_cast<double>(generation.hypotheses_no_grouping);
      first.perception_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
      first.hypotheses_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
      // aarno2007 counted them while generating; popovic2008 counts here (Table 2 columns for every scene).
      first.aarno_counts = ega.definition == grasp::EgaDefinition::aarno2007
                               ? generation.aarno_counts
                               : grasp::count_aarno_hypotheses(last_scene, ega.aarno);
    }
    if (!c.image_dir.empty()) last_left = frame.left.clone();

    // The planner's knowledge: every contour primitive in the region of
    // interest (outside it lie the robot's own arm and the background).
    return perceived_contour_points(last_scene, roi);
  };
  strategy.propose = [&](harness::TrialContext&, int, int batch) {
    // One ranked list per cycle: the representation gives what it gives.
    return batch == 0 ? cycle_hypotheses : std::vector<grasp::GraspHypothesis>{};
  };
  strategy.accepted = [&](harness::TrialContext& c, int cycle, const std::vector<grasp::GraspHypothesis>& chosen) {
    for (const auto& g : chosen) tried.push_back(g.tcp);
    if (c.image_dir.empty() || last_left.empty()) return;
    images.push_back(skills::save_trial_picture(c, skills::cycle_label(cycle, "reflex"), cycle_picture(last_left, last_scene, last_calib, chosen)));
  };

  const robot::CollisionWorld cell = cell_collision_world(ctx, p.exploring.setup);
  const auto before = scoring::object_heights(ctx.workcell, ctx.data);
  const auto result = skills::explore(ctx, robot, strategy, settings, cell, sensor_noise);

  harness::TrialResult r = exploration_trial_result(ctx, robot, result, before, images);
  r.metrics["primitives_2d"] = first.primitives_2d;
  r.metrics["primitives_3d"] = first.primitives_3d;
  r.metrics["contours"] = first.contours;
  r.metrics["similar_contour_pairs"] = first.similar_contour_pairs;
  r.metrics["hypotheses_first_cycle"] = first.hypotheses;
  r.metrics["hypotheses_no_grouping"] = first.hypotheses_no_grouping;
  r.metrics["wall_perception_ms"] = first.perception_ms;
  r.metrics["wall_hypotheses_ms"] = first.hypotheses_ms;
  for (const auto& [name, column] : aarno_count_columns())
    r.metrics[name] = static_cast<double>(first.aarno_counts.count(column.first, column.second));
  // Thesis Table 7.22: the EGA types of the successful grasps.
  for (int type = 1; type <= 5; ++type) r.metrics["successful_ega" + std::to_string(type)] = 0;
  for (const auto& a : result.attempts)
    if (a.outcome == "success" && a.label.rfind("EGA", 0) == 0) r.metrics["successful_ega" + a.label.substr(3)] += 1;
  r.details["generated_by_type"] = generated_by_type;
  return r;
}

}  // namespace

harness::Experiment grasp_reflex_experiment() {
  harness::Experiment e;
  e.name = "grasp_reflex";
  e.description =
      "The early grasping reflex: EGA hypotheses from the stereo pair's 3D contours, tried through the exploration cycle.";
  e.source = "[A] Aarno et al. 2007; thesis [F] ch. 4-5, §7.1-7.2, Tables 7.1-7.22";
  harness::set_params<GraspReflexParams>(e);
  e.metrics = exploration_metric_names();
  for (const harness::MetricDecl& m : std::vector<harness::MetricDecl>{
           {"primitives_2d", "", "2D primitives in the first cycle's left image, before the robot touched the scene (thesis §4.1)"},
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
           {"successful_ega5", "", "successful attempts with an EGA5 hypothesis (aarno2007 only: [A] §5)"}})
    e.metrics.push_back(m);
  for (const auto& [name, column] : aarno_count_columns())
    e.metrics.push_back({name, "", aarno_count_meaning(column.first, column.second)});
  e.run_trial = harness::with_params<GraspReflexParams>(run_grasp_reflex);
  e.default_camera = grasping_camera_rig();
  e.diagnose = diagnose_exploration_run;
  return e;
}

}  // namespace oac::experiments
