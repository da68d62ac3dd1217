#include "strategies/box_faces.hpp"

#include <algorithm>
#include <chrono>

#include "core/rng.hpp"
#include "strategies/builtin.hpp"
#include "strategies/cycle_views.hpp"

namespace oac::strategies {

StrategyInfo BoxFacesStrategy::info() const {
  return StrategyInfo{.name = "box_faces",
                      .version = "1",
                      .needs = {.oracle = p_.camera.input == CloudInput::camera_oracle},
                      .picture_kind = "boxes"};
}

void BoxFacesStrategy::begin_trial(const TrialStart& start) {
  start_ = start;
  first_ = {};
  last_seen_ = {};
  last_trees_.clear();
}

Proposal BoxFacesStrategy::propose(const Observation& obs) {
  if (obs.batch > 0) return {};
  const render::StereoFrame frame = obs.stereo_frame();
  last_seen_ = perceive_objects(frame, obs.calibration, p_.camera, start_.stream_seed(label_hash("support_plane")));
  const auto& clusters = last_seen_.scene.objects;
  const auto t0 = std::chrono::steady_clock::now();
  last_trees_.clear();
  std::vector<grasp::BoxFaceGrasp> all;
  grasp::BoxGraspCounts counts;
  std::size_t boxes = 0;
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    grasp::DecompositionParams d = p_.decomposition;
    d.mvbb.seed = start_.stream_seed(1000 * static_cast<std::uint64_t>(obs.cycle) + k);
    last_trees_.push_back(grasp::decompose(clusters[k], d));
    boxes += last_trees_.back().leaves().size();
    auto grasps = grasp::box_face_grasps(last_trees_.back(), last_seen_.scene.support.plane, p_.grasps, &counts, &clusters[k]);
    grasp::rank_box_grasps(grasps, last_trees_.back());
    for (auto& g : grasps) g.grasp.target_object = static_cast<int>(k);
    all.insert(all.end(), grasps.begin(), grasps.end());
  }
  // One list over all objects, by score (stable: ties keep cluster order, largest cluster first).
  std::stable_sort(all.begin(), all.end(),
                   [](const grasp::BoxFaceGrasp& a, const grasp::BoxFaceGrasp& b) { return a.grasp.score > b.grasp.score; });
  Proposal out;
  for (const auto& b : all) out.grasps.push_back(from_hypothesis(b.grasp));
  const double boxes_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  if (!first_.done) {
    first_.done = true;
    first_.cloud_points = static_cast<double>(last_seen_.cloud.points.size());
    first_.boxes = static_cast<double>(boxes);
    first_.hypotheses = static_cast<double>(out.grasps.size());
    first_.cloud_ms = last_seen_.cloud_ms;
    first_.segment_ms = last_seen_.segment_ms;
    first_.boxes_ms = boxes_ms;
    first_.counts = counts;
    first_.clusters = clusters;
    for (const auto& t : last_trees_) first_.roots.push_back(t.nodes.front().box);
  }
  // The planner's knowledge: the clusters' points, one per voxel.
  for (const auto& cloud : clusters) {
    out.perceived_objects.push_back(vision::voxel_downsample(cloud, p_.knowledge_voxel));
    out.perceived_points.insert(out.perceived_points.end(), out.perceived_objects.back().begin(),
                                out.perceived_objects.back().end());
  }
  return out;
}

cv::Mat BoxFacesStrategy::accepted(const Observation& obs, const std::vector<ProposedGrasp>& chosen) {
  if (last_seen_.left.empty()) return {};
  const std::vector<grasp::GraspHypothesis> hypotheses = to_hypotheses(chosen);
  cv::Mat img = cluster_picture(last_seen_.left, obs.calibration.left, last_seen_.scene.objects, last_trees_);
  draw_hypotheses(img, obs.calibration.left, hypotheses, {255, 255, 255});
  return img;
}

StrategyReport BoxFacesStrategy::end_trial() {
  StrategyReport r;
  r.metrics["cloud_points"] = first_.cloud_points;
  r.metrics["clusters"] = static_cast<double>(first_.clusters.size());
  r.metrics["boxes"] = first_.boxes;
  r.metrics["hypotheses_first_cycle"] = first_.hypotheses;
  r.metrics["faces"] = first_.counts.faces;
  r.metrics["faces_on_table"] = first_.counts.faces_on_table + first_.counts.faces_into_table;
  r.metrics["faces_touching_box"] = first_.counts.faces_touching_box;
  r.metrics["closings_too_wide"] = first_.counts.too_wide;
  r.metrics["fingers_below_table"] = first_.counts.fingers_below_table;
  r.metrics["fingers_in_object"] = first_.counts.fingers_in_object;
  r.metrics["wall_cloud_ms"] = first_.cloud_ms;
  r.metrics["wall_segment_ms"] = first_.segment_ms;
  r.metrics["wall_boxes_ms"] = first_.boxes_ms;
  return r;
}

std::vector<harness::MetricDecl> box_faces_metric_decls() {
  return {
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
      {"wall_boxes_ms", "ms", "wall time of the first cycle's decompositions and grasps (machine-dependent)"}};
}

StrategyEntry box_faces_strategy_entry() {
  StrategyEntry e = entry_with_params<BoxFacesStrategyParams>(
      "box_faces",
      "Box-face grasps for the PG70 on the box decomposition of the dense-stereo clusters; the clusters' points, per "
      "object, as the planner's knowledge.",
      "[C] Huebner et al. 2008, §III, §IV-B (box grasps), Fig. 5(j) (stereo input); adapted to the PG70 on the RX60 "
      "(docs/boxes.md)",
      [](const BoxFacesStrategyParams& p, const StrategySetup&) { return std::make_unique<BoxFacesStrategy>(p); });
  e.metrics = box_faces_metric_decls();
  return e;
}

}  // namespace oac::strategies
