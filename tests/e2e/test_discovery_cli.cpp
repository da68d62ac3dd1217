// Discovery by doing ([G] §5.1) through the CLI: the experiment gives the same
// numbers for any --jobs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"

TEST(DiscoveryByDoing, SameNumbersForAnyJobs) {
  namespace fs = std::filesystem;
  const fs::path dir = oac::test::fresh_dir("discovery", "jobs");
  fs::create_directories(dir);
  const fs::path file = dir / "small.yaml";
  std::ofstream(file) << "experiment: discovery_by_doing\n"
                         "params: {episodes: 4, rows: 5, test_arrangements: 1}\n"
                         "trials: 2\nseed: 3\n";
  std::vector<nlohmann::json> runs[2];
  for (int jobs : {1, 2}) {
    const fs::path out = dir / ("jobs" + std::to_string(jobs));
    ASSERT_EQ(oac::test::run_cli({"run", file.string(), "--out", out.string(), "--jobs", std::to_string(jobs)}), 0);
    runs[jobs - 1] = oac::test::records(out / "trials.jsonl", true);
  }
  ASSERT_EQ(runs[0].size(), 2u);
  ASSERT_EQ(runs[1].size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(runs[0][k]["metrics"], runs[1][k]["metrics"]);
    EXPECT_EQ(runs[0][k]["details"]["trials"], runs[1][k]["details"]["trials"]);
  }
  // Different trials are different lives: their arrangements differ.
  EXPECT_NE(runs[0][0]["details"]["episodes"], runs[0][1]["details"]["episodes"]);
  fs::remove_all(dir);
}
