// Issue 5 end to end: circles found in the rendered pair and scored against
// the scene's true circles, brim grasps executed in physics, the same numbers
// for any --jobs (the scorer's matching rules on their own are in
// tests/unit/experiments/test_circle_scoring.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path fresh_dir(const std::string& name) { return oac::test::fresh_dir("circles", name); }
using oac::test::run_cli;
std::vector<json> records(const fs::path& file) { return oac::test::records(file, true); }

std::string data(const std::string& name) { return (fs::path(OACBENCH_TEST_DATA) / "circles" / name).string(); }

}  // namespace

TEST(CircleGrasp, BrimsFoundInThePixelsAreGraspedAndRepeatForAnyJobs) {
  const auto a = fresh_dir("jobs1"), b = fresh_dir("jobs2");
  ASSERT_EQ(run_cli({"run", data("mug_can_box.yaml"), "--out", a.string(), "--jobs", "1"}), 0);
  ASSERT_EQ(run_cli({"run", data("mug_can_box.yaml"), "--out", b.string(), "--jobs", "2"}), 0);
  const auto ra = records(a / "trials.jsonl"), rb = records(b / "trials.jsonl");
  ASSERT_EQ(ra.size(), 2u);
  EXPECT_EQ(ra, rb);
  for (const auto& r : ra) {
    ASSERT_EQ(r["status"], "ok") << r.dump();
    const auto& m = r["metrics"];
    // Both brims seen, found within [B]-grade accuracy, nothing false.
    EXPECT_EQ(m["true_brims"], 2.0);
    EXPECT_EQ(m["brims_detected"], 2.0);
    EXPECT_EQ(m["false_circles"], 0.0);
    EXPECT_LT(m["center_error_mm"].get<double>(), 5.0);
    EXPECT_LT(m["radius_error_mm"].get<double>(), 3.0);
    EXPECT_LT(m["normal_error_deg"].get<double>(), 5.0);
    // Brim grasps, executed in physics: the mug comes up and goes to storage.
    const auto& attempts = r["details"]["attempts"];
    ASSERT_GE(attempts.size(), 1u);
    bool mug_lifted = false;
    for (const auto& at : attempts) {
      EXPECT_EQ(at["label"], "brim");
      if (at["outcome"] == "success")
        for (const auto& o : at["lifted_truth"]) mug_lifted |= o == "mug";
    }
    EXPECT_TRUE(mug_lifted);
    EXPECT_GE(m["successful"].get<double>(), 1.0);
    // The detections are drawn per cycle.
    ASSERT_TRUE(r["images"].is_array());
    EXPECT_NE(r["images"][0].get<std::string>().find("_circles.png"), std::string::npos);
    EXPECT_TRUE(fs::exists(a / r["images"][0].get<std::string>()));
  }
}

TEST(CircleGrasp, NoCircleNoAttempt) {
  const auto dir = fresh_dir("boxes");
  ASSERT_EQ(run_cli({"run", data("boxes_only.yaml"), "--out", dir.string()}), 0);
  const auto r = records(dir / "trials.jsonl");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0]["metrics"]["true_brims"], 0.0);
  EXPECT_EQ(r[0]["metrics"]["circles_detected"], 0.0);
  EXPECT_EQ(r[0]["metrics"]["attempts"], 0.0);
  EXPECT_FALSE(r[0]["metrics"].contains("circle_recall"));  // undefined without a brim
}
