// `box_grasp` ([C] §IV-B on the robot; issue 6 "On the robot"): box-face
// grasps with the RX60 and the PG70 on objects seen through the dense-stereo
// camera path. Every exploration cycle the robot renders its stereo pair,
// builds the dense cloud (StereoSGBM; the true depth buffer under
// `input: camera_oracle`), fits and removes the support plane, clusters the
// rest per object, decomposes each cluster into boxes (fit-and-split, [C]
// §III), makes parallel-gripper grasps on the graspable faces of the leaf
// boxes, ranks them and tries them through the same exploration cycle, grasp
// attempt and outcome classes as the reflex and random grasping. The planner
// knows of the objects only what the cameras gave: the clusters' points,
// one per 1 cm voxel, as small cubes (SceneKnowledge::perceived); a grasp is
// checked against the other objects' points, not its own target's.
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <cstdio>

#include "experiments/camera_objects.hpp"
#include "experiments/experiments.hpp"
#include "experiments/grasp_params.hpp"
#include "scoring/object_truth.hpp"
#include "skills/session.hpp"
#include "skills/trial_rendering.hpp"
#include "grasp/box_grasps.hpp"
#include "render/stereo_renderer.hpp"

namespace oac::experiments {

namespace {

// The decomposition of box_grasp: [C] Table I's middle gain, t = 0.94.
grasp::DecompositionParams box_grasp_decomposition_defaults() {
  grasp::DecompositionParams d;
  d.gain_threshold = 0.94;
  return d;
}

// The parameters of a box run: the exploration group (the planner knows the
// clusters' points), the camera path, the decomposition of [C] §III and the
// box-face grasps for the PG70.
struct BoxGraspExperimentParams {
  ExplorationParams exploring = perceiving_exploration_params();
  CameraPathSettings camera;
  grasp::DecompositionParams decomposition = box_grasp_decomposition_defaults();
  grasp::BoxGraspParams grasps;
  double knowledge_voxel = 0.01;  // m

  template <class Visitor>
  void visit(Visitor& v) {
    exploring.visit(v);
    v("input", camera.input,
      {.meaning = "camera (dense stereo on the rendered pair) or camera_oracle (the true depth buffer)",
       .source = "ours"},
      kCloudInputNames);
    camera.visit(v);
    v("gain", decomposition.gain_threshold,
      {.meaning = "t of [C] eq. 2 for the decomposition", .source = "[C] Table I (its middle value)", .min = 0.0,
       .max = 1.0});
    v("min_points", decomposition.min_points,
      {.meaning = "a child box with fewer points is dropped as noise", .source = "ours", .min = 1.0,
       .max = 100000.0});
    v("opening_margin", grasps.opening_margin,
      {.unit = "m", .meaning = "box width + this must fit the 68 mm opening", .source = "ours", .min = 0.0,
       .max = 0.06});
    v("tip_depth_share", grasps.tip_depth_share,
      {.meaning = "finger ends this share of the box depth past the face", .source = "ours", .min = 0.05,
       .max = 1.0});
    v("max_tip_depth", grasps.max_tip_depth,
      {.unit = "m", .meaning = "how far at most the finger ends reach past the face", .source = "ours",
       .min = 0.005, .max = 0.06});
    v("knowledge_voxel", knowledge_voxel,
      {.unit = "m", .meaning = "the planner gets one cluster point per voxel of this edge", .source = "ours",
       .min = 0.002, .max = 0.1});
  }

