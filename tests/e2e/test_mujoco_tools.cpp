// A run's model (DIR/workcell.xml) opens in MuJoCo anywhere: the run folder
// copied to another place, the file loaded from a third folder by MuJoCo's C
// API (mj_loadXML) and by the environment's Python (the mujoco module, as
// `python -m mujoco.viewer --mjcf=...` loads it) gives the model the run
// simulated: the same sizes, bodies and geoms. workcell.xml is the run's
// compiled spec saved as MJCF, without includes and with its meshes written
// in it (docs/architecture.md, "Open a run's model in MuJoCo's viewer").
//
// It once included mjcf/ by absolute paths, which MuJoCo put under the
// model's own folder, so no run's model loaded at all; and a default class
// whose geom had type "mesh" but no mesh (tactile_tip in
// mjcf/scenes/defaults.xml) made MuJoCo 2.2.2's XML writer abort.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/command_support.hpp"
#include "core/paths.hpp"
#include "cli_run.hpp"
#include "harness/run_workcell.hpp"

namespace fs = std::filesystem;

namespace {

using ModelPtr = std::unique_ptr<mjModel, void (*)(mjModel*)>;

ModelPtr load(const fs::path& file) {
  char error[1024] = "";
  mjModel* m = mj_loadXML(file.string().c_str(), nullptr, error, sizeof error);
  EXPECT_NE(m, nullptr) << file << ": " << error;
  return ModelPtr(m, mj_deleteModel);
}

// Changes the working folder for a scope.
class InFolder {
 public:
  explicit InFolder(const fs::path& dir) : previous_(fs::current_path()) { fs::current_path(dir); }
  ~InFolder() { fs::current_path(previous_); }
  InFolder(const InFolder&) = delete;
  InFolder& operator=(const InFolder&) = delete;
 private:
  fs::path previous_;
};

// What the comparison looks at, one line each: the sizes, then every body's
// and every geom's name in id order.
std::string summary(int nq, int nv, int nbody, int ngeom, int nmesh, const std::vector<std::string>& bodies,
                    const std::vector<std::string>& geoms) {
  std::ostringstream o;
  o << "nq " << nq << "\nnv " << nv << "\nnbody " << nbody << "\nngeom " << ngeom << "\nnmesh " << nmesh << "\n";
  for (const auto& b : bodies) o << "body " << b << "\n";
  for (const auto& g : geoms) o << "geom " << g << "\n";
  return o.str();
}

std::string summary(const mjModel* m) {
  std::vector<std::string> bodies, geoms;
  for (int b = 0; b < m->nbody; ++b) bodies.push_back(mj_id2name(m, mjOBJ_BODY, b) ? mj_id2name(m, mjOBJ_BODY, b) : "");
  for (int g = 0; g < m->ngeom; ++g) geoms.push_back(mj_id2name(m, mjOBJ_GEOM, g) ? mj_id2name(m, mjOBJ_GEOM, g) : "");
  return summary(m->nq, m->nv, m->nbody, m->ngeom, m->nmesh, bodies, geoms);
}

// The same summary, written by the environment's Python from its own MuJoCo.
constexpr const char* kPythonSummary =
    "import sys, mujoco\n"
    "m = mujoco.MjModel.from_xml_path(sys.argv[1])\n"
    "print('nq', m.nq); print('nv', m.nv); print('nbody', m.nbody); print('ngeom', m.ngeom); print('nmesh', m.nmesh)\n"
    "for b in range(m.nbody): print('body', m.body(b).name)\n"
    "for g in range(m.ngeom): print('geom', m.geom(g).name)\n";

void expect_run_model_opens_elsewhere(const std::string& scenario_name) {
  const fs::path scenario = fs::path(OACBENCH_SOURCE_DIR) / "scenarios" / scenario_name;
  const std::string tag = fs::path(scenario_name).stem().string();
  const fs::path run = oac::test::fresh_dir("mujoco_tools", tag + "_run");
  ASSERT_EQ(oac::test::run_cli({"run", scenario.string(), "--out", run.string(), "--trials", "1", "--jobs", "1"}), 0);
  ASSERT_TRUE(fs::exists(run / "workcell.xml"));

  // The model the run simulated, built again from the scenario as the run builds it.
  const oac::app::Loaded loaded = oac::app::load_checked(scenario);
  const oac::sim::Workcell workcell =
      oac::harness::run_workcell(loaded.scenario, *loaded.experiment, loaded.params, loaded.scenario.seed);
  const std::string expected = summary(workcell.model.get());

  // Nothing outside the run folder: no include, and any file the model names
  // (a mesh, a texture) lies beside it by a relative path. The checkout is
  // still where it was, so only this says the model would open on another
  // machine too.
  const std::string text = oac::read_text_file(run / "workcell.xml");
  EXPECT_EQ(text.find("<include"), std::string::npos);
  for (auto at = text.find(" file=\""); at != std::string::npos; at = text.find(" file=\"", at + 1)) {
    const auto start = at + 7;
    const fs::path named = text.substr(start, text.find('"', start) - start);
    EXPECT_TRUE(named.is_relative()) << named;
    EXPECT_TRUE(fs::exists(run / named)) << named;
  }

  // The run folder elsewhere, the original gone, and the file loaded from a third folder.
  const fs::path copy = oac::test::fresh_dir("mujoco_tools", tag + "_copied") / "run";
  fs::create_directories(copy.parent_path());
  fs::copy(run, copy, fs::copy_options::recursive);
  fs::remove_all(run);
  const fs::path elsewhere = oac::test::fresh_dir("mujoco_tools", tag + "_elsewhere");
  fs::create_directories(elsewhere);
  {
    InFolder here(elsewhere);
    const ModelPtr model = load(copy / "workcell.xml");
    ASSERT_TRUE(model);
    EXPECT_EQ(summary(model.get()), expected);
  }
  const fs::path script = elsewhere / "summary.py";
  {
    std::ofstream(script) << kPythonSummary;
  }
  const auto python = oac::test::run_shell_captured(
      std::string("'") + OACBENCH_PYTHON + "' '" + script.string() + "' '" + (copy / "workcell.xml").string() + "'",
      elsewhere);
  ASSERT_EQ(python.exit_code, 0) << python.output;
  EXPECT_EQ(python.output, expected);
  fs::remove_all(copy.parent_path());
  fs::remove_all(elsewhere);
}

}  // namespace

