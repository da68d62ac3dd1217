// Stereo pairs per second (issue 2, section 7, figure 2): colour + metric depth
// of both Bumblebee2 cameras at 1024 x 768 of the settled 10-object scene,
// through StereoRenderer::render into a reused StereoFrame. OSMesa renders in
// software and may use worker threads, so wall time is what is reported.
#include <benchmark/benchmark.h>

#include <memory>

#include "bench_scene.hpp"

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

void render_pairs(benchmark::State& state, oac::render::RenderOptions options) {
  SettledScene& s = settled_scene();
  const auto& cam = s.fixture->workcell.spec.camera;
  oac::render::StereoRenderer renderer(s.fixture->workcell.model.get(), cam.name, cam.width, cam.height, options);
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

BENCHMARK(BM_StereoPair_Default)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_StereoPair_NoShadowsNoReflections)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