  void check(std::vector<harness::ParamProblem>& problems) const { camera.check(problems); }
};

struct FirstLook {
  bool done = false;
  double cloud_points = 0, clusters = 0, boxes = 0, hypotheses = 0, cloud_ms = 0, segment_ms = 0, boxes_ms = 0;
  grasp::BoxGraspCounts counts;
  SceneScore score;
};

harness::TrialResult run_box_grasp(harness::TrialContext& ctx, const BoxGraspExperimentParams& p) {
  skills::RobotSession robot(ctx.stepper, robot::kHome);
  Rng sensor_noise(ctx.seed, "ft_noise");
  skills::ExplorationSettings settings = p.exploring.exploration;
  prepare_grasping(ctx, robot, p.exploring.setup, settings.attempt.detector, sensor_noise);

  const CameraPathSettings& camera = p.camera;
  const grasp::DecompositionParams& decomposition = p.decomposition;
  const grasp::BoxGraspParams& box_params = p.grasps;
  const double knowledge_voxel = p.knowledge_voxel;

  FirstLook first;
  std::vector<grasp::GraspHypothesis> cycle_hypotheses;
  CameraObjects last_seen;
  std::vector<grasp::BoxTree> last_trees;
  std::vector<std::string> images;
  std::vector<std::vector<Eigen::Vector3d>> known_per_object;

  skills::Strategy strategy;
  strategy.name = "box";
  strategy.perceive = [&](harness::TrialContext& c, int cycle) {
    mj_forward(c.model(), c.data);
    last_seen = perceive_objects(c, camera);
    const auto& clusters = last_seen.scene.objects;
    const auto t0 = std::chrono::steady_clock::now();
    last_trees.clear();
    std::vector<grasp::BoxFaceGrasp> all;
    grasp::BoxGraspCounts counts;
    std::size_t boxes = 0;
    for (std::size_t k = 0; k < clusters.size(); ++k) {
      grasp::DecompositionParams d = decomposition;
      d.mvbb.seed = stream_seed(c.seed, 1000 * static_cast<std::uint64_t>(cycle) + k);
      last_trees.push_back(grasp::decompose(clusters[k], d));
      boxes += last_trees.back().leaves().size();
      auto grasps = grasp::box_face_grasps(last_trees.back(), last_seen.scene.support.plane, box_params, &counts, &clusters[k]);
      grasp::rank_box_grasps(grasps, last_trees.back());
      for (auto& g : grasps) g.grasp.target_object = static_cast<int>(k);
      all.insert(all.end(), grasps.begin(), grasps.end());
    }
    // One list over all objects, by score (stable: ties keep cluster order, largest cluster first).
    std::stable_sort(all.begin(), all.end(),
                     [](const grasp::BoxFaceGrasp& a, const grasp::BoxFaceGrasp& b) { return a.grasp.score > b.grasp.score; });
    cycle_hypotheses.clear();
    for (const auto& b : all) cycle_hypotheses.push_back(b.grasp);
    const double boxes_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

    if (!first.done) {
      first.done = true;
      first.cloud_points = static_cast<double>(last_seen.cloud.points.size());
      first.clusters = static_cast<double>(clusters.size());
      first.boxes = static_cast<double>(boxes);
      first.hypotheses = static_cast<double>(cycle_hypotheses.size());
      first.cloud_ms = last_seen.cloud_ms;
      first.segment_ms = last_seen.segment_ms;
      first.boxes_ms = boxes_ms;
      first.counts = counts;
      // Scoring only: the clusters of the untouched scene against the true objects.
      std::vector<grasp::OrientedBox> roots;
      for (const auto& t : last_trees) roots.push_back(t.nodes.front().box);
      first.score = score_clusters(clusters, roots, true_objects(c), camera.segmentation.workspace);
    }
    // The planner's knowledge: the clusters' points, one per voxel.
    std::vector<Eigen::Vector3d> known;
    known_per_object.clear();
    for (const auto& cloud : clusters) {
      known_per_object.push_back(vision::voxel_downsample(cloud, knowledge_voxel));
      known.insert(known.end(), known_per_object.back().begin(), known_per_object.back().end());
    }
    return known;
  };
  strategy.perceived_objects = [&] { return known_per_object; };
  strategy.propose = [&](harness::TrialContext&, int, int batch) {
    return batch == 0 ? cycle_hypotheses : std::vector<grasp::GraspHypothesis>{};
  };
  strategy.accepted = [&](harness::TrialContext& c, int cycle, const std::vector<grasp::GraspHypothesis>& chosen) {
    if (c.image_dir.empty() || last_seen.left.empty()) return;
    const auto cam = skills::trial_renderer(c).calibration(c.data).left;
    cv::Mat img = cluster_picture(last_seen.left, cam, last_seen.scene.objects, last_trees);
    draw_hypotheses(img, cam, chosen, {255, 255, 255});
    images.push_back(skills::save_trial_picture(c, skills::cycle_label(cycle, "boxes"), img));
  };

  const robot::CollisionWorld cell = cell_collision_world(ctx, p.exploring.setup);
  const auto before = scoring::object_heights(ctx.workcell, ctx.data);
  const auto result = skills::explore(ctx, robot, strategy, settings, cell, sensor_noise);

  harness::TrialResult r = exploration_trial_result(ctx, robot, result, before, images);
  r.metrics["success_rate"] = result.attempts.empty() ? 0.0 : r.metrics["successful"] / static_cast<double>(result.attempts.size());
  r.metrics["cloud_points"] = first.cloud_points;
  r.metrics["clusters"] = first.clusters;
  r.metrics["boxes"] = first.boxes;
  r.metrics["hypotheses_first_cycle"] = first.hypotheses;
  r.metrics["faces"] = first.counts.faces;
  r.metrics["faces_on_table"] = first.counts.faces_on_table + first.counts.faces_into_table;
  r.metrics["faces_touching_box"] = first.counts.faces_touching_box;
  r.metrics["closings_too_wide"] = first.counts.too_wide;
  r.metrics["fingers_below_table"] = first.counts.fingers_below_table;
  r.metrics["fingers_in_object"] = first.counts.fingers_in_object;
  r.metrics["wall_cloud_ms"] = first.cloud_ms;
  r.metrics["wall_segment_ms"] = first.segment_ms;
  r.metrics["wall_boxes_ms"] = first.boxes_ms;
  r.metrics["objects_truth"] = first.score.objects;
  r.metrics["objects_found"] = first.score.objects_found;
  r.metrics["cluster_count_error"] = first.clusters - first.score.objects;
  double centre_error = 0;
  int matched = 0;
  for (const auto& cs : first.score.clusters)
    if (cs.object >= 0) centre_error += cs.centre_error, ++matched;
  if (matched > 0) r.metrics["centre_error_mm"] = 1e3 * centre_error / matched;
  r.details["first_look"] = first.score.to_json();
  return r;
}

}  // namespace

harness::Experiment box_grasp_experiment() {
  harness::Experiment e;
  e.name = "box_grasp";
  e.description =
      "Box-face grasps with the PG70 on the box decomposition of dense-stereo clusters, tried through the exploration cycle.";
  e.source = "[C] Huebner et al. 2008, §III, §IV-B (box grasps), Fig. 5(j) (stereo input); adapted to the PG70 on the RX60 (docs/boxes.md)";
  harness::set_params<BoxGraspExperimentParams>(e);
  e.metrics = exploration_metric_names();
  for (const harness::MetricDecl& m : std::vector<harness::MetricDecl>{
           {"success_rate", "", "share of the executed attempts that were successful (0 without attempts)"},
           {"cloud_points", "", "points of the first cycle's dense cloud (before the support plane is removed)"},
           {"clusters", "", "object clusters the first cycle found above the support plane"},
           {"boxes", "", "leaf boxes of the first cycle's decompositions, all clusters ([C] §III)"},
           {"hypotheses_first_cycle", "", "box-face grasps offered in the first cycle ([C] §IV-B, for the PG70)"},
           {"faces", "", "box faces considered in the first cycle (6 per leaf box, and the root's when it was split)"},
           {"faces_on_table", "", "of those, faces facing into or lying on the fitted table: ungraspable ([C] §IV-B)"},
           {"faces_touching_box", "", "of those, faces against another leaf box: occluded ([C] §IV-B)"},
           {"closings_too_wide", "", "closing directions of the remaining faces whose box width plus `opening_margin` exceeds the 68 mm opening"},
           {"fingers_below_table", "", "closings left out because a finger would end below the table's clearance"},
           {"fingers_in_object", "", "closings left out because the open fingers would start inside the object's cloud"},
           {"wall_cloud_ms", "ms", "wall time of the first cycle's dense cloud (machine-dependent)"},
           {"wall_segment_ms", "ms", "wall time of the first cycle's plane fit and clustering (machine-dependent)"},
           {"wall_boxes_ms", "ms", "wall time of the first cycle's decompositions and grasps (machine-dependent)"},
           {"objects_truth", "", "true objects with their centre in the workspace (truth, scoring only)"},
           {"objects_found", "", "true objects that got at least one cluster (scoring only)"},
           {"cluster_count_error", "", "clusters minus objects_truth: positive for split or spurious clusters"},
           {"centre_error_mm", "mm", "mean distance of a matched cluster's root box centre from its object's centre (scoring only)"}})
    e.metrics.push_back(m);
  e.run_trial = harness::with_params<BoxGraspExperimentParams>(run_box_grasp);
  e.default_camera = grasping_camera_rig();
  e.diagnose = diagnose_exploration_run;
  return e;
}

}  // namespace oac::experiments
