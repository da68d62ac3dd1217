// Learning to poke ([E]) through the CLI: a small oracle run of the whole
// experiment, twice, gives the same records.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_run.hpp"

TEST(Poking, ExperimentRunsAndIsDeterministic) {
  // A small oracle run of the whole experiment through the CLI, twice.
  const auto dir = oac::test::fresh_dir("poking", "cli");
  std::filesystem::create_directories(dir);
  const auto scenario = dir / "tiny.yaml";
  std::ofstream(scenario) << "experiment: poking\n"
                             "params:\n  measurement: oracle\n  test_pokes: 20\n  train_pokes: 40\n"
                             "  curve_pokes: \"10,20\"\n  response_points: 4\n  max_pokes: 6\n  online_initial_pokes: 5\n"
                             "  epochs: 100\n"
                             "trials: 1\nseed: 3\n";
  ASSERT_EQ(oac::test::run_cli({"run", scenario.string(), "--out", (dir / "a").string(), "-j", "1"}), 0);
  ASSERT_EQ(oac::test::run_cli({"run", scenario.string(), "--out", (dir / "b").string(), "-j", "1"}), 0);
  const auto a = oac::test::records(dir / "a" / "trials.jsonl", true);
  const auto b = oac::test::records(dir / "b" / "trials.jsonl", true);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0]["status"], "ok") << a[0].dump();
  EXPECT_EQ(a, b);
  for (const char* m : {"prediction_error", "constant_mean_error", "tracking_error_mean_m", "tracking_error_max_m",
                        "final_error_m", "pokes", "analytic_error"})
    EXPECT_TRUE(a[0]["metrics"].contains(m)) << m;
  EXPECT_EQ(a[0]["details"]["response"].size(), 4u);
  EXPECT_TRUE(a[0]["details"]["paths"].contains("open_loop"));
  std::filesystem::remove_all(dir);
}
