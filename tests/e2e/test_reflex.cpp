// The early grasping reflex end to end through the command line: hypotheses
// from the rendered pair, EGA labels on the attempts, the same numbers for any
// --jobs, [A]'s grouping reduction, and [A]'s reset-the-scene protocol.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path fresh_dir(const std::string& name) { return oac::test::fresh_dir("reflex", name); }
using oac::test::run_cli;
std::vector<json> records(const fs::path& file) { return oac::test::records(file, true); }

std::string data(const std::string& name) { return (fs::path(OACBENCH_TEST_DATA) / "reflex" / name).string(); }

}  // namespace

TEST(Reflex, HypothesesComeFromThePixelsAndRepeatForAnyJobs) {
  const auto a = fresh_dir("jobs1"), b = fresh_dir("jobs2");
  ASSERT_EQ(run_cli({"run", data("box_alone.yaml"), "--out", a.string(), "--jobs", "1"}), 0);
  ASSERT_EQ(run_cli({"run", data("box_alone.yaml"), "--out", b.string(), "--jobs", "2"}), 0);
  const auto ra = records(a / "trials.jsonl"), rb = records(b / "trials.jsonl");
  ASSERT_EQ(ra.size(), 2u);
  EXPECT_EQ(ra, rb);
  double hypotheses = 0, attempts = 0;
  for (const auto& r : ra) {
    ASSERT_EQ(r["status"], "ok") << r.dump();
    const auto& m = r["metrics"];
    // The representation of a box seen at about 1 m: hundreds of 2D
    // primitives (floor texture included), 3D ones, contours. Whether they
    // give hypotheses depends on the pose (a face outline linked round its
    // corners is one contour, with nothing to pair it with).
    EXPECT_GT(m["primitives_2d"].get<double>(), 100);
    EXPECT_GT(m["primitives_3d"].get<double>(), 50);
    EXPECT_GE(m["contours"].get<double>(), 4);
    hypotheses += m["hypotheses_generated"].get<double>();
    attempts += m["attempts"].get<double>();
    EXPECT_LE(m["attempts"].get<double>(), 2.0);
    if (m["accepted"].get<double>() >= 2) {
      EXPECT_EQ(m["attempts"].get<double>(), 2.0);
    }
    for (const auto& att : r["details"]["attempts"]) {
      ASSERT_TRUE(att.contains("ega")) << att.dump();
      const std::string ega = att["ega"];
      EXPECT_TRUE(ega == "EGA1" || ega == "EGA2" || ega == "EGA3" || ega == "EGA4") << ega;
      const std::string o = att["outcome"];
      EXPECT_TRUE(o == "success" || o == "unsuccessful" || o == "unstable" || o == "collision") << o;
    }
    // Each cycle's picture is written for the first trials.
  }
  EXPECT_GT(hypotheses, 0);
  EXPECT_GT(attempts, 0);
  EXPECT_TRUE(fs::exists(a / "images" / "trial0000_cycle00_reflex.png"));
  // The two trials saw the box in different poses, so their representations differ.
  EXPECT_NE(ra[0]["metrics"]["primitives_3d"], ra[1]["metrics"]["primitives_3d"]);
  fs::remove_all(a);
  fs::remove_all(b);
}

// [A] Table 2: grouping cuts the hypothesis count by orders of magnitude
// (927,368 to 3,472 on the three-object scene); the issue asks at least 100x.
TEST(Reflex, GroupingReducesTheThreeObjectHypothesesAHundredFold) {
  const auto dir = fresh_dir("counts");
  ASSERT_EQ(run_cli({"run", data("three_objects_counts.yaml"), "--out", dir.string()}), 0);
  const auto r = records(dir / "trials.jsonl");
  ASSERT_EQ(r.size(), 1u);
  const auto& m = r[0]["metrics"];
  const double no_grouping = m["aarno_count_no_grouping"], grouped = m["aarno_count_gr"];
  const double grouped_pl_col = m["aarno_count_gr_pl_col"];
  EXPECT_GT(grouped_pl_col, 0);
  EXPECT_GE(no_grouping, 100 * m["aarno_count_gr"].get<double>());
  // Each relation only removes pairs.
  EXPECT_LE(m["aarno_count_pl_col"].get<double>(), m["aarno_count_pl"].get<double>());
  EXPECT_LE(m["aarno_count_pl"].get<double>(), no_grouping);
  EXPECT_LE(grouped_pl_col, m["aarno_count_gr_pl"].get<double>());
  EXPECT_LE(m["aarno_count_gr_pl"].get<double>(), grouped);
  // aarno2007 with grouping generated as many as it counted, at most.
  EXPECT_LE(m["hypotheses_first_cycle"].get<double>(), grouped_pl_col);
  fs::remove_all(dir);
}

// reset_scene_after_attempt: one cycle tests its list; the objects are back
// where they were after every attempt, so nothing stays in the storage box.
TEST(Reflex, ResetSceneTestsEveryHypothesisOnTheSameScene) {
  const auto dir = fresh_dir("reset");
  ASSERT_EQ(run_cli({"run", data("reset_scene.yaml"), "--out", dir.string()}), 0);
  const auto r = records(dir / "trials.jsonl");
  ASSERT_EQ(r.size(), 1u);
  const auto& m = r[0]["metrics"];
  EXPECT_EQ(m["cycles"].get<double>(), 1.0);
  EXPECT_EQ(m["attempts"].get<double>(), 3.0);
  EXPECT_EQ(m["objects_in_storage_truth"].get<double>(), 0.0);
  fs::remove_all(dir);
}

// oracle_edges: the same reflex on primitives sampled from the true edges
// (every one lies on the box), so perception errors are out of the loop.
TEST(Reflex, OracleEdgesFeedTheSameReflex) {
  const auto dir = fresh_dir("oracle_edges");
  ASSERT_EQ(run_cli({"run", data("box_oracle_edges.yaml"), "--out", dir.string()}), 0);
  const auto r = records(dir / "trials.jsonl");
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(r[0]["status"], "ok") << r[0].dump();
  const auto& m = r[0]["metrics"];
  EXPECT_GT(m["primitives_3d"].get<double>(), 20);
  EXPECT_GE(m["contours"].get<double>(), 4);
  EXPECT_GT(m["hypotheses_generated"].get<double>(), 0);
  EXPECT_EQ(m["attempts"].get<double>(), 1.0);
  fs::remove_all(dir);
}
