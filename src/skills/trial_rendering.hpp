#pragma once
// Rendering inside a trial, injected from above the harness: the worker's
// stereo renderer, and the frame recorder of `run --frames` and `render`,
// which watches the trial's physics as a step observer (sim::Stepper).
#include <filesystem>

#include "harness/experiment.hpp"
#include "render/stereo_renderer.hpp"

namespace oac::skills {

// The worker's renderer of the trial's workcell and its stereo rig: made by
// the worker's first trial that asks (one OSMesa context per thread), kept in
// the worker's cache (harness::WorkerCache) for its later trials.
render::StereoRenderer& trial_renderer(harness::TrialContext& ctx);

// A stereo image sequence recorded while a trial runs (`run --frames`,
// `render`). Frame k is drawn right after the first physics step at which
// the simulated time reaches k * every: frame 0 after the trial's first step,
// at t = one timestep. Into DIR/trialNNNN go frameNNNNN_left/right.png, with
// `depth` also each camera's depth (_depth.png, 16-bit mm; _depth.yml.gz,
// metres), the rig's calibration.yaml with frame 0, and frames.csv, the
// simulated time of each frame.
struct FrameRecording {
  std::filesystem::path dir;                // the run's frames folder (DIR)
  double every = 0.1;                       // s of simulated time between frames
  int max_frames = 1000000;                 // per trial
  bool depth = false;                       // also write both cameras' depth maps
};

// Makes DIR/trialNNNN of this trial and adds the observer that records its
// frames to ctx.stepper; meant for harness::RunOptions::prepare_trial.
void record_frames(harness::TrialContext& ctx, const FrameRecording& recording);

}  // namespace oac::skills
