#include <cmath>
#include <cstdio>
#include <filesystem>

#include "harness/experiment.hpp"
#include "render/calibration.hpp"
#include "render/image_io.hpp"
#include "render/stereo_renderer.hpp"

namespace oac::harness {

void TrialContext::step(int n) {
  const mjModel* m = model();
  for (int k = 0; k < n; ++k) {
    sim::step(m, data);
    if (!frames.dir.empty() && frames.frames < frames.max_frames && data->time + 1e-9 >= frames.next_time) {
      auto frame = renderer().render(data);
      char prefix[32];
      std::snprintf(prefix, sizeof prefix, "frame%05d", frames.frames);
      render::save_color_png(frame.left, frames.dir / (std::string(prefix) + "_left.png"));
      render::save_color_png(frame.right, frames.dir / (std::string(prefix) + "_right.png"));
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
