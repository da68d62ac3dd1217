// `mvbb_decomposition` ([C] Huebner et al., §III and Table I): one model's
// point cloud wrapped in an approximate minimum-volume bounding box and split
// into boxes while the gain Θ* stays below t. With `input: model` geometry
// only: no physics and no images; the trials of a run differ only in the
// MVBB's sampling seed. With `input: camera` (or `camera_oracle`) the clouds
// come from the workcell's cameras ([C] Fig. 5(j)): the scene settles, the
// stereo pair is rendered, dense stereo (or the true depth buffer), the
// support plane removed, one cloud per cluster decomposed, and the clusters
// scored against the true objects (scoring only).
#include <opencv2/imgcodecs.hpp>

#include <array>
#include <chrono>
#include <cstdio>

#include "experiments/camera_objects.hpp"
#include "skills/grasp_exploration.hpp"
#include "experiments/experiments.hpp"
#include "skills/session.hpp"
#include "skills/trial_rendering.hpp"
#include "grasp/box_decomposition.hpp"
#include "grasp/point_cloud.hpp"
#include "harness/typed_params.hpp"
#include "render/stereo_renderer.hpp"

namespace oac::experiments {

namespace {

// Where the decomposed points come from: the named model, or the scene's
// objects through the camera path (dense stereo, or the true depth buffer).
enum class DecompositionInput { model, camera, camera_oracle };
constexpr std::array<Choice<DecompositionInput>, 3> kDecompositionInputNames{
    {{"model", DecompositionInput::model},
     {"camera", DecompositionInput::camera},
     {"camera_oracle", DecompositionInput::camera_oracle}}};

struct MvbbDecompositionParams {
  std::string model = "bunny00";
  grasp::DecompositionParams decomposition;  // its seed is set per trial and per cluster
  DecompositionInput input = DecompositionInput::model;
  strategies::CameraPathSettings camera;                 // its input follows `input`: camera_path()
  std::size_t object_samples = 2000;

  template <class Visitor>
  void visit(Visitor& v) {
    v("model", model,
      {.meaning = "CGAL sample mesh (vertices), assimp's duck, or our mug / can / box / phone / laptop "
                  "(surface samples)",
       .source = "ours"},
      grasp::reference_model_names());
    v("gain", decomposition.gain_threshold,
      {.meaning = "t of [C] eq. 2: a split is kept while Θ* < t", .source = "[C] Table I: 0.90, 0.94, 0.98",
       .min = 0.0, .max = 1.0});
    v("grid_cells", decomposition.cells_along_longest_edge,
      {.meaning = "grid cells along a box's longest edge for the split measures", .source = "ours", .min = 2.0,
       .max = 1024.0});
    v("min_points", decomposition.min_points,
      {.meaning = "a child box with fewer points is dropped as noise", .source = "ours", .min = 1.0,
       .max = 100000.0});
    v("mvbb_grid", decomposition.mvbb.grid_size,
      {.meaning = "grid parameter of the MVBB approximation", .source = "[C] §IV-A", .min = 1.0, .max = 10.0});
    v("mvbb_sample", decomposition.mvbb.sample_size,
      {.meaning = "points sampled for the MVBB approximation", .source = "[C] §IV-A", .min = 10.0,
       .max = 100000.0});
    v("input", input,
      {.meaning = "model (the named model's points), camera (the scene's objects through dense stereo, the "
                  "table removed, clustered: [C] Fig. 5(j)) or camera_oracle (the same from the true depth buffer)",
       .source = "ours"},
      kDecompositionInputNames);
    camera.visit(v);
    v("object_samples", object_samples,
      {.meaning = "surface samples of the mug, can, box, phone and laptop models", .source = "ours", .min = 100.0,
       .max = 1000000.0});
  }

  // The camera path's own checks, when the cloud comes from the camera.
  void check(std::vector<harness::ParamProblem>& problems) const {
    if (input != DecompositionInput::model) camera_path().check(problems);
  }

