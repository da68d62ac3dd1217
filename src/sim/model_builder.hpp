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
#include <functional>
#include <memory>
#include <string>
#include <vector>


namespace oac::sim {

using ModelPtr = std::shared_ptr<const mjModel>;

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

// The spec as MJCF text (mj_saveXMLString), the model as compiled. It has no
// includes: the defaults, assets and attached parts are all written out.
std::string spec_xml(const mjSpec* spec);

// A file an asset of a saved model is read from: where it is now, and its
// path relative to the saved model's folder.
struct AssetFile {
  std::filesystem::path source;
  std::string saved_as;
};

// Makes a spec's saved MJCF find the files of its assets (textures, meshes,
// height fields, skins) beside itself: each such asset's file becomes
// FOLDER/NAME (its file name), and the files to copy there are returned.
// Relative files are resolved as MuJoCo resolves them, against the folder of
// the spec's model file and the compiler's texture or mesh folder. Call it
// after compiling: the compiled model has read the files already. With an
// empty `folder`, each file is named by its absolute path instead (a model
// compiled from the saved text in this process).
std::vector<AssetFile> relocate_asset_files(mjSpec* spec, const std::string& folder);

// Small setters for the spec's value types.
void set_name(mjsElement* element, const std::string& name);
void set_string(mjString* target, const std::string& text);
inline void set3(double target[3], const std::array<double, 3>& v) {
  target[0] = v[0], target[1] = v[1], target[2] = v[2];
}
inline void set4(double target[4], const std::array<double, 4>& v) {
  target[0] = v[0], target[1] = v[1], target[2] = v[2], target[3] = v[3];
}

// `v` as MJCF text with `digits` significant digits gives it back to MuJoCo's
// parser. The models were written as such text until they became specs; the
// builders keep those values to the bit, so that a model, and every trial run
// on it, stays what it was (10 digits are sub-nanometre at the cell's scale).
double as_written(double v, int digits);
inline std::array<double, 3> as_written(const std::array<double, 3>& v, int digits) {
  return {as_written(v[0], digits), as_written(v[1], digits), as_written(v[2], digits)};
}

// The default class `name` of the spec; throws ModelError when it has none.
mjsDefault* require_default(const mjSpec* spec, const std::string& name);

// One part of a robot chain (arm, sensor, gripper, hand): it adds itself
// under `mount`, the body the previous part left for it (the world body for
// the first), with whatever it needs at the top level (actuators, sensors,
// couplings, assets), and returns the body where the next part goes, or
// nullptr when nothing can follow it.
using ChainPartBuilder = std::function<mjsBody*(mjSpec* spec, mjsBody* mount)>;

// An end part written as a C++ function of the spec and its mount.
ChainPartBuilder end_part(std::function<void(mjSpec*, mjsBody*)> add);

// The chain part of an MJCF file pair under mjcf/: PART.xml, the part's
// elements as they go inside its mount body (a <mujocoinclude> fragment
// whose "<!--@tool-->" marks the body the next part goes in), and the
// optional PART.top.xml, its top-level elements. The two are parsed into a
// spec of their own with the scene defaults and attached to the mount.
ChainPartBuilder mjcf_part(const std::string& part);

// The frame name a chain part leaves where an optional tool payload goes
// ("<!--@payload-->" in an MJCF part); body_at_frame finds its body.
inline constexpr const char* kPayloadFrame = "oacbench_payload_mount";

// The body that holds the frame `name`, or nullptr when the spec has no such
// frame; with `remove`, the frame is deleted (it only marked the place).
mjsBody* body_at_frame(mjSpec* spec, const std::string& name, bool remove);

}  // namespace oac::sim
