#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "harness/experiment.hpp"
#include "render/calibration.hpp"
#include "render/image_io.hpp"
#include "render/stereo_renderer.hpp"

namespace oac::harness {

namespace {

// Draws and saves the frame the recorder is due. The calibration comes from
// the renderer that draws the images, so it is the rig of this very model.
void record_frame(FrameRecorder& frames, render::StereoRenderer& renderer, mjData* data) {
  const auto frame = renderer.render(data);
  char stem_text[32];
  std::snprintf(stem_text, sizeof stem_text, "frame%05d", frames.frames);
  const std::string stem = stem_text;
  render::save_color_png(frame.left, frames.dir / (stem + "_left.png"));
  render::save_color_png(frame.right, frames.dir / (stem + "_right.png"));
  if (frames.depth) {
    render::save_depth_png(frame.left_depth, frames.dir / (stem + "_left_depth.png"));
    render::save_depth_png(frame.right_depth, frames.dir / (stem + "_right_depth.png"));
    render::save_depth_metric(frame.left_depth, frames.dir / (stem + "_left_depth.yml.gz"));
    render::save_depth_metric(frame.right_depth, frames.dir / (stem + "_right_depth.yml.gz"));
  }
  const bool first = frames.frames == 0;
  if (first) render::save_calibration(renderer.calibration(data), frames.dir / "calibration.yaml");
  std::ofstream times(frames.dir / "frames.csv", first ? std::ios::trunc : std::ios::app);
  if (first) times << "frame,time_s\n";
  char line[64];
  std::snprintf(line, sizeof line, "%d,%.9g\n", frames.frames, data->time);
  times << line;
  if (!times) throw std::runtime_error("cannot write " + (frames.dir / "frames.csv").string());
}

}  // namespace

void TrialContext::step(int n) {
  const mjModel* m = model();
  for (int k = 0; k < n; ++k) {
    sim::step(m, data);
    if (!frames.dir.empty() && frames.frames < frames.max_frames && data->time + 1e-9 >= frames.next_time) {
      record_frame(frames, renderer(), data);
      ++frames.frames;
      frames.next_time += frames.every;
    }
  }
}

void TrialContext::advance(double seconds) {
  const int n = static_cast<int>(std::lround(seconds / model()->opt.timestep));
  step(n);
}

}  // namespace oac::harness
