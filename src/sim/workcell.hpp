#pragma once
// A workcell description (what a scenario's robot, cameras and scene say) and
// its assembly into one model spec (sim/model_builder.hpp). No geometry is invented here that the
// mjcf/ fragments or the object generators do not define.
#include <mujoco/mujoco.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/model_builder.hpp"
#include "sim/objects.hpp"

namespace oac::sim {

struct StereoCameraSpec {
  std::string name = "bumblebee2";
  std::string lens = "65deg";               // "65deg" (default) or "43deg"
  int width = 1024;
  int height = 768;
  double baseline = 0.120;                  // m
  // Rig pose in the robot base frame: position and a point it looks at (the
  // rig's image X axis stays horizontal).
  std::array<double, 3> position{1.30, -0.45, 0.85};
  std::array<double, 3> look_at{0.32, 0.0, -0.08};
  double znear = 0.05;                      // m
  double zfar = 5.0;                        // m
};

// The horizontal field of view of a Bumblebee2 lens and MuJoCo's fovy for it.
double bumblebee2_hfov_deg(const std::string& lens);
double fovy_deg(double hfov_deg, int width, int height);

struct RandomiserSpec {
  int count = 0;
  std::vector<std::string> pool;            // object type names
  std::array<double, 2> region_min{0.30, -0.30};  // x, y in the robot base frame
  std::array<double, 2> region_max{0.65, 0.30};
  double drop_height = 0.12;                // m above the floor of the lowest point
  double upright_probability = 0.7;         // share of drops upright (else tilted 17-180 deg)
  std::optional<std::uint64_t> seed;        // fixed layout for every trial when set
};

struct SceneSpec {
  std::string floor = "foam";               // "foam" or "hard"
  bool storage_box = true;
  std::vector<ObjectInstance> objects;
  std::optional<RandomiserSpec> randomiser;
};

struct WorkcellSpec {
  std::string robot = "rx60_pg70";          // a robot bundle name
  StereoCameraSpec camera;
  SceneSpec scene;
  double timestep = 0.001;                  // s: the real controller ran at 1 kHz
  // A rigid payload held at the TCP (kg, 0: none), for tracking tests; it does
  // not collide.
  double tool_payload_kg = 0;
  // MuJoCo's noslip iterations (0: off). Stuck friction in MuJoCo's soft
  // contacts creeps at a speed set by the tangential load; noslip holds a stuck
  // contact where it is (docs/tactile.md, the footnote's push).
  int noslip_iterations = 0;
};

// Geometry of the cell that several modules need (estimates, docs/models.md).
struct CellLayout {
  static constexpr double floor_z = -0.25;          // floor surface in the robot base frame
  static constexpr double workspace_min[3] = {0.15, -0.75, -0.25};
  static constexpr double workspace_max[3] = {0.85, 0.75, 0.60};
  static constexpr double storage_box_center[2] = {0.05, -0.55};
};

struct RobotBundle {
  std::string name;
  std::string description;
  // Its chain parts, arm first, each mounted where the previous one left
  // its tool mount: names of chain_part().
  std::vector<std::string> chain;
};
const std::vector<RobotBundle>& robot_bundles();
const RobotBundle* find_robot_bundle(const std::string& name);

// The builder of a chain part by name: a part written in C++ when one is
// registered under the name, otherwise the MJCF part mjcf/NAME.xml (with
// NAME.top.xml; model_builder.hpp's mjcf_part).
ChainPartBuilder chain_part(const std::string& name);

// Adds the bundle's chain under `mount` (arm first); returns the last part's
// tool mount, or nullptr when its last part ends the chain.
mjsBody* add_robot_chain(mjSpec* spec, mjsBody* mount, const RobotBundle& bundle);

// The workcell as a model spec, not yet compiled. Objects of a randomised
// scene are placed at their pre-drop poses by place_random_objects, not here.
SpecPtr build_spec(const WorkcellSpec& spec);

// The workcell's MJCF: its spec compiled and saved (spec_xml), without
// includes, its asset files named by their absolute paths.
std::string build_mjcf(const WorkcellSpec& spec);

// Object instances a randomiser adds to the model: types, sizes and colours
// drawn from `model_seed` (so every trial shares one mjModel); poses are drawn
// per trial by the settle code.
std::vector<ObjectInstance> randomiser_objects(const RandomiserSpec& r, std::uint64_t model_seed);

// The model of a workcell with its MJCF text, and where its objects live.
struct Workcell {
  WorkcellSpec spec;
  std::string xml;                          // the compiled spec saved as MJCF (spec_xml): opens anywhere
  // The files its assets read (a texture image), which go beside it: xml
  // names each as its saved_as (kAssetFolder/NAME).
  std::vector<AssetFile> asset_files;
  ModelPtr model;
  std::vector<ObjectInstance> objects;      // every object in the model, scene then randomised
  std::vector<int> object_body;             // body id per object
  std::vector<int> object_qpos;             // qpos address of its free joint, -1 if fixed
  std::vector<int> object_dof;              // dof address of its free joint, -1 if fixed
  int n_random_objects = 0;                 // the last n objects come from the randomiser
};

// Where a run's model finds its asset files, beside DIR/workcell.xml.
inline constexpr const char* kAssetFolder = "workcell_assets";

// Builds and compiles the workcell. `model_seed` draws the randomiser's object
// types and sizes.
Workcell make_workcell(const WorkcellSpec& spec, std::uint64_t model_seed);

}  // namespace oac::sim
