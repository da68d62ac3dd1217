// run --shard K/N and merge: the merged folder equals one run of all trials.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_run.hpp"
#include "core/paths.hpp"
#include "harness/scenario.hpp"
#include "results/shards.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kFile = std::string(OACBENCH_SOURCE_DIR) + "/scenarios/settle/foam_10_random.yaml";

json summary_without_timing(const fs::path& dir) {
  json s = json::parse(oac::read_text_file(dir / "summary.json"));
  for (const char* machine_dependent : {"timing", "command", "merged_from"}) s.erase(machine_dependent);
  return s;
}

std::vector<std::string> files_under(const fs::path& dir) {
  std::vector<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(fs::relative(e.path(), dir).string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(Shard, MergedShardsEqualOneRun) {
  const fs::path dir = oac::test::fresh_dir("shard_merge", "equal");
  const std::string trials = "5";  // not a multiple of the shard count: uneven shards
  ASSERT_EQ(oac::test::run_cli({"run", kFile, "--out", (dir / "single").string(), "--trials", trials, "-j", "2"}), 0);
  std::vector<std::string> merge_args{"merge"};
  for (int k = 0; k < 3; ++k) {
    const std::string shard_dir = (dir / ("shard" + std::to_string(k))).string();
    ASSERT_EQ(oac::test::run_cli({"run", kFile, "--out", shard_dir, "--trials", trials, "--shard", std::to_string(k) + "/3", "-j", "1"}), 0);
    merge_args.push_back(shard_dir);
  }
  // Each shard ran exactly its trials i % 3 == k.
  const auto shard1 = oac::test::records(dir / "shard1" / "trials.jsonl", true);
  ASSERT_EQ(shard1.size(), 2u);
  EXPECT_EQ(shard1[0]["trial"], 1);
  EXPECT_EQ(shard1[1]["trial"], 4);
  // Given in another order than the shard indices.
  std::swap(merge_args[1], merge_args[3]);
  merge_args.insert(merge_args.end(), {"--out", (dir / "merged").string()});
  ASSERT_EQ(oac::test::run_cli(merge_args), 0);

  const auto single = oac::test::records(dir / "single" / "trials.jsonl", true);
  const auto merged = oac::test::records(dir / "merged" / "trials.jsonl", true);
  ASSERT_EQ(single.size(), 5u);
  EXPECT_EQ(merged, single);
  EXPECT_EQ(summary_without_timing(dir / "merged"), summary_without_timing(dir / "single"));
  EXPECT_EQ(files_under(dir / "merged" / "images"), files_under(dir / "single" / "images"));
  EXPECT_EQ(oac::read_text_file(dir / "merged" / "workcell.xml"), oac::read_text_file(dir / "single" / "workcell.xml"));

  // A missing shard, or one given twice, is an error, not a silently short run.
  EXPECT_EQ(oac::test::run_cli({"merge", (dir / "shard0").string(), (dir / "shard1").string(), "--out", (dir / "bad").string()}), 2);
  EXPECT_EQ(oac::test::run_cli({"merge", (dir / "shard0").string(), (dir / "shard1").string(), (dir / "shard1").string(),
                                "--out", (dir / "bad").string()}), 2);
  // A plain run is not a shard.
  EXPECT_EQ(oac::test::run_cli({"merge", (dir / "single").string(), "--out", (dir / "bad").string()}), 2);
  fs::remove_all(dir);
}
