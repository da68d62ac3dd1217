#include "skills/trial_rendering.hpp"

#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "render/calibration.hpp"
#include "render/image_io.hpp"

namespace oac::skills {

namespace fs = std::filesystem;

render::StereoRenderer& trial_renderer(harness::TrialContext& ctx) {
  return ctx.worker.get<render::StereoRenderer>([&] {
    const auto& cam = ctx.workcell.spec.camera;
    return std::make_unique<render::StereoRenderer>(ctx.model(), cam.name, cam.width, cam.height);
  });
}

namespace {

// The step observer of one trial's recording: draws and saves each frame
// when it is due.
class FrameRecorder {
 public:
  FrameRecorder(harness::TrialContext& ctx, const FrameRecording& recording, fs::path dir)
      : ctx_(ctx), recording_(recording), dir_(std::move(dir)) {}

  void operator()(const mjModel*, mjData* data) {
    if (frames_ < recording_.max_frames && data->time + 1e-9 >= next_time_) {
      save_frame(data);
      ++frames_;
      next_time_ += recording_.every;
    }
  }

 private:
  // The calibration comes from the renderer that draws the images, so it is
  // the rig of this very model.
  void save_frame(mjData* data) {
    render::StereoRenderer& renderer = trial_renderer(ctx_);
    const auto frame = renderer.render(data);
    char stem_text[32];
    std::snprintf(stem_text, sizeof stem_text, "frame%05d", frames_);
    const std::string stem = stem_text;
    render::save_color_png(frame.left, dir_ / (stem + "_left.png"));
    render::save_color_png(frame.right, dir_ / (stem + "_right.png"));
    if (recording_.depth) {
      render::save_depth_png(frame.left_depth, dir_ / (stem + "_left_depth.png"));
      render::save_depth_png(frame.right_depth, dir_ / (stem + "_right_depth.png"));
      render::save_depth_metric(frame.left_depth, dir_ / (stem + "_left_depth.yml.gz"));
      render::save_depth_metric(frame.right_depth, dir_ / (stem + "_right_depth.yml.gz"));
    }
    const bool first = frames_ == 0;
    if (first) render::save_calibration(renderer.calibration(data), dir_ / "calibration.yaml");
    std::ofstream times(dir_ / "frames.csv", first ? std::ios::trunc : std::ios::app);
    if (first) times << "frame,time_s\n";
    char line[64];
    std::snprintf(line, sizeof line, "%d,%.9g\n", frames_, data->time);
    times << line;
    if (!times) throw std::runtime_error("cannot write " + (dir_ / "frames.csv").string());
  }

  harness::TrialContext& ctx_;
  FrameRecording recording_;
  fs::path dir_;
  int frames_ = 0;
  double next_time_ = 0;
};

}  // namespace

void record_frames(harness::TrialContext& ctx, const FrameRecording& recording) {
  if (recording.dir.empty()) return;
  char name[32];
  std::snprintf(name, sizeof name, "trial%04d", ctx.index);
  const fs::path dir = recording.dir / name;
  fs::create_directories(dir);
  ctx.stepper.add_observer(FrameRecorder(ctx, recording, dir));
}

}  // namespace oac::skills
