// MuJoCo's own tools load a run's model (DIR/workcell.xml): mujoco-testxml,
// and the steps it takes (mj_loadXML, mj_saveLastXML, load the saved file
// again) in this process. A default class whose geom had type "mesh" but no
// mesh (tactile_tip in mjcf/scenes/defaults.xml) made MuJoCo 2.2.2's XML
// writer throw an mjCError nobody catches, so every run's model aborted there.
//
// Both load the file by its bare name from its own folder: MuJoCo 2.2.2 puts
// the model file's folder in front of every <include> name, absolute ones
// too, and a run's workcell.xml includes mjcf/ by absolute paths.
#include <gtest/gtest.h>
#include <unistd.h>

#include <mujoco/mujoco.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli_run.hpp"

namespace fs = std::filesystem;

namespace {

// A run of the tactile probe: its tip is the mesh geom of class tactile_tip.
fs::path probe_run(const std::string& name) {
  const fs::path dir = oac::test::fresh_dir("mujoco_tools", name);
  const fs::path scenario = fs::path(OACBENCH_SOURCE_DIR) / "scenarios/tactile/calibration.yaml";
  EXPECT_EQ(oac::test::run_cli({"run", scenario.string(), "--out", dir.string(), "--trials", "1", "--jobs", "1"}), 0);
  EXPECT_TRUE(fs::exists(dir / "workcell.xml"));
  return dir;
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

using ModelPtr = std::unique_ptr<mjModel, void (*)(mjModel*)>;

ModelPtr load(const char* file) {
  char error[1024] = "";
  mjModel* m = mj_loadXML(file, nullptr, error, sizeof error);
  EXPECT_NE(m, nullptr) << file << ": " << error;
  return ModelPtr(m, mj_deleteModel);
}

}  // namespace

TEST(MujocoTools, TestxmlLoadsARunsModel) {
  if (oac::test::run_shell_captured("command -v mujoco-testxml").exit_code != 0)
    GTEST_SKIP() << "mujoco-testxml is not installed (Debian's libmujoco-samples; tools/setup.sh installs it)";
  const fs::path dir = probe_run("testxml");
  const auto testxml = oac::test::run_shell_captured("mujoco-testxml workcell.xml", dir);
  const std::string& log = testxml.output;
  ASSERT_NE(testxml.exit_code, -1) << "mujoco-testxml did not exit normally:\n" << log;
  EXPECT_EQ(testxml.exit_code, 0) << log;
  EXPECT_EQ(log.find("terminate"), std::string::npos) << log;
  // It got as far as comparing the loaded model with the one it saved.
  EXPECT_NE(log.find("Comparison of original and saved model"), std::string::npos) << log;
  fs::remove_all(dir);
}

TEST(MujocoTools, ARunsModelSavesAndLoadsAgainAsXml) {
  const fs::path dir = probe_run("save_load");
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
