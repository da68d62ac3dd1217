// `oacbench render FILE --out DIR`: trial 0 of a scenario as a stereo PNG
// sequence with its calibration, and as MP4 when ffmpeg is there (docs/rendering.md).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "app/command_support.hpp"
#include "app/subcommands.hpp"
#include "skills/trial_rendering.hpp"
#include "harness/runner.hpp"

namespace oac::app {

namespace fs = std::filesystem;

namespace {

struct RenderArgs {
  std::string file, out;
  int frames = 50;
  double every = 0.1;
  bool depth = false;
};

int execute_render(const RenderArgs& a) {
  Loaded l = load_checked(a.file);
  // trial0000/ and run/ are this command's own output: a second render into
  // the same folder replaces them, so no frame of an earlier, longer sequence
  // is left beside the new one. Nothing else in OUT is touched.
  fs::remove_all(fs::path(a.out) / "trial0000");
  fs::remove_all(fs::path(a.out) / "run");
  harness::RunOptions o;
  o.out = fs::path(a.out) / "run";
  o.trials = 1;
  o.jobs = 1;
  const skills::FrameRecording recording{.dir = a.out, .every = a.every, .max_frames = a.frames, .depth = a.depth};
  o.prepare_trial = [recording](harness::TrialContext& ctx) { skills::record_frames(ctx, recording); };
  harness::install_interrupt_handlers();
  harness::run_scenario(l.scenario, *l.experiment, l.params, o);
  // The frame recorder wrote calibration.yaml and frames.csv with the first frame.
  const fs::path frames = fs::path(a.out) / "trial0000";
  if (!fs::exists(frames / "frames.csv")) {
    std::fprintf(stderr,
                 "render: trial 0 drew no frame: experiment %s does not step the cell's physics through the "
                 "trial (it simulates in a model of its own, or not at all)\n",
                 l.scenario.experiment.c_str());
    return 1;
  }
  if (std::system("command -v ffmpeg >/dev/null 2>&1") == 0) {
    const double fps = std::clamp(1.0 / a.every, 1.0, 60.0);
    for (const char* side : {"left", "right"}) {
      const std::string cmd = "ffmpeg -loglevel error -y -framerate " + std::to_string(fps) + " -i " +
                              shell_quote((frames / (std::string("frame%05d_") + side + ".png")).string()) +
                              " -pix_fmt yuv420p -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' " +
                              shell_quote((frames / (std::string(side) + ".mp4")).string());
      if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "ffmpeg failed for the %s sequence\n", side);
    }
  }
  std::printf("frames: %s\n", frames.c_str());
  return 0;
}

}  // namespace

Subcommand add_render(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  auto* render = app.add_subcommand(
      "render", "Render trial 0 of a scenario (the trial `run` makes first, same seed) as a stereo PNG sequence with its "
                "calibration, into OUT/trial0000 (docs/rendering.md)");
  render->add_option("file", a->file, "scenario file")->required();
  render->add_option("--out", a->out, "output folder: trial0000/ holds the frames, run/ the trial's results")
      ->required();
  render->add_option("--frames", a->frames, "number of frames at most (fewer when the trial ends first)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  render->add_option("--every", a->every, "seconds of simulated time between frames")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  render->add_flag("--depth", a->depth,
                   "also write both cameras' depth: _depth.png (16-bit, mm) and _depth.yml.gz (float, m)");
  return {render, [a](const std::string&) { return execute_render(*a); }};
}

}  // namespace oac::app