// Objects settling on the hard floor beside the RX60 with the PG70.
TEST(MujocoTools, ARunsModelOpensFromAnotherFolderInCAndInPython) {
  expect_run_model_opens_elsewhere("settle/hard_floor_placed.yaml");
}

// A scene of objects whose round walls are drawn as meshes, on the RX60 with the PG70.
TEST(MujocoTools, ARunsModelWithObjectMeshesOpensElsewhere) {
  expect_run_model_opens_elsewhere("circle_grasp/single/bowl.yaml");
}

TEST(MujocoTools, ARunsModelSavesAndLoadsAgainAsXml) {
  const fs::path dir = oac::test::fresh_dir("mujoco_tools", "save_load");
  const fs::path scenario = fs::path(OACBENCH_SOURCE_DIR) / "scenarios/tactile/calibration.yaml";
  ASSERT_EQ(oac::test::run_cli({"run", scenario.string(), "--out", dir.string(), "--trials", "1", "--jobs", "1"}), 0);
  {
    InFolder here(dir);
    const ModelPtr original = load("workcell.xml");
    ASSERT_TRUE(original);
    char error[1024] = "";
    ASSERT_EQ(mj_saveLastXML("saved.xml", original.get(), error, sizeof error), 1) << error;
    const ModelPtr saved = load("saved.xml");
    ASSERT_TRUE(saved);
    ASSERT_EQ(saved->ngeom, original->ngeom);
    const int tip = mj_name2id(original.get(), mjOBJ_GEOM, "tac_probe_0_tip");
    ASSERT_GE(tip, 0);
    EXPECT_EQ(original->geom_type[tip], mjGEOM_MESH);
    for (int g = 0; g < original->ngeom; ++g) {
      EXPECT_EQ(saved->geom_type[g], original->geom_type[g]) << "geom " << g;
      EXPECT_EQ(saved->geom_dataid[g], original->geom_dataid[g]) << "geom " << g;
    }
  }
  fs::remove_all(dir);
}