  // The camera path with the cloud `input` names (camera input only).
  strategies::CameraPathSettings camera_path() const {
    strategies::CameraPathSettings c = camera;
    c.input = input == DecompositionInput::camera ? strategies::CloudInput::camera : strategies::CloudInput::camera_oracle;
    return c;
  }
};

// The decomposition with the MVBB's sampling seed.
grasp::DecompositionParams seeded(grasp::DecompositionParams d, std::uint64_t seed) {
  d.mvbb.seed = seed;
  return d;
}

harness::TrialResult run_camera_decomposition(harness::TrialContext& ctx, const MvbbDecompositionParams& p);

harness::TrialResult run_mvbb_decomposition(harness::TrialContext& ctx, const MvbbDecompositionParams& p) {
  if (p.input != DecompositionInput::model) return run_camera_decomposition(ctx, p);
  const std::string& name = p.model;
  const auto models = grasp::reference_models({name}, p.object_samples, ctx.seed);
  if (models.empty())
    throw std::runtime_error("model '" + name + "' is not installed (tools/setup.sh installs libcgal-dev and assimp-testmodels)");
  const grasp::PointCloud& points = models.front().points;

  const grasp::DecompositionParams d = seeded(p.decomposition, ctx.seed);
  const auto t0 = std::chrono::steady_clock::now();
  const grasp::BoxTree tree = grasp::decompose(points, d);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  harness::TrialResult r;
  const auto leaves = tree.leaves();
  r.metrics["points"] = static_cast<double>(points.size());
  r.metrics["boxes"] = static_cast<double>(leaves.size());
  r.metrics["decompose_ms"] = ms;  // wall time: the one metric that differs between runs
  r.metrics["volume_ratio"] = tree.leaf_volume() / tree.nodes.front().box.volume();
  r.metrics["points_outside"] = static_cast<double>(grasp::points_outside(tree, points));
  r.metrics["noise_points"] = static_cast<double>(tree.noise_points());
  r.metrics["root_volume"] = tree.nodes.front().box.volume();  // in the model's units cubed (m^3 for ours)
  nlohmann::json boxes = nlohmann::json::array();
  for (int leaf : leaves) {
    const auto& b = tree.nodes[static_cast<std::size_t>(leaf)].box;
    boxes.push_back({{"centre", {b.center.x(), b.center.y(), b.center.z()}},
                     {"half_extents", {b.half_extents.x(), b.half_extents.y(), b.half_extents.z()}},
                     {"points", tree.nodes[static_cast<std::size_t>(leaf)].points.size()}});
  }
  r.details["leaves"] = boxes;
  return r;
}

harness::TrialResult run_camera_decomposition(harness::TrialContext& ctx, const MvbbDecompositionParams& p) {
  const strategies::CameraPathSettings settings = p.camera_path();
  skills::RobotSession robot(ctx.stepper, robot::kHome);
  skills::settle_scene(ctx, robot);
  mj_forward(ctx.model(), ctx.data);
  const strategies::CameraObjects seen = perceive_objects(ctx, settings);
  const auto& clusters = seen.scene.objects;

  std::vector<grasp::BoxTree> trees;
  std::vector<grasp::OrientedBox> roots;
  double ms = 0, leaf_volume = 0, root_volume = 0;
  std::size_t boxes = 0, outside = 0, noise = 0, points = 0;
  nlohmann::json per_cluster = nlohmann::json::array();
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    const auto t0 = std::chrono::steady_clock::now();
    trees.push_back(grasp::decompose(clusters[c], seeded(p.decomposition, stream_seed(ctx.seed, c))));
    ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const auto& tree = trees.back();
    roots.push_back(tree.nodes.front().box);
    const auto leaves = tree.leaves();
    boxes += leaves.size();
    outside += grasp::points_outside(tree, clusters[c]);
    noise += tree.noise_points();
    points += clusters[c].size();
    leaf_volume += tree.leaf_volume();
    root_volume += tree.nodes.front().box.volume();
    nlohmann::json lv = nlohmann::json::array();
    for (int leaf : leaves) lv.push_back(strategies::box_json(tree.nodes[static_cast<std::size_t>(leaf)].box));
    per_cluster.push_back({{"points", clusters[c].size()}, {"boxes", leaves.size()},
                           {"volume_ratio", tree.leaf_volume() / tree.nodes.front().box.volume()},
                           {"root", strategies::box_json(tree.nodes.front().box)}, {"leaves", lv}});
  }
  // Scoring only: the true objects, now.
  const auto truth = true_objects(ctx);
  const SceneScore score = score_clusters(clusters, roots, truth, settings.segmentation.workspace);
  for (std::size_t c = 0; c < per_cluster.size(); ++c) per_cluster[c]["truth"] = score.to_json()["clusters"][c];

