// 2D primitives and their links (issue 4, "Performance"): one core, the left
// 1024 x 768 image of the settled 10-object scene (bench_scene.hpp).
// OpenCV runs single-threaded here. Set OACBENCH_VISION2D_PICTURE=<file.png> to also write the image with the
// primitives and links drawn in.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include "bench_scene.hpp"
#include "render/stereo_renderer.hpp"
#include "vision/draw.hpp"
#include "vision/primitives2d.hpp"

namespace {

struct RenderedScene {
  cv::Mat left;
  std::string description;
};

const RenderedScene& rendered_scene() {
  static RenderedScene scene = [] {
    auto fixture = std::make_unique<oac::bench::HarnessFixture>(oac::bench::ten_object_spec());
    oac::bench::settle_scene(*fixture);
    mj_forward(fixture->workcell.model.get(), fixture->data.get());
    const auto& cam = fixture->workcell.spec.camera;
    oac::render::StereoRenderer renderer(fixture->workcell.model.get(), cam.name, cam.width, cam.height);
    RenderedScene s;
    s.left = renderer.render(fixture->data.get()).left.clone();
    s.description = oac::bench::describe_scene(*fixture);
    return s;
  }();
  return scene;
}

void BM_ExtractPrimitives(benchmark::State& state) {
  const cv::Mat& img = rendered_scene().left;
  std::size_t count = 0;
  for (auto _ : state) {
    const auto prims = oac::vision::extract_primitives(img);
    count = prims.size();
    benchmark::DoNotOptimize(prims.data());
  }
  state.counters["primitives"] = static_cast<double>(count);
  state.counters["width"] = img.cols;
  state.counters["height"] = img.rows;
}

void BM_LinkPrimitives(benchmark::State& state) {
  const auto prims = oac::vision::extract_primitives(rendered_scene().left);
  std::size_t links = 0;
  for (auto _ : state) {
    const auto l = oac::vision::link_primitives(prims);
    links = 0;
    for (const auto& n : l) links += n.size();
    benchmark::DoNotOptimize(l.data());
  }
  state.counters["primitives"] = static_cast<double>(prims.size());
  state.counters["links"] = static_cast<double>(links / 2);
}

BENCHMARK(BM_ExtractPrimitives)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_LinkPrimitives)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  // One core, as the performance budget asks (OpenCV's filters would
  // otherwise spread over its thread pool).
  cv::setNumThreads(1);
  const RenderedScene& scene = rendered_scene();
  benchmark::AddCustomContext("scene", scene.description);
  if (const char* picture = std::getenv("OACBENCH_VISION2D_PICTURE")) {
    const auto prims = oac::vision::extract_primitives(scene.left);
    const auto links = oac::vision::link_primitives(prims);
    cv::imwrite(picture, oac::vision::draw_primitives(scene.left, prims, &links));
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
