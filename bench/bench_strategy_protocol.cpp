// What the external-strategy protocol costs per exploration cycle (issue 24:
// at most 50 ms): one observe -> propose round trip of a no-op python3
// strategy on the 1024 x 768 pair of the settled 10-object scene (figure 2's,
// rendered once before timing), against the same no-op in process. The
// external round trip is the observation's files (two colour PNGs and the
// calibration; the cloud as PLY when asked), the observe line, the process's
// read, its answer line, and parsing it. Wall time: the work is split
// between this process and the strategy's.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include <opencv2/imgproc.hpp>

#include "bench_scene.hpp"
#include "render/image_io.hpp"
#include "render/stereo_renderer.hpp"
#include "strategies/external.hpp"
#include "vision/dense_stereo.hpp"

namespace {

namespace fs = std::filesystem;
using namespace oac;

// The smallest strategy that speaks the protocol: hello, then an empty
// proposal for every observe (it opens none of the files).
constexpr const char* kNoOpStrategy = R"(import json
import sys
print(json.dumps({"type": "hello", "protocol": 1, "name": "noop", "version": "1"}), flush=True)
for line in sys.stdin:
    if json.loads(line)["type"] == "observe":
        print('{"type": "propose", "grasps": []}', flush=True)
)";

// A no-op that reads both images with OpenCV, as a real strategy starts.
constexpr const char* kReadingStrategy = R"(import json
import sys
import cv2
print(json.dumps({"type": "hello", "protocol": 1, "name": "reads_images", "version": "1"}), flush=True)
for line in sys.stdin:
    message = json.loads(line)
    if message["type"] == "observe":
        left = cv2.imread(message["files"]["left"])
        right = cv2.imread(message["files"]["right"])
        print('{"type": "propose", "grasps": []}', flush=True)
)";

struct Scene {
  strategies::Observation obs;
  std::string description;
};

const Scene& scene() {
  static Scene s = [] {
    Scene out;
    bench::HarnessFixture fixture(bench::ten_object_spec());
    bench::settle_scene(fixture);
    mj_forward(fixture.workcell.model.get(), fixture.data.get());
    const auto& cam = fixture.workcell.spec.camera;
    render::StereoRenderer renderer(fixture.workcell.model.get(), cam.name, cam.width, cam.height);
    const render::StereoFrame frame = renderer.render(fixture.data.get());
    out.obs.left = frame.left;
    out.obs.right = frame.right;
    out.obs.image_time = frame.time;
    out.obs.calibration = renderer.calibration(fixture.data.get());
    const vision::DenseCloud cloud = vision::dense_stereo_cloud(frame, out.obs.calibration, vision::DenseStereoParams{});
    strategies::ColouredCloud c;
    c.points = cloud.points;
    for (const auto& bgr : cloud.colours) c.colours.push_back({bgr[0], bgr[1], bgr[2]});
    out.obs.cloud = std::move(c);
    out.description = bench::describe_scene(fixture) + "; " + std::to_string(cam.width) + " x " +
                      std::to_string(cam.height);
    return out;
  }();
  return s;
}

class InProcessNoOp : public strategies::Strategy {
 public:
  strategies::StrategyInfo info() const override {
    strategies::StrategyInfo i;
    i.name = "noop";
    i.version = "1";
    return i;
  }
  strategies::Proposal propose(const strategies::Observation&) override { return {}; }
};

fs::path bench_dir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("oac_bench_strategy_protocol_" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::ofstream(d / "noop.py") << kNoOpStrategy;
    std::ofstream(d / "reads_images.py") << kReadingStrategy;
    return d;
  }();
  return dir;
}

strategies::TrialStart trial_start() {
  strategies::TrialStart start;
  start.named_stream = [](const char* stream) { return Rng(1, stream); };
  return start;
}

void BM_InProcessNoOp(benchmark::State& state) {
  strategies::Observation obs = scene().obs;
  InProcessNoOp strategy;
  strategy.begin_trial(trial_start());
  for (auto _ : state) benchmark::DoNotOptimize(strategy.propose(obs).grasps.size());
  state.SetLabel(scene().description);
}

// One cycle per iteration: a new cycle number, so that the files are written
// every time (a batch k > 0 of the same cycle reuses them).
void external_cycles(benchmark::State& state, const char* script, bool with_cloud, bool tiny_images = false) {
  strategies::Observation obs = scene().obs;
  if (!with_cloud) obs.cloud.reset();
  if (tiny_images) {
    cv::resize(scene().obs.left, obs.left, cv::Size(64, 48), 0, 0, cv::INTER_AREA);
    cv::resize(scene().obs.right, obs.right, cv::Size(64, 48), 0, 0, cv::INTER_AREA);
  }
  strategies::ExternalStrategyParams p;
  p.cloud = with_cloud;
  strategies::ExternalStrategy strategy(p, {"python3", script}, bench_dir(), bench_dir() / "run", 0);
  int cycle = 0;
  try {
    strategy.begin_trial(trial_start());  // starts the process: not timed
    obs.cycle = cycle++;
    strategy.propose(obs);  // the first answer (the strategy's imports) is not timed either
  } catch (const strategies::StrategyError& e) {
    // Debian's python3 has cv2 with python3-opencv; another python3 first in PATH may not.
    state.SkipWithError(e.what());
    return;
  }
  for (auto _ : state) {
    obs.cycle = cycle++;
    benchmark::DoNotOptimize(strategy.propose(obs).grasps.size());
  }
  state.SetLabel(tiny_images ? "64 x 48" : scene().description + (with_cloud ? "; cloud of " + std::to_string(obs.cloud->points.size()) + " points" : ""));
}

// The figure of the issue: the pair and the calibration to files, JSON, the process.
void BM_ExternalNoOp(benchmark::State& state) { external_cycles(state, "noop.py", false); }
// The same with the dense-stereo cloud as a binary PLY (cloud: true).
void BM_ExternalNoOpWithCloud(benchmark::State& state) { external_cycles(state, "noop.py", true); }
// The round trip with 64 x 48 images: the process and the JSON, nearly without the files.
void BM_ExternalNoOpTinyImages(benchmark::State& state) { external_cycles(state, "noop.py", false, true); }
// The no-op that reads both PNGs with cv2.imread, as a strategy that looks would.
void BM_ExternalReadingImages(benchmark::State& state) { external_cycles(state, "reads_images.py", false); }

// The files alone: what the harness writes per cycle before the observe line.
void BM_ObservationFilesOnly(benchmark::State& state) {
  const strategies::Observation& obs = scene().obs;
  const fs::path dir = bench_dir() / "files";
  fs::create_directories(dir);
  for (auto _ : state) {
    render::save_color_png(obs.left, dir / "left.png");
    render::save_color_png(obs.right, dir / "right.png");
    render::save_calibration(obs.calibration, dir / "calibration.yaml");
  }
}

}  // namespace

BENCHMARK(BM_InProcessNoOp)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExternalNoOp)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ExternalNoOpWithCloud)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ExternalNoOpTinyImages)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ExternalReadingImages)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ObservationFilesOnly)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::filesystem::remove_all(bench_dir());
  return 0;
}
