// `box_grasp_quality` ([C] Huebner et al., §IV-B, Fig. 6): the Karlsruhe
// five-finger hand grasps a model on the faces of its boxes (the root MVBB:
// 6 faces x 4 hand rotations; each decomposition at the gains t: every leaf
// face less the occluded and table ones, x 4) and, as the baseline, from
// positions on a sphere around it (two spherical angles and the hand's
// rotation in `sphere_step_deg` steps, 22,104 grasps at 10 deg). Every grasp:
// approach until contact, retreat, close all fingers (GraspIt's auto-grasp,
// kinematic), ε and V of the MuJoCo contacts (grasp/hand_evaluator.hpp).
//
// Work split: the spherical grasps are dealt out over `shards` trials (grasp
// i goes to trial i mod shards), so `--jobs` runs them in parallel and any
// --jobs gives the same numbers; trial 0 also does every box grasp. Per
// trial the sphere metrics are its shard's (the shards are interleaved and of
// equal size at 10 deg and 36 shards, so the mean over trials of the share is
// the model's share and the max of the best ε is the model's best).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>

#include "experiments/camera_objects.hpp"
#include "experiments/experiments.hpp"
#include "grasp/box_decomposition.hpp"
#include "grasp/grasp_target.hpp"
#include "grasp/hand_evaluator.hpp"
#include "grasp/hand_hypotheses.hpp"
#include "grasp/point_cloud.hpp"
#include "grasp/task_semantics.hpp"
#include "harness/typed_params.hpp"
#include "sim/objects.hpp"
#include "sim/world.hpp"

namespace oac::experiments {

namespace {

std::vector<double> parse_gains(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.find_first_not_of(" ") == std::string::npos) continue;
    std::size_t used = 0;
    const double g = std::stod(item, &used);
    if (!(g > 0 && g <= 1)) throw std::invalid_argument("gains: each t must lie in (0, 1], got '" + item + "'");
    out.push_back(g);
  }
  return out;
}

std::string gain_tag(double g) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "t%03d", static_cast<int>(std::lround(g * 100)));
  return buf;
}

// The `task` names: all, or one of [C] §V's tasks.
std::vector<std::string> task_choices() {
  std::vector<std::string> names = choice_names(grasp::kGraspTaskNames);
  names.insert(names.begin(), "all");
  return names;
}

// The parameters of a box_grasp_quality run: the model, the decompositions
// whose faces are grasped, the spherical baseline and its shards, the hand's
// auto-grasp ([C] §IV-B).
struct BoxGraspQualityParams {
  std::string model = "bunny00";
  double model_size = 0.15;  // m
  std::string gains = "0.90,0.94,0.98";
  double sphere_step_deg = 10.0;
  int shards = 36;
  std::string task = "all";  // or a name of grasp::kGraspTaskNames: grasp_task()
  bool table = true;
  grasp::FaceFilter faces;  // the table height follows `table`
  grasp::HandGraspParams hand;
  double close_step_deg = 4.0;                // hand.close_step in deg: hand_grasp()
  grasp::DecompositionParams decomposition;   // the gain and the seed are set per level
  std::size_t object_samples = 2000;

