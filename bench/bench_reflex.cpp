// The early grasping reflex from images to ranked hypotheses, per stage, on
// one core (issue 4, "Performance"): a 1024 x 768 pair of the complex scene
// scenarios/grasp_reflex/complex/complex_scene_3.yaml, rendered once with the
// reflex's camera. Target: at most 0.5 s in total (the thesis: 60 s of image
// processing and 2 s of hypothesis generation, Table 3.2).
//
// LP_NUM_THREADS is irrelevant here: only the one pair is rendered, before
// anything is timed.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "core/paths.hpp"
#include "grasp/ega.hpp"
#include "grasp/selection.hpp"
#include "harness/scenario.hpp"
#include "render/stereo_renderer.hpp"
#include "sim/world.hpp"
#include "vision/perceive.hpp"
#include "vision/primitives2d.hpp"
#include "vision/stereo.hpp"

namespace {

using namespace oac;

struct ReflexInput {
  render::StereoFrame frame;
  render::StereoCalibration calib;
  Eigen::Vector3d camera_centre;
  vision::SceneRepresentation scene;  // the full representation, for the later stages
};

const ReflexInput& input() {
  static const ReflexInput in = [] {
    const auto file = data_dir() / "scenarios" / "grasp_reflex" / "complex" / "complex_scene_3.yaml";
    const harness::Scenario s = harness::load_scenario(file);
    const sim::Workcell wc = sim::make_workcell(s.workcell, 1);
    auto d = sim::make_data(wc.model.get());
    mj_forward(wc.model.get(), d.get());
    render::StereoRenderer renderer(wc.model.get(), s.workcell.camera.name, s.workcell.camera.width,
                                    s.workcell.camera.height);
    ReflexInput r;
    r.frame = renderer.render(d.get());
    r.calib = renderer.calibration(d.get());
    const cv::Vec3d c = r.calib.left.t_base_cam;
    r.camera_centre = {c[0], c[1], c[2]};
    r.scene = vision::perceive(r.frame, r.calib);
    return r;
  }();
  return in;
}

void counters(benchmark::State& state) {
  const auto& s = input().scene;
  state.counters["primitives_2d_left"] = static_cast<double>(s.left.size());
  state.counters["primitives_3d"] = static_cast<double>(s.primitives.size());
  state.counters["contours"] = static_cast<double>(s.contours.size());
}

void BM_Extract2D_Left(benchmark::State& state) {
  const auto& in = input();
  for (auto _ : state) benchmark::DoNotOptimize(vision::extract_primitives(in.frame.left));
  counters(state);
}

void BM_Link2D_Left(benchmark::State& state) {
  const auto& in = input();
  for (auto _ : state) benchmark::DoNotOptimize(vision::link_primitives(in.scene.left));
  counters(state);
}

void BM_Stereo_MatchAndReconstruct(benchmark::State& state) {
  const auto& in = input();
  for (auto _ : state) benchmark::DoNotOptimize(vision::reconstruct_stereo(in.scene.left, in.scene.right, in.calib));
  counters(state);
}

void BM_Links3D_And_Contours(benchmark::State& state) {
  const auto& in = input();
  for (auto _ : state) {
    const auto links = vision::link_primitives_3d(in.scene.primitives, in.scene.left_links, in.scene.right_links);
    benchmark::DoNotOptimize(vision::contours_3d(in.scene.primitives, links, in.scene.left));
  }
  counters(state);
}

void BM_Hypotheses_Popovic2008(benchmark::State& state) {
  const auto& in = input();
  std::size_t n = 0;
  for (auto _ : state) {
    auto g = grasp::generate_egas(in.scene, in.camera_centre);
    n = g.hypotheses.size();
    benchmark::DoNotOptimize(g);
  }
  counters(state);
  state.counters["hypotheses"] = static_cast<double>(n);
}

void BM_Hypotheses_Aarno2007(benchmark::State& state) {
  const auto& in = input();
  grasp::EgaParams p;
  p.definition = grasp::EgaDefinition::aarno2007;
  std::size_t n = 0;
  for (auto _ : state) {
    auto g = grasp::generate_egas(in.scene, in.camera_centre, p);
    n = g.hypotheses.size();
    benchmark::DoNotOptimize(g);
  }
  counters(state);
  state.counters["hypotheses"] = static_cast<double>(n);
}

void BM_Rank_Diverse(benchmark::State& state) {
  const auto& in = input();
  std::vector<grasp::GraspHypothesis> base;
  for (const auto& h : grasp::generate_egas(in.scene, in.camera_centre).hypotheses) base.push_back(h.grasp);
  grasp::SelectionParams p;
  p.method = grasp::SelectionMethod::diverse;
  for (auto _ : state) {
    auto copy = base;
    benchmark::DoNotOptimize(grasp::rank_hypotheses(copy, p));
  }
  state.counters["hypotheses"] = static_cast<double>(base.size());
}

// Images to ranked hypotheses: perceive (both images) + EGAs + ranking.
void BM_Total_ImagesToRankedHypotheses(benchmark::State& state) {
  const auto& in = input();
  for (auto _ : state) {
    const auto scene = vision::perceive(in.frame, in.calib);
    std::vector<grasp::GraspHypothesis> hyps;
    for (const auto& h : grasp::generate_egas(scene, in.camera_centre).hypotheses) hyps.push_back(h.grasp);
    benchmark::DoNotOptimize(grasp::rank_hypotheses(hyps));
  }
  counters(state);
}

BENCHMARK(BM_Extract2D_Left)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Link2D_Left)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Stereo_MatchAndReconstruct)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Links3D_And_Contours)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Hypotheses_Popovic2008)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Hypotheses_Aarno2007)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Rank_Diverse)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Total_ImagesToRankedHypotheses)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
