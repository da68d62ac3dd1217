// The 3D circle detector of paper [B] (vision/circles.hpp) on top of one
// stereo perception pass (issue 5: at most 200 ms on one core), 1024 x 768
// pair from the reflex scenarios' camera (scenarios/grasp_reflex/complex/*.yaml)
// looking at eight vessels and other objects placed by hand (fixed, upright;
// a deterministic scene that needs no physics settling). The perception
// itself (primitives, matching, contours) is done once, outside the timing.
// OACBENCH_CIRCLES_PICTURE=<file.png> also writes the left image with the
// detected circles drawn in.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include "render/stereo_renderer.hpp"
#include "sim/objects.hpp"
#include "sim/workcell.hpp"
#include "sim/world.hpp"
#include "vision/circles.hpp"
#include "vision/perceive.hpp"

namespace {

struct PerceivedScene {
  oac::render::StereoFrame frame;
  oac::render::StereoCalibration calib;
  oac::vision::SceneRepresentation scene;
  std::string description;
};

const PerceivedScene& perceived_scene() {
  static PerceivedScene s = [] {
    using namespace oac;
    sim::WorkcellSpec spec;
    spec.camera.lens = "43deg";
    spec.camera.position = {1.05, -0.30, 0.45};
    spec.camera.look_at = {0.45, 0.0, -0.22};
    const double z = sim::CellLayout::floor_z;
    const std::vector<std::pair<std::string, std::array<double, 2>>> layout = {
        {"cup", {0.50, 0.02}},   {"mug", {0.38, -0.12}},  {"can", {0.62, -0.10}}, {"bowl", {0.40, 0.15}},
        {"glass", {0.62, 0.14}}, {"box", {0.30, 0.02}},   {"plate", {0.52, 0.26}}, {"bottle", {0.70, 0.02}},
    };
    PerceivedScene p;
    for (const auto& [type, xy] : layout) {
      sim::ObjectInstance o = sim::make_instance(*sim::find_object_type(type), type);
      o.pose.pos = {xy[0], xy[1], z};
      o.fixed = true;
      spec.scene.objects.push_back(o);
      p.description += (p.description.empty() ? "" : ", ") + type;
    }
    sim::Workcell wc = sim::make_workcell(spec, 0);
    sim::DataPtr data = sim::make_data(wc.model.get());
    mj_forward(wc.model.get(), data.get());
    render::StereoRenderer renderer(wc.model.get(), spec.camera.name, spec.camera.width, spec.camera.height);
    p.frame = renderer.render(data.get());
    p.frame.left = p.frame.left.clone();
    p.frame.right = p.frame.right.clone();
    p.calib = renderer.calibration(data.get());
    p.scene = vision::perceive(p.frame, p.calib);
    p.description += " (fixed, upright), reflex camera";
    return p;
  }();
  return s;
}

void BM_DetectCircles(benchmark::State& state) {
  const PerceivedScene& s = perceived_scene();
  oac::vision::CircleTimings t;
  std::size_t found = 0;
  for (auto _ : state) {
    const auto circles = oac::vision::detect_circles(s.scene, s.calib, {}, &t);
    found = circles.size();
    benchmark::DoNotOptimize(circles.data());
  }
  state.counters["primitives_2d"] = static_cast<double>(s.scene.left.size());
  state.counters["primitives_3d"] = static_cast<double>(s.scene.primitives.size());
  state.counters["contours"] = t.contours;
  state.counters["merged"] = t.merged;
  state.counters["fitted"] = t.fitted;
  state.counters["verified"] = t.verified;
  state.counters["with_3d"] = t.with_3d;
  state.counters["groups"] = t.groups;
  state.counters["circles"] = static_cast<double>(found);
  state.counters["contours_ms"] = t.contours_ms;
  state.counters["hypotheses_ms"] = t.hypotheses_ms;
  state.counters["verify_ms"] = t.verify_ms;
  state.counters["circles_3d_ms"] = t.circles_3d_ms;
  state.counters["selection_ms"] = t.selection_ms;
}

BENCHMARK(BM_DetectCircles)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  cv::setNumThreads(1);  // one core, as the budget asks
  const PerceivedScene& s = perceived_scene();
  benchmark::AddCustomContext("scene", s.description);
  if (const char* picture = std::getenv("OACBENCH_CIRCLES_PICTURE")) {
    cv::Mat img = s.frame.left.clone();
    oac::vision::draw_circles(img, oac::vision::detect_circles(s.scene, s.calib), s.calib);
    cv::imwrite(picture, img);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
