// Issue 5 end to end: circles found in the rendered pair and scored against
// the scene's true circles, brim grasps executed in physics, the same numbers
// for any --jobs; and the scorer's matching rules on their own.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include "cli_run.hpp"
#include "experiments/circle_scoring.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace oac;

namespace {

fs::path fresh_dir(const std::string& name) { return oac::test::fresh_dir("circles", name); }
using oac::test::run_cli;
std::vector<json> records(const fs::path& file) { return oac::test::records(file, true); }

std::string data(const std::string& name) { return (fs::path(OACBENCH_TEST_DATA) / "circles" / name).string(); }

experiments::TrueCircle brim(const Eigen::Vector3d& c, double outer, double inner, double visible = 1.0) {
  experiments::TrueCircle t;
  t.centre = c;
  t.outer_radius = outer;
  t.inner_radius = inner;
  t.brim = true;
  t.name = "brim";
  t.visible_fraction = visible;
  return t;
}

}  // namespace

TEST(CircleScoring, MatchesEachTrueCircleOnceAndCountsTheRest) {
  std::vector<experiments::TrueCircle> truth{brim({0.4, 0, -0.15}, 0.040, 0.036), brim({0.5, 0.1, -0.18}, 0.033, 0.031),
                                             brim({0.6, -0.1, -0.2}, 0.05, 0.046, 0.3)};  // mostly hidden
  experiments::TrueCircle foot = brim({0.4, 0, -0.25}, 0.040, 0.040);
  foot.brim = false;
  foot.name = "foot";
  truth.push_back(foot);
  const Eigen::Vector3d tilt = Eigen::AngleAxisd(3 * M_PI / 180, Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitZ();
  std::vector<experiments::CircleEstimate> found{
      {{0.402, 0, -0.15}, -tilt, 0.0362},          // the first brim's inner face, normal flipped: same plane
      {{0.4005, 0, -0.15}, Eigen::Vector3d::UnitZ(), 0.0399},  // a second detection of it, closer
      {{0.4, 0, -0.25}, Eigen::Vector3d::UnitZ(), 0.040},     // the foot: not false, not recall
      {{0.7, 0.3, -0.2}, Eigen::Vector3d::UnitZ(), 0.03},     // nothing there
      {{0.5, 0.1, -0.18}, Eigen::Vector3d::UnitX(), 0.033}};  // the second brim's place, wrong plane
  const auto s = experiments::score_circles(truth, found);
  EXPECT_EQ(s.visible_brims, 2);  // the hidden one does not count for recall
  EXPECT_EQ(s.detected_brims, 1);
  EXPECT_EQ(s.detection_of_truth[0], 1);  // the closer centre takes it
  EXPECT_EQ(s.detections[0].truth, -1);
  EXPECT_EQ(s.duplicates, 1);
  EXPECT_EQ(s.detections[2].truth, 3);
  EXPECT_EQ(s.false_circles, 2);  // nowhere, and the wrong plane
  EXPECT_NEAR(s.detections[1].centre_error, 0.0005, 1e-12);
  EXPECT_NEAR(s.detections[1].radius_error, 0.0001, 1e-12);  // to the outer face
  const auto only_inner = experiments::score_circles(truth, {found[0]});
  EXPECT_NEAR(only_inner.detections[0].radius_error, 0.0002, 1e-12);  // to the inner face
  EXPECT_NEAR(only_inner.detections[0].normal_error_deg, 3.0, 1e-9);
}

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
      EXPECT_EQ(at["strategy"], "brim");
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
