#pragma once
// The scene every foundation benchmark measures (issue 2, section 7): the
// workcell on the foam floor with 10 randomised objects from the evaluation
// set, the arm held at home by the session's controller, settled for 3 s of
// simulated time before anything is timed.
#include <mujoco/mujoco.h>

#include <cstdint>
#include <string>

#include "core/rng.hpp"
#include "skills/session.hpp"
#include "robot/rx60.hpp"
#include "sim/stepper.hpp"
#include "sim/world.hpp"

namespace oac::bench {

inline constexpr std::uint64_t kSceneSeed = 1;
inline constexpr double kSettleSeconds = 3.0;

inline sim::WorkcellSpec ten_object_spec() {
  sim::WorkcellSpec spec;
  spec.scene.floor = "foam";
  sim::RandomiserSpec r;
  r.count = 10;
  r.pool = {"mug", "cup", "plate", "bowl", "glass", "knife", "spoon", "box", "bottle", "can"};
  r.drop_height = 0.10;
  spec.scene.randomiser = r;
  return spec;
}

// The workcell compiled as harness::run_scenario compiles it (the run seed's
// "model" stream), its mjData and the stepper a trial steps it with
// (TrialContext::stepper, here without observers): what a RobotSession drives.
struct HarnessFixture {
  sim::Workcell workcell;
  sim::DataPtr data;
  sim::Stepper physics;
  std::uint64_t seed = trial_seed(kSceneSeed, 0);  // trial 0's

  explicit HarnessFixture(const sim::WorkcellSpec& spec)
      : workcell(sim::make_workcell(spec, stream_seed(kSceneSeed, label_hash("model")))),
        data(sim::make_data(workcell.model.get())),
        physics(workcell.model.get(), data.get()) {}
  HarnessFixture(const HarnessFixture&) = delete;
  HarnessFixture& operator=(const HarnessFixture&) = delete;
};

// Drops the objects and lets the scene settle with the arm under control, as
// the `settle` experiment does. Returns the session holding the arm.
inline skills::RobotSession settle_scene(HarnessFixture& f) {
  mj_resetData(f.workcell.model.get(), f.data.get());
  skills::RobotSession session(f.physics, robot::kHome);
  Rng layout(f.seed, "layout");
  sim::place_random_objects(f.workcell, f.data.get(), layout);
  mj_forward(f.workcell.model.get(), f.data.get());
  session.hold(kSettleSeconds);
  return session;
}

// "mug, glass, ...; 123 geoms, 42 contacts": what was measured, for the
// benchmark's context block (the objects drawn depend on the object pool and
// on the generators in src/sim, which change as the project grows).
inline std::string describe_scene(const HarnessFixture& f) {
  std::string text;
  const auto& objects = f.workcell.objects;
  for (std::size_t i = objects.size() - static_cast<std::size_t>(f.workcell.n_random_objects); i < objects.size(); ++i)
    text += (text.empty() ? "" : ", ") + objects[i].type;
  return text + "; " + std::to_string(f.workcell.model->ngeom) + " geoms, " + std::to_string(f.data->ncon) +
         " contacts after settling " + std::to_string(kSettleSeconds).substr(0, 3) + " s";
}

}  // namespace oac::bench
