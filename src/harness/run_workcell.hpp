#pragma once
// The workcell and the camera rig a run of a scenario builds, from the file,
// the experiment's own rig and its prepare_workcell. The runner builds from
// it; summary.json records the rig.
#include <cstdint>

#include "harness/experiment.hpp"
#include "harness/scenario.hpp"
#include "sim/world.hpp"

namespace oac::harness {

// The stereo rig a run uses: the experiment's own rig (Experiment::default_camera)
// when it has one, with every `cameras.stereo` key the file gives taken from the
// file; else the file's rig over the general defaults.
sim::StereoCameraSpec effective_camera(const Scenario& s, const Experiment& e);

// The workcell a run builds: the scenario's, with effective_camera's rig,
// changed by the experiment's prepare_workcell.
sim::WorkcellSpec workcell_spec(const Scenario& s, const Experiment& e, const Params& params);

// That workcell compiled with the run seed's "model" stream (the object types
// a randomiser draws), as run_scenario compiles it.
sim::Workcell run_workcell(const Scenario& s, const Experiment& e, const Params& params, std::uint64_t run_seed);

}  // namespace oac::harness
