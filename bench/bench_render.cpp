// Stereo pairs per second (issue 2, section 7, figure 2): colour + metric depth
// of both Bumblebee2 cameras at 1024 x 768 of the settled 10-object scene,
// through StereoRenderer::render into a reused StereoFrame. OSMesa renders in
// software and may use worker threads, so wall time is what is reported.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <thread>

#include "bench_scene.hpp"
#include "render/image_io.hpp"
#include "render/stereo_renderer.hpp"

namespace {

using oac::bench::HarnessFixture;

struct SettledScene {
  std::unique_ptr<HarnessFixture> fixture;
};

SettledScene& settled_scene() {
  static SettledScene scene = [] {
    SettledScene s;
    s.fixture = std::make_unique<HarnessFixture>(oac::bench::ten_object_spec());
    oac::bench::settle_scene(*s.fixture);
    mj_forward(s.fixture->workcell.model.get(), s.fixture->data.get());
    return s;
  }();
  return scene;
}

// The model's <visual><quality>: shadow map side and off-screen multisamples.
struct VisualQuality {
  int shadowsize = -1;  // -1: the model's own
  int offsamples = -1;
};

void render_pairs(benchmark::State& state, oac::render::RenderOptions options, VisualQuality quality = {}) {
  SettledScene& s = settled_scene();
  const auto& cam = s.fixture->workcell.spec.camera;
  // A what-if on the visual settings needs its own copy of the model; the
  // mjData fits it because only mjVisual differs.
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  std::unique_ptr<mjModel, ModelDeleter> model(mj_copyModel(nullptr, s.fixture->workcell.model.get()));
  if (quality.shadowsize >= 0) model->vis.quality.shadowsize = quality.shadowsize;
  if (quality.offsamples >= 0) model->vis.quality.offsamples = quality.offsamples;
  state.counters["shadowsize"] = model->vis.quality.shadowsize;
  state.counters["offsamples"] = model->vis.quality.offsamples;
  oac::render::StereoRenderer renderer(model.get(), cam.name, cam.width, cam.height, options);
  oac::render::StereoFrame frame;
  renderer.render(s.fixture->data.get(), frame);  // first frame allocates the images
  for (auto _ : state) {
    renderer.render(s.fixture->data.get(), frame);
    benchmark::DoNotOptimize(frame.left.data);
  }
  state.SetItemsProcessed(state.iterations());  // items_per_second = stereo pairs/s
  state.counters["width"] = cam.width;
  state.counters["height"] = cam.height;
}

// What the harness renders (MuJoCo's default look: shadows, reflections, skybox).
void BM_StereoPair_Default(benchmark::State& state) { render_pairs(state, {}); }

// Without the extra passes, to show what they cost (not what experiments use).
void BM_StereoPair_NoShadowsNoReflections(benchmark::State& state) {
  render_pairs(state, {.shadows = false, .reflections = false, .skybox = true});
}

// What-ifs on the model's <visual><quality> (scenes as shipped use the defaults above).
void BM_StereoPair_ShadowMap1024(benchmark::State& state) { render_pairs(state, {}, {.shadowsize = 1024}); }
void BM_StereoPair_NoMultisampling(benchmark::State& state) { render_pairs(state, {}, {.offsamples = 0}); }
void BM_StereoPair_ShadowMap1024NoMultisampling(benchmark::State& state) {
  render_pairs(state, {}, {.shadowsize = 1024, .offsamples = 0});
}

// What the first image of a worker costs: a new thread makes its OSMesa
// context, the renderer (mjr_makeContext: shadow map, textures, fonts) and
// renders one pair, during which llvmpipe compiles its shaders.
void BM_FirstPairOnNewWorkerThread(benchmark::State& state) {
  SettledScene& s = settled_scene();
  const auto& cam = s.fixture->workcell.spec.camera;
  for (auto _ : state) {
    std::thread worker([&] {
      oac::render::StereoRenderer renderer(s.fixture->workcell.model.get(), cam.name, cam.width, cam.height);
      oac::render::StereoFrame frame;
      renderer.render(s.fixture->data.get(), frame);
      benchmark::DoNotOptimize(frame.left.data);
    });
    worker.join();
  }
}

// A further renderer in a thread that already has its context.
void BM_RendererSetup(benchmark::State& state) {
  SettledScene& s = settled_scene();
  const auto& cam = s.fixture->workcell.spec.camera;
  for (auto _ : state) {
    oac::render::StereoRenderer renderer(s.fixture->workcell.model.get(), cam.name, cam.width, cam.height);
    benchmark::DoNotOptimize(renderer.width());
  }
}

// What save_trial_images writes per stereo pair besides rendering it: two
// colour PNGs and two 16-bit depth PNGs (calibration.yaml is small).
void BM_SaveStereoFramePng(benchmark::State& state) {
  SettledScene& s = settled_scene();
  const auto& cam = s.fixture->workcell.spec.camera;
  oac::render::StereoRenderer renderer(s.fixture->workcell.model.get(), cam.name, cam.width, cam.height);
  const oac::render::StereoFrame frame = renderer.render(s.fixture->data.get());
  const auto dir = std::filesystem::temp_directory_path() / ("oac_bench_render_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (auto _ : state) oac::render::save_stereo_frame(frame, dir, "pair");
  std::filesystem::remove_all(dir);
}

BENCHMARK(BM_StereoPair_Default)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_StereoPair_NoShadowsNoReflections)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_StereoPair_ShadowMap1024)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_StereoPair_NoMultisampling)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_StereoPair_ShadowMap1024NoMultisampling)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_FirstPairOnNewWorkerThread)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_RendererSetup)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_SaveStereoFramePng)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("scene", oac::bench::describe_scene(*settled_scene().fixture));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