  harness::TrialResult r;
  r.metrics["cloud_points"] = static_cast<double>(seen.cloud.points.size());
  r.metrics["valid_pixels"] = seen.cloud.valid_fraction;
  r.metrics["plane_rms_mm"] = seen.scene.support.rms * 1e3;
  // The fitted plane against the true floor under the workspace centre (scoring).
  const Eigen::Vector3d below(0.5, 0.0, sim::CellLayout::floor_z);
  r.metrics["plane_height_error_mm"] = seen.scene.support.plane.signed_distance(below) * 1e3;
  r.metrics["plane_tilt_deg"] = std::acos(std::clamp(seen.scene.support.plane.normal.z(), -1.0, 1.0)) * 180 / M_PI;
  r.metrics["clusters"] = static_cast<double>(clusters.size());
  r.metrics["objects_truth"] = score.objects;
  r.metrics["objects_found"] = score.objects_found;
  r.metrics["cluster_count_error"] = static_cast<double>(clusters.size()) - score.objects;
  r.metrics["split_objects"] = score.split_objects;
  r.metrics["merged_clusters"] = score.merged_clusters;
  r.metrics["spurious_clusters"] = score.spurious_clusters;
  double centre_error = 0, surface = 0;
  int matched = 0;
  for (const auto& cs : score.clusters)
    if (cs.object >= 0) centre_error += cs.centre_error, surface += cs.distance_to_surface, ++matched;
  if (matched > 0) {
    r.metrics["centre_error_mm"] = 1e3 * centre_error / matched;
    r.metrics["surface_distance_mm"] = 1e3 * surface / matched;
  }
  r.metrics["points"] = static_cast<double>(points);
  r.metrics["boxes"] = static_cast<double>(boxes);
  r.metrics["decompose_ms"] = ms;
  r.metrics["cloud_ms"] = seen.cloud_ms;
  r.metrics["segment_ms"] = seen.segment_ms;
  r.metrics["volume_ratio"] = root_volume > 0 ? leaf_volume / root_volume : 0;
  r.metrics["points_outside"] = static_cast<double>(outside);
  r.metrics["noise_points"] = static_cast<double>(noise);
  r.metrics["root_volume"] = root_volume;
  r.details["clusters"] = per_cluster;
  r.details["score"] = score.to_json();
  r.details["input"] = choice_name(kDecompositionInputNames, p.input);
  if (!ctx.image_dir.empty()) {
    r.images.push_back(skills::save_trial_picture(
        ctx, "clusters", strategies::cluster_picture(seen.left, skills::trial_renderer(ctx).calibration(ctx.data).left, clusters, trees)));
  }
  return r;
}

}  // namespace

harness::Experiment mvbb_decomposition_experiment() {
  harness::Experiment e;
  e.name = "mvbb_decomposition";
  e.description = "A model's points in an approximate MVBB, split into boxes while the gain stays below t ([C]).";
  e.source = "[C] Huebner et al. 2008, §III, Table I";
  harness::set_params<MvbbDecompositionParams>(e);
  e.metrics = {
      {"points", "", "points decomposed: the model's (input model), or all clusters' (camera) ([C] Table I: #points)"},
      {"boxes", "", "leaf boxes of the decomposition, summed over the clusters with camera input ([C] Table I: #boxes)"},
      {"decompose_ms", "ms", "wall time of the decomposition, machine-dependent ([C] Table I: sec)"},
      {"volume_ratio", "", "the leaf boxes' summed volume over the root MVBB's (camera: both summed over the clusters): how much tighter the split fits"},
      {"points_outside", "", "points outside their node's box, summed over the tree: 0 by construction, a check"},
      {"noise_points", "", "points of child boxes dropped as noise (fewer than `min_points`)"},
      {"root_volume", "m^3", "volume of the root MVBB ([C] §III-A), summed over the clusters with camera input; a published mesh's in its own units cubed"},
      // camera input only
      {"cloud_points", "", "points of the dense cloud (camera input)"},
      {"valid_pixels", "", "share of the pixels that gave a 3D point: a disparity, or a depth sample under camera_oracle (camera input)"},
      {"plane_rms_mm", "mm", "RMS distance of the support plane's inliers from the refined plane (camera input)"},
      {"plane_height_error_mm", "mm", "signed distance of the true floor under the workspace centre from the fitted plane (camera input, scoring)"},
      {"plane_tilt_deg", "deg", "angle of the fitted plane's normal from the vertical (camera input)"},
      {"clusters", "", "object clusters found above the support plane (camera input)"},
      {"objects_truth", "", "true objects with their centre in the workspace (camera input, truth)"},
      {"objects_found", "", "true objects that got at least one cluster (camera input, scoring)"},
      {"cluster_count_error", "", "clusters minus objects_truth: positive for split or spurious clusters (camera input)"},
      {"split_objects", "", "true objects with more than one cluster (camera input, scoring)"},
      {"merged_clusters", "", "clusters holding points of two or more objects, more than 10 % each (camera input, scoring)"},
      {"spurious_clusters", "", "clusters with fewer than half their points within 2 cm of an object (camera input, scoring)"},
      {"centre_error_mm", "mm", "mean distance of a matched cluster's root box centre from its object's centre (camera input, scoring)"},
      {"surface_distance_mm", "mm", "mean over the matched clusters of their points' median distance to the object's true surface (camera input, scoring)"},
      {"cloud_ms", "ms", "wall time of the dense cloud, machine-dependent (camera input)"},
      {"segment_ms", "ms", "wall time of the plane fit and clustering, machine-dependent (camera input)"},
  };
  e.run_trial = harness::with_params<MvbbDecompositionParams>(run_mvbb_decomposition);
  return e;
}

}  // namespace oac::experiments
