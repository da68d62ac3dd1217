// The two exploration experiments of issue 7 end to end through the CLI:
// [D]'s active surface exploration (appendix's PI cycle) and the deliverable
// §2's F/T haptics (weight, open or closed). Each asserts what a wrong
// controller, a wrong sign or readings from the wrong source would break.
#include <gtest/gtest.h>

#include <cmath>
#include <Eigen/Core>

#include <fstream>

#include "cli_run.hpp"

namespace oac {
namespace {

std::filesystem::path shipped(const std::string& name) {
  return std::filesystem::path(OACBENCH_TEST_DATA).parent_path().parent_path() / "scenarios" / "tactile" / name;
}

nlohmann::json run_one(const std::string& name, const std::string& yaml) {
  const auto dir = test::fresh_dir("tactile_exploration", name);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / (name + ".yaml")) << yaml;
  EXPECT_EQ(test::run_cli({"run", (dir / (name + ".yaml")).string(), "--out", (dir / "out").string(), "-j", "1"}), 0);
  const auto r = test::records(dir / "out" / "trials.jsonl", true);
  EXPECT_EQ(r.size(), 1u);
  return r.empty() ? nlohmann::json{} : r[0];
}

// A flat plate tilted 15 deg about y: its outward normal is (sin 15, 0, cos 15).
std::string tilted_plate(const std::string& extra_params) {
  return "experiment: surface_exploration\n"
         "robot: tactile_probe\n"
         "scene:\n"
         "  floor: hard\n"
         "  storage_box: false\n"
         "  objects:\n"
         "    - {type: thin_plate, name: plate, fixed: true, size: {length: 0.2, width: 0.15, thickness: 0.01}, "
         "pose: {position: [0.45, 0.0, -0.22], rpy_deg: [0, 15, 0]}}\n"
         "params:\n"
         "  surface_object: plate\n"
         "  start_x: 0.45\n"
         "  start_y: 0.0\n"
         "  start_z: -0.205\n"
         "  lines: 1\n"
         "  steps_per_line: 3\n"
         "  heading_deg: 90\n" +
         extra_params + "trials: 1\nseed: 31\n";
}

TEST(TactileExploration, PiCycleFindsATiltedPlanesNormal) {
  const auto t = run_one("plate", tilted_plate(""));
  ASSERT_EQ(t["status"], "ok");
  EXPECT_EQ(t["metrics"]["points"].get<double>(), 3.0);
  EXPECT_EQ(t["metrics"]["failed_alignments"].get<double>(), 0.0);
  // The start is tool-down, 15 deg off: the alignment loop must turn the
  // sensor onto the plane's normal (checked here against the plane itself,
  // not the experiment's own scoring).
  const Eigen::Vector3d truth(std::sin(15 * M_PI / 180), 0, std::cos(15 * M_PI / 180));
  for (const auto& point : t["details"]["fig7"]) {
    const Eigen::Vector3d n(point["normal"][0].get<double>(), point["normal"][1].get<double>(), point["normal"][2].get<double>());
    EXPECT_LT(std::acos(std::min(1.0, n.dot(truth))) * 180 / M_PI, 3.0);
    // The force loop held f_d (1.5 N) on the sensor's reading and on the tip.
    EXPECT_NEAR(point["force_n"].get<double>(), 1.5, 0.15);
    EXPECT_NEAR(point["true_force_n"].get<double>(), 1.5, 0.5);  // one step's contact force, not the cycle's mean
  }
  EXPECT_LT(t["metrics"]["point_error_mm"].get<double>(), 0.5);
}

TEST(TactileExploration, NoPointWhenTheSensorCannotReadTheTargetForce) {
  // The break force above f_d: the element reads nothing below 3 N, so the
  // force loop never sees 1.5 N and no point may be stored. A controller fed
  // from the true contact forces would store them anyway.
  const auto t = run_one("blind", tilted_plate("  break_force_n: 3.0\n  max_align_s: 2.0\n"));
  ASSERT_EQ(t["status"], "ok");
  EXPECT_EQ(t["metrics"]["points"].get<double>(), 0.0);
  EXPECT_EQ(t["metrics"]["failed_alignments"].get<double>(), 3.0);
}

TEST(TactileExploration, UpsideDownBowlWithin2mmAnd10Degrees) {
  std::ifstream in(shipped("surface_exploration.yaml"));
  std::string yaml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  yaml.replace(yaml.find("\nparams:\n"), 9, "\nparams:\n  lines: 1\n");
  yaml = yaml.substr(0, yaml.find("\nexpect:")) + "\n";
  yaml.replace(yaml.find("trials: 3"), 9, "trials: 1");
  const auto t = run_one("bowl", yaml);
  ASSERT_EQ(t["status"], "ok");
  const auto& m = t["metrics"];
  EXPECT_GE(m["points"].get<double>(), 8.0);
  EXPECT_LT(m["point_error_mm"].get<double>(), 2.0);
  EXPECT_LT(m["normal_error_deg"].get<double>(), 10.0);
  // The line runs over the flat top and down the wall: both normals appear.
  double lowest_nz = 1;
  for (const auto& point : t["details"]["fig7"]) lowest_nz = std::min(lowest_nz, point["normal"][2].get<double>());
  EXPECT_LT(lowest_nz, std::cos(25 * M_PI / 180));
}

std::string haptics(const std::string& params) {
  std::ifstream in(shipped("ft_haptics.yaml"));
  std::string yaml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto params_at = yaml.find("\nparams:\n");
  return yaml.substr(0, params_at) + "\nparams:\n" + params + "trials: 1\nseed: 32\n";
}

TEST(FtHaptics, WeighsAKnownMassAndTellsACanFromATin) {
  const auto t = run_one("ft", haptics("  weigh_objects: box_900g\n  probe_objects: can, tin\n"));
  ASSERT_EQ(t["status"], "ok");
  const auto& w = t["details"]["weighings"];
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0]["status"], "ok");
  EXPECT_NEAR(w[0]["estimate_g"].get<double>(), 900.0, 5.0);
  const auto& p = t["details"]["probes"];
  ASSERT_EQ(p.size(), 2u);
  EXPECT_FALSE(p[0]["decided_open"].get<bool>());  // the can: stopped on its lid, 4 mm under the rim
  EXPECT_NEAR(p[0]["depth_mm"].get<double>(), 4.0, 2.0);
  EXPECT_TRUE(p[1]["decided_open"].get<bool>());   // the tin: nothing stops the fingers below its rim
  // The rim was found by touch where it is (tin: 80 mm high).
  EXPECT_NEAR(p[1]["rim_tip_z_m"].get<double>(), -0.25 + 0.080, 0.002);
  EXPECT_EQ(t["metrics"]["open_closed_accuracy"].get<double>(), 1.0);
  // What the robot was told, not sensed, is on the record.
  EXPECT_EQ(t["details"]["observation"]["object_location"], "oracle");
  EXPECT_EQ(t["details"]["observation"]["scene_knowledge"], "oracle");
  EXPECT_EQ(t["details"]["observation"]["top_reference"], "rim_probe");
}