  template <class Visitor>
  void visit(Visitor& v) {
    v("model", model,
      {.meaning = "CGAL sample mesh, assimp's duck, or our mug / can / box / phone / laptop", .source = "ours"},
      grasp::reference_model_names());
    v("model_size", model_size,
      {.unit = "m", .meaning = "the published meshes are scaled to this largest extent (ours keep their size)",
       .source = "ours ([C] gives none)", .min = 0.02, .max = 1.0});
    v("gains", gains,
      {.meaning = "decompositions whose leaf faces are grasped, comma-separated", .source = "[C] §IV-B: 0.90, 0.94, 0.98"});
    v("sphere_step_deg", sphere_step_deg,
      {.unit = "deg", .meaning = "step of the two spherical angles and the hand rotation",
       .source = "[C] §IV-B: 10 deg, 22,104 grasps", .min = 1.0, .max = 180.0});
    v("shards", shards,
      {.meaning = "trials the spherical grasps are dealt over (set trials to it)", .source = "ours", .min = 1.0,
       .max = 100000.0});
    v("task", task,
      {.meaning = "grasp only the biggest (move_stably), smallest (show_to_camera) or outermost (hand_over) "
                  "leaf box, or all",
       .source = "[C] §V"},
      task_choices());
    v("table", table, {.meaning = "leaf faces on the table (the model's lowest z) are ungraspable", .source = "[C] §IV-B"});
    v("occlusion_probe", faces.probe,
      {.unit = "m", .meaning = "a face is occluded when points this far outside it lie in another box", .source = "ours",
       .min = 0.0, .max = 0.1});
    v("start_clearance", hand.start_clearance,
      {.unit = "m", .meaning = "the hand starts this far beyond the object's bounding sphere",
       .source = "[C]: 'a constant distance'; value ours", .min = 0.05, .max = 1.0});
    v("retreat", hand.retreat,
      {.unit = "m", .meaning = "distance back after the first contact", .source = "[C]: 'a small distance'; value ours",
       .min = 0.0, .max = 0.1});
    v("close_step_deg", close_step_deg,
      {.unit = "deg", .meaning = "closing step (then bisected down to 1/8 deg)", .source = "ours", .min = 0.5,
       .max = 20.0});
    v("patch_cell", hand.patch_cell,
      {.unit = "m", .meaning = "cell of the convex surface patches MuJoCo collides", .source = "ours", .min = 0.002,
       .max = 0.1});
    v("friction", hand.object_friction,
      {.meaning = "μ of the object and the hand links (GraspIt-style: one μ)", .source = "ours ([C] gives none)",
       .min = 0.0, .max = 2.0});
    v("pads_collide", hand.pads_collide,
      {.meaning = "the fingertip pads' rubber tips (μ 1.0, 3 mm proud) take part in the grasps (GraspIt's hand "
                  "has none)",
       .source = "ours"});
    v("grid_cells", decomposition.cells_along_longest_edge,
      {.meaning = "decomposition: grid cells along a box's longest edge", .source = "ours", .min = 2.0,
       .max = 1024.0});
    v("min_points", decomposition.min_points,
      {.meaning = "decomposition: smaller children are noise", .source = "ours", .min = 1.0, .max = 100000.0});
    v("mvbb_grid", decomposition.mvbb.grid_size,
      {.meaning = "MVBB grid parameter", .source = "[C] §IV-A", .min = 1.0, .max = 10.0});
    v("mvbb_sample", decomposition.mvbb.sample_size,
      {.meaning = "MVBB sample size", .source = "[C] §IV-A", .min = 10.0, .max = 100000.0});
    v("object_samples", object_samples,
      {.meaning = "surface samples of our mug, can, box, phone, laptop for the boxes", .source = "ours", .min = 100.0,
       .max = 1000000.0});
  }

  // The task whose box alone is grasped; none for all.
  std::optional<grasp::GraspTask> grasp_task() const { return choice_value(grasp::kGraspTaskNames, task); }

  // The hand's auto-grasp, with the closing step in rad.
  grasp::HandGraspParams hand_grasp() const {
    grasp::HandGraspParams h = hand;
    h.close_step = close_step_deg * M_PI / 180.0;
    return h;
  }
};

struct Tally {
  int grasps = 0, force_closure = 0;
  double best_epsilon = 0, best_volume = 0;
  void add(const grasp::GraspQuality& q) {
    ++grasps;
    if (q.force_closure) {
      ++force_closure;
      if (q.epsilon > best_epsilon) {
        best_epsilon = q.epsilon;
        best_volume = q.volume;
      }
    }
  }
  double share() const { return grasps ? static_cast<double>(force_closure) / grasps : 0.0; }
};

