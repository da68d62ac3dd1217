#pragma once
// The one model builder: every model oacbench simulates is put together as an
// mjSpec (MuJoCo's model editing API) and compiled from it, instead of MJCF
// text written in strings. Hand-written MJCF files under mjcf/ (the robots,
// the F/T sensor, the plain grippers, the scene defaults and assets) are
// parsed into specs and attached; the generated parts (objects, the
// Karlsruhe hand, the tactile fingers, the camera rig, the cell) are built
// with mjs_ calls. What a run writes (workcell.xml) is the spec saved as
// MJCF, self-contained, so that any MuJoCo of the same version opens it.
#include <mujoco/mujoco.h>

#include <array>
#include <filesystem>
#include <memory>
#include <string>

#include "sim/workcell.hpp"  // ModelPtr

namespace oac::sim {

struct SpecDeleter {
  void operator()(mjSpec* s) const { mj_deleteSpec(s); }
};
using SpecPtr = std::unique_ptr<mjSpec, SpecDeleter>;

// An empty spec with the model's name.
SpecPtr new_spec(const std::string& model_name);

// A spec parsed from an MJCF file (its includes resolved beside it). Throws
// ModelError naming the file and MuJoCo's message.
SpecPtr parse_mjcf_file(const std::filesystem::path& file);

// A spec parsed from MJCF text; `what` names it in errors.
SpecPtr parse_mjcf_text(const std::string& xml, const std::string& what);

// Compiles the spec. Throws ModelError with `what` and MuJoCo's message,
// which names the element it rejects.
ModelPtr compile_spec(mjSpec* spec, const std::string& what);

// The spec as MJCF text (mj_saveXMLString), the model as compiled.
std::string spec_xml(const mjSpec* spec);

// Small setters for the spec's value types.
void set_name(mjsElement* element, const std::string& name);
void set_string(mjString* target, const std::string& text);
inline void set3(double target[3], const std::array<double, 3>& v) {
  target[0] = v[0], target[1] = v[1], target[2] = v[2];
}
inline void set4(double target[4], const std::array<double, 4>& v) {
  target[0] = v[0], target[1] = v[1], target[2] = v[2], target[3] = v[3];
}

}  // namespace oac::sim
