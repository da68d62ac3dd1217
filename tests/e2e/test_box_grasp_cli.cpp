// The `box_grasp` experiment end to end ([C] §IV-B adapted, docs/boxes.md): a
// box on the floor seen through dense stereo, decomposed and grasped in physics.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using oac::test::records;
using oac::test::run_cli;

fs::path fresh_dir(const std::string& name) { return oac::test::fresh_dir("box_grasp", name); }

}  // namespace

TEST(BoxGrasp, TeaBoxOnTheFloorIsGraspedFromDenseStereo) {
  const auto dir = fresh_dir("single_box");
  ASSERT_EQ(run_cli({"run", std::string(OACBENCH_TEST_DATA) + "/box_grasp/single_box.yaml", "--out", dir.string()}), 0);
  const auto rs = records(dir / "trials.jsonl", false);
  ASSERT_EQ(rs.size(), 1u);
  const auto& r = rs[0];
  ASSERT_EQ(r["status"], "ok") << r.dump();
  const auto& m = r["metrics"];
  // The camera path: one cluster, and it is the box.
  EXPECT_EQ(m["clusters"], 1.0);
  EXPECT_EQ(m["objects_found"], 1.0);
  EXPECT_GE(m["boxes"].get<double>(), 1.0);
  EXPECT_GT(m["cloud_points"].get<double>(), 10000.0);
  EXPECT_LT(m["centre_error_mm"].get<double>(), 15.0);
  EXPECT_GE(m["hypotheses_first_cycle"].get<double>(), 1.0);
  // In physics: the first attempt is a box grasp that lifts the tea box.
  const auto& attempts = r["details"]["attempts"];
  ASSERT_GE(attempts.size(), 1u);
  EXPECT_EQ(attempts[0]["label"], "box");
  EXPECT_EQ(attempts[0]["outcome"], "success") << attempts[0].dump();
  bool lifted = false;
  for (const auto& o : attempts[0]["lifted_truth"]) lifted |= o == "tea_box";
  EXPECT_TRUE(lifted);
  // The attempt's record says where it grasped: over the tea box (its origin is the
  // bottom centre; a top grasp across a 10 x 5 x 6 cm box is within its footprint), the
  // TCP above the box's floor and the closing axis a unit vector.
  EXPECT_EQ(attempts[0]["nearest_object_truth"], "tea_box");
  const auto& off = attempts[0]["tcp_from_nearest_object_m"];
  EXPECT_LT(std::hypot(off[0].get<double>(), off[1].get<double>()), 0.05) << off.dump();
  EXPECT_GT(off[2].get<double>(), 0.0) << off.dump();
  const auto& ax = attempts[0]["closing_axis"];
  EXPECT_NEAR(std::hypot(ax[0].get<double>(), ax[1].get<double>(), ax[2].get<double>()), 1.0, 1e-9);
  EXPECT_GE(m["successful"].get<double>(), 1.0);
  EXPECT_EQ(m["objects_in_storage_truth"], 1.0);
  EXPECT_GT(m["success_rate"].get<double>(), 0.0);
  ASSERT_TRUE(r["images"].is_array());
  EXPECT_NE(r["images"][0].get<std::string>().find("_boxes.png"), std::string::npos);
}