// The target and its compiled model, shared by the trials of a run (and of
// runs in one process): compiling ~500 patch meshes takes seconds, and every
// shard needs the same model. Keyed by everything that shapes them.
std::pair<std::shared_ptr<const grasp::GraspTarget>, std::shared_ptr<const mjModel>> cached_target(
    const std::string& name, double size, const grasp::HandGraspParams& hp) {
  static std::mutex mutex;
  static std::map<std::string, std::pair<std::shared_ptr<const grasp::GraspTarget>, std::shared_ptr<const mjModel>>> cache;
  char key[256];
  std::snprintf(key, sizeof key, "%s|%.17g|%.17g|%.17g|%.17g|%d", name.c_str(), size, hp.patch_cell, hp.object_friction,
                hp.contact_margin, hp.pads_collide ? 1 : 0);
  const std::lock_guard<std::mutex> lock(mutex);
  if (const auto it = cache.find(key); it != cache.end()) return it->second;
  grasp::TriangleMesh mesh = grasp::reference_mesh(name);
  if (size > 0) mesh = grasp::scaled_to_size(mesh, size);
  auto target = std::make_shared<const grasp::GraspTarget>(grasp::make_grasp_target(std::move(mesh)));
  auto model = grasp::HandGraspEvaluator::compile_model(*target, hp);
  return cache[key] = {target, model};
}

