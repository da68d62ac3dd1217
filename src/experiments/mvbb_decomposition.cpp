// `mvbb_decomposition` ([C] Huebner et al., §III and Table I): one model's
// point cloud wrapped in an approximate minimum-volume bounding box and split
// into boxes while the gain Θ* stays below t. Geometry only: no physics and
// no images; the trials of a run differ only in the MVBB's sampling seed.
#include <chrono>

#include "experiments/experiments.hpp"
#include "grasp/box_decomposition.hpp"
#include "grasp/point_cloud.hpp"

namespace oac::experiments {

namespace {

using harness::ParamKind;

harness::TrialResult run_mvbb_decomposition(harness::TrialContext& ctx) {
  const auto& p = ctx.params;
  const std::string name = p.str("model");
  const auto models = grasp::reference_models({name}, static_cast<std::size_t>(p.integer("object_samples")), ctx.seed);
  if (models.empty())
    throw std::runtime_error("model '" + name + "' is not installed (tools/setup.sh installs libcgal-dev and assimp-testmodels)");
  const grasp::PointCloud& points = models.front().points;

  grasp::DecompositionParams d;
  d.gain_threshold = p.num("gain");
  d.cells_along_longest_edge = p.integer("grid_cells");
  d.min_points = static_cast<std::size_t>(p.integer("min_points"));
  d.mvbb.grid_size = p.integer("mvbb_grid");
  d.mvbb.sample_size = static_cast<std::size_t>(p.integer("mvbb_sample"));
  d.mvbb.seed = ctx.seed;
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

}  // namespace

harness::Experiment mvbb_decomposition_experiment() {
  harness::Experiment e;
  e.name = "mvbb_decomposition";
  e.description = "A model's points in an approximate MVBB, split into boxes while the gain stays below t ([C]).";
  e.source = "[C] Huebner et al. 2008, §III, Table I";
  e.params.push_back({"model", ParamKind::String, std::string("bunny00"),
                      "CGAL sample mesh (vertices), assimp's duck, or our mug / can / box (surface samples)", std::nullopt,
                      std::nullopt, grasp::reference_model_names()});
  e.params.push_back({"gain", ParamKind::Number, 0.98, "t of [C] eq. 2: a split is kept while Θ* < t (Table I: 0.90, 0.94, 0.98)", 0.0, 1.0, {}});
  e.params.push_back({"grid_cells", ParamKind::Integer, 32.0, "grid cells along a box's longest edge for the split measures (ours)", 2.0, 1024.0, {}});
  e.params.push_back({"min_points", ParamKind::Integer, 10.0, "a child box with fewer points is dropped as noise (ours)", 1.0, 100000.0, {}});
  e.params.push_back({"mvbb_grid", ParamKind::Integer, 3.0, "grid parameter of the MVBB approximation ([C] §IV-A)", 1.0, 10.0, {}});
  e.params.push_back({"mvbb_sample", ParamKind::Integer, 200.0, "points sampled for the MVBB approximation ([C] §IV-A)", 10.0, 100000.0, {}});
  e.params.push_back({"object_samples", ParamKind::Integer, 2000.0, "surface samples of the mug, can and box models", 100.0, 1000000.0, {}});
  e.metrics = {"points", "boxes", "decompose_ms", "volume_ratio", "points_outside", "noise_points", "root_volume"};
  e.run_trial = run_mvbb_decomposition;
  return e;
}

}  // namespace oac::experiments
