// The box decomposition of Huebner et al. [C] §III through the CLI: every
// point in a box, and the same boxes twice (the MVBB and fit-and-split on
// their own: tests/unit/grasp/test_mvbb.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"

TEST(MvbbDecomposition, ThroughTheCliEveryPointInABoxAndRepeatable) {
  const std::filesystem::path scenario = std::filesystem::path(OACBENCH_SOURCE_DIR) / "scenarios" / "mvbb_decomposition" / "duck_t098.yaml";
  std::vector<nlohmann::json> runs;
  for (int k = 0; k < 2; ++k) {
    const auto out = oac::test::fresh_dir("mvbb", "cli" + std::to_string(k));
    ASSERT_EQ(oac::test::run_cli({"run", scenario.string(), "--out", out.string()}), 0);
    const auto trials = oac::test::records(out / "trials.jsonl", false);
    ASSERT_EQ(trials.size(), 1u);
    auto j = trials[0];
    EXPECT_EQ(j["metrics"]["points_outside"], 0.0);
    EXPECT_GE(j["metrics"]["boxes"].get<double>(), 2.0);
    EXPECT_LT(j["metrics"]["volume_ratio"].get<double>(), 1.0);
    EXPECT_EQ(j["details"]["leaves"].size(), j["metrics"]["boxes"].get<std::size_t>());
    j["metrics"].erase("decompose_ms");
    runs.push_back(j);
  }
  EXPECT_EQ(runs[0], runs[1]);
}