harness::TrialResult run_box_grasp_quality(harness::TrialContext& ctx, const BoxGraspQualityParams& p) {
  const std::string& name = p.model;
  const bool ours = sim::find_object_type(name) != nullptr;
  const grasp::HandGraspParams hp = p.hand_grasp();
  const auto [target_ptr, model] = cached_target(name, ours ? 0.0 : p.model_size, hp);
  const grasp::GraspTarget& target = *target_ptr;
  const grasp::TriangleMesh& mesh = target.mesh;
  grasp::HandGraspEvaluator hand(target, hp, model);

  harness::TrialResult r;
  const int shards = p.shards;
  const double step_deg = p.sphere_step_deg;
  r.metrics["grasps_sphere_total"] = static_cast<double>(grasp::spherical_grasp_count(step_deg));
  r.metrics["r_max"] = target.r_max;

  const auto record = [](const grasp::HandGraspResult& g) {
    return nlohmann::json::array({g.quality.epsilon, g.quality.volume, g.quality.force_closure ? 1 : 0,
                                  static_cast<int>(g.contacts.size())});
  };

  // --- Box grasps (trial 0) ---
  if (ctx.index == 0) {
    const auto t0 = std::chrono::steady_clock::now();
    grasp::PointCloud points = ours ? grasp::sample_surface(mesh, p.object_samples, ctx.scenario.seed)
                                    : grasp::mesh_vertices(mesh);
    grasp::DecompositionParams d = p.decomposition;
    d.mvbb.seed = ctx.scenario.seed;
    grasp::FaceFilter filter = p.faces;
    if (p.table) {
      double z_min = 1e300;
      for (const auto& v : mesh.vertices) z_min = std::min(z_min, v.z());
      filter.table_z = z_min;
    }
    const std::optional<grasp::GraspTask> task = p.grasp_task();
    Tally all_box;
    nlohmann::json levels = nlohmann::json::array();
    // The root: all 24 hypotheses ([C] §IV-B); then each gain's leaves.
    std::vector<double> gains = parse_gains(p.gains);
    gains.insert(gains.begin(), 0.0);  // 0: the root box alone
    for (double g : gains) {
      d.gain_threshold = g > 0 ? g : 0.0;
      const grasp::BoxTree tree = grasp::decompose(points, d);
      std::vector<grasp::OrientedBox> boxes;
      if (g > 0)
        for (int leaf : tree.leaves()) boxes.push_back(tree.nodes[static_cast<std::size_t>(leaf)].box);
      else
        boxes.push_back(tree.nodes.front().box);
      std::vector<grasp::BoxFace> faces;
      grasp::FaceSelection sel;
      int task_box = -1;
      if (g > 0) {
        sel = grasp::graspable_faces(boxes, filter);
        faces = sel.graspable;
        if (task) {
          task_box = grasp::box_for_task(boxes, *task, target.centre_of_mass);
          std::vector<grasp::BoxFace> kept;
          for (const auto& f : faces)
            if (f.box == task_box) kept.push_back(f);
          faces = kept;
        }
      } else {
        faces = grasp::box_faces(boxes.front());
      }
      Tally level;
      nlohmann::json grasps = nlohmann::json::array();
      for (const auto& f : faces)
        for (const auto& pose : grasp::face_grasps(f)) {
          const auto res = hand.evaluate(pose);
          level.add(res.quality);
          all_box.add(res.quality);
          auto rec = record(res);
          rec.push_back(f.box);
          grasps.push_back(rec);
        }
      const std::string tag = g > 0 ? gain_tag(g) : "root";
      r.metrics["grasps_" + tag] = level.grasps;
      r.metrics["best_epsilon_" + tag] = level.best_epsilon;
      r.metrics["force_closure_share_" + tag] = level.share();
      if (g > 0) {
        r.metrics["boxes_" + tag] = static_cast<double>(boxes.size());
        r.metrics["faces_occluded_" + tag] = sel.occluded;
        r.metrics["faces_on_table_" + tag] = sel.on_table;
      }
      // The boxes themselves, so a grasp's box index says which part of the model it held.
      nlohmann::json box_list = nlohmann::json::array();
      for (const auto& b : boxes) box_list.push_back(strategies::box_json(b));
      levels.push_back({{"level", tag}, {"boxes", boxes.size()}, {"box_list", box_list}, {"faces", faces.size()}, {"task_box", task_box},
                        {"best_epsilon", level.best_epsilon}, {"best_volume", level.best_volume},
                        {"grasps", grasps}});
    }
    r.metrics["grasps_box"] = all_box.grasps;
    r.metrics["best_epsilon_box"] = all_box.best_epsilon;
    r.metrics["best_volume_box"] = all_box.best_volume;
    r.metrics["force_closure_share_box"] = all_box.share();
    r.metrics["wall_box_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.details["box"] = levels;
    r.details["grasp_record"] = "[epsilon, volume, force_closure, merged contacts(, box)]";
  }

  // --- Spherical grasps: this trial's shard ---
  if (ctx.index < shards) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto poses = grasp::spherical_grasps(target.centre_of_mass, step_deg);
    Tally sphere;
    nlohmann::json fc = nlohmann::json::array();
    long calls = 0;
    for (std::size_t i = static_cast<std::size_t>(ctx.index); i < poses.size(); i += static_cast<std::size_t>(shards)) {
      const auto res = hand.evaluate(poses[i]);
      calls += res.collision_calls;
      sphere.add(res.quality);
      if (res.quality.force_closure) fc.push_back({i, res.quality.epsilon, res.quality.volume});
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.metrics["grasps_sphere"] = sphere.grasps;
    r.metrics["best_epsilon_sphere"] = sphere.best_epsilon;
    r.metrics["best_volume_sphere"] = sphere.best_volume;
    r.metrics["force_closure_share_sphere"] = sphere.share();
    r.metrics["force_closure_sphere"] = sphere.force_closure;
    r.metrics["wall_sphere_ms_per_grasp"] = sphere.grasps ? 1000.0 * seconds / sphere.grasps : 0.0;  // wall time
    r.metrics["collision_calls_per_grasp"] = sphere.grasps ? static_cast<double>(calls) / sphere.grasps : 0.0;
    r.details["sphere_force_closure"] = fc;  // [grasp index, epsilon, volume]
  }
  return r;
}

}  // namespace

