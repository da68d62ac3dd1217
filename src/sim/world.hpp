#pragma once
// The MuJoCo model/data split: one read-only mjModel shared by every trial of a
// run (sim::Workcell, workcell.hpp), one mjData per trial. Stepping goes through step() so that divergence is
// caught the same way everywhere.
#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "sim/workcell.hpp"

namespace oac::sim {

// The simulation diverged (bad qacc, NaN state). A trial that throws this ends
// as status `sim_error` with the message.
struct SimDivergence : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A model that MuJoCo refused to compile.
struct ModelError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Installs thread-safe MuJoCo warning/error handlers (warnings are kept per
// thread instead of being written to MUJOCO_LOG.TXT), our contact filter
// (contact_filter.hpp) and the box-box collider below. Idempotent.
void install_mujoco_handlers();

// Box against box through MuJoCo's general convex collider (native CCD with
// multi-contact), not its box-box primitive. Why: MuJoCo 3 rewrote the
// primitive, and on 4.2.0 it drops one point of a resting face contact on
// some steps and finds it again on the next; each return is a kick, and a
// thin object lying across another never comes to rest (a knife's blade
// across a thin plate jitters at 0.005-0.035 rad/s for as long as it runs;
// with the convex collider it rests exactly, as on 2.2.2; docs/engine.md).
// MuJoCo's collision table is global: this holds for every model of the
// process. Idempotent.
void use_convex_collider_for_boxes();

// Compiles MJCF text (includes resolved from absolute paths) into a model.
ModelPtr compile_mjcf(const std::string& xml);

DataPtr make_data(const mjModel* m);

// mj_step with divergence checks: throws SimDivergence on a MuJoCo instability
// warning or a non-finite state.
void step(const mjModel* m, mjData* d, int n = 1);

// The constraint solver's iterations of the last step, summed over the
// constraint islands (MuJoCo keeps one count per island).
int solver_iterations(const mjData* d);

// Puts the randomised objects at random drop poses above the floor, spaced so
// that their bounding spheres do not overlap (then physics settles them).
// `upright_probability` < 0: the randomiser's own (RandomiserSpec).
void place_random_objects(const Workcell& wc, mjData* d, Rng& rng, double upright_probability = -1);

// Kinetic energy of the free objects (J), their highest speed (m/s) and angular speed.
struct ObjectMotion {
  double kinetic_energy = 0;
  double max_linear_speed = 0;
  double max_angular_speed = 0;
};
ObjectMotion object_motion(const Workcell& wc, const mjData* d);

// Names in a model, with a clear error when one is missing.
int require_id(const mjModel* m, mjtObj type, const std::string& name);

// The body on side `side` (0 or 1) of a contact: its geom's, or for a flex
// (geom -1 since MuJoCo 3) the body of the touching vertex, or of the
// touching element's first vertex.
int contact_body(const mjModel* m, const mjContact& c, int side);

}  // namespace oac::sim