// Told only the poses the scenario gives (the objects settle a little on the
// foam), the robot still weighs the box and tells the can from the tin.
TEST(FtHaptics, AtTheScenariosPosesTheAnswersStand) {
  const auto t = run_one("ft_scene", haptics("  weigh_objects: box_900g\n  probe_objects: can, tin\n  object_location: scene\n"));
  ASSERT_EQ(t["status"], "ok");
  EXPECT_EQ(t["details"]["observation"]["object_location"], "scene");
  EXPECT_NEAR(t["details"]["weighings"][0]["estimate_g"].get<double>(), 900.0, 5.0);
  EXPECT_EQ(t["metrics"]["open_closed_accuracy"].get<double>(), 1.0);
}

TEST(FtHaptics, OracleTopGivesTheSameAnswers) {
  const auto t = run_one("ft_oracle", haptics("  weigh_objects: \"\"\n  probe_objects: can, tin\n  top_reference: oracle\n"));
  ASSERT_EQ(t["status"], "ok");
  EXPECT_EQ(t["metrics"]["open_closed_accuracy"].get<double>(), 1.0);
  EXPECT_TRUE(t["details"]["probes"][0]["rim_tip_z_m"].is_null());  // no rim touch in this mode
}

}  // namespace
}  // namespace oac