harness::Experiment box_grasp_quality_experiment() {
  harness::Experiment e;
  e.name = "box_grasp_quality";
  e.description = "The Karlsruhe hand's ε and V on box-face grasps against spherical grasps around the model ([C] Fig. 6).";
  e.source = "[C] Huebner et al. 2008, §IV-B, Fig. 6; §V task semantics";
  harness::set_params<BoxGraspQualityParams>(e);
  e.metrics = {
      {"best_epsilon_box", "", "best ε (GraspIt's worst-case force-closure measure) over every box-face grasp, root and all gains; 0 without force closure ([C] §IV-B, Fig. 6)"},
      {"best_epsilon_sphere", "", "best ε of this trial's shard of the spherical grasps (the maximum over the trials is the model's best)"},
      {"force_closure_share_box", "", "share of the box-face grasps in force closure (ε > 0)"},
      {"force_closure_share_sphere", "", "share of this shard's spherical grasps in force closure (the mean over the trials is the model's share)"},
      {"grasps_box", "", "box-face grasps evaluated, root and all gains (trial 0)"},
      {"grasps_sphere", "", "spherical grasps evaluated in this trial's shard"},
      {"grasps_sphere_total", "", "spherical grasps around the model at `sphere_step_deg`, all shards ([C] §IV-B: 22,104 at 10 deg)"},
      {"best_volume_box", "", "V (GraspIt's average-case volume measure) of the box-face grasp with the best ε"},
      {"best_volume_sphere", "", "V of this shard's spherical grasp with the best ε"},
      {"force_closure_sphere", "", "spherical grasps in force closure in this trial's shard"},
      {"grasps_root", "", "grasps on the root MVBB's faces: 6 faces x 4 hand rotations ([C] §IV-B; trial 0)"},
      {"best_epsilon_root", "", "best ε of the root MVBB's face grasps (trial 0)"},
      {"force_closure_share_root", "", "share of the root MVBB's face grasps in force closure (trial 0)"},
      {"wall_box_seconds", "s", "wall time of trial 0's decompositions and box-face grasps (machine-dependent)"},
      {"wall_sphere_ms_per_grasp", "ms", "wall time per spherical grasp (machine-dependent)"},
      {"collision_calls_per_grasp", "", "collision queries per spherical grasp: the cost of approach and closing"},
      {"r_max", "m", "largest distance from the centre of mass to a vertex: the torque scale of ε and V (GraspIt's max radius)"},
  };
  // Trial 0's metrics per decomposition level, named by gain_tag: declared
  // for the default `gains`, [C] §IV-B's 0.90, 0.94 and 0.98; other gains
  // report under their own tags, undeclared.
  for (double g : parse_gains(BoxGraspQualityParams{}.gains)) {
    const std::string tag = gain_tag(g);
    char at[64];
    std::snprintf(at, sizeof at, "the t = %.2f decomposition", g);
    const std::string task = " (of the `task` box only, when one is set)";
    e.metrics.push_back({"grasps_" + tag, "", std::string("grasps on the graspable leaf faces of ") + at + ", 4 hand rotations each" + task});
    e.metrics.push_back({"best_epsilon_" + tag, "", std::string("best ε of the leaf-face grasps of ") + at});
    e.metrics.push_back({"force_closure_share_" + tag, "", std::string("share of the leaf-face grasps of ") + at + " in force closure"});
    e.metrics.push_back({"boxes_" + tag, "", std::string("leaf boxes of ") + at + " ([C] Table I: #boxes)"});
    e.metrics.push_back({"faces_occluded_" + tag, "", std::string("leaf faces of ") + at + " occluded by another box: not grasped ([C] §IV-B)"});
    e.metrics.push_back({"faces_on_table_" + tag, "", std::string("leaf faces of ") + at + " on the table (`table`): not grasped ([C] §IV-B)"});
  }
  e.run_trial = harness::with_params<BoxGraspQualityParams>(run_box_grasp_quality);
  return e;
}

}  // namespace oac::experiments
