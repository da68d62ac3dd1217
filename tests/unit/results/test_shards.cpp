// --shard K/N as the command line gives it (run --shard and merge through the
// CLI: tests/e2e/test_shard_merge.cpp).
#include <gtest/gtest.h>

#include "harness/scenario.hpp"
#include "results/shards.hpp"

TEST(Shard, ParsesKOverN) {
  const auto s = oac::results::parse_shard("2/5");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 5);
  for (const char* bad : {"5/5", "-1/3", "1", "1/0", "a/b", "1/3x", "1//3"})
    EXPECT_THROW(oac::results::parse_shard(bad), oac::harness::InputError) << bad;
}
