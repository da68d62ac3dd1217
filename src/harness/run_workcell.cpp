#include "harness/run_workcell.hpp"

#include <algorithm>

#include "core/rng.hpp"

namespace oac::harness {

sim::StereoCameraSpec effective_camera(const Scenario& s, const Experiment& e) {
  if (!e.default_camera) return s.workcell.camera;
  // The experiment's rig, with each key the file gives taken from the file.
  sim::StereoCameraSpec camera = *e.default_camera;
  const sim::StereoCameraSpec& file = s.workcell.camera;
  const auto given = [&](const char* key) {
    return std::find(s.camera_keys.begin(), s.camera_keys.end(), key) != s.camera_keys.end();
  };
  if (given("model")) camera.name = file.name;
  if (given("lens")) camera.lens = file.lens;
  if (given("resolution")) {
    camera.width = file.width;
    camera.height = file.height;
  }
  if (given("baseline")) camera.baseline = file.baseline;
  if (given("position")) camera.position = file.position;
  if (given("look_at")) camera.look_at = file.look_at;
  if (given("znear")) camera.znear = file.znear;
  if (given("zfar")) camera.zfar = file.zfar;
  return camera;
}

sim::WorkcellSpec workcell_spec(const Scenario& s, const Experiment& e, const Params& params) {
  sim::WorkcellSpec spec = s.workcell;
  spec.camera = effective_camera(s, e);
  if (e.prepare_workcell) e.prepare_workcell(spec, params);
  return spec;
}

sim::Workcell run_workcell(const Scenario& s, const Experiment& e, const Params& params, std::uint64_t run_seed) {
  return sim::make_workcell(workcell_spec(s, e, params), stream_seed(run_seed, label_hash("model")));
}

}  // namespace oac::harness
