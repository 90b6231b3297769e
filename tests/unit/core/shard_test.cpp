// Shards: parsing --shard i/N, which items a shard owns, and that the shards partition the items.
#include <mbm/error.h>
#include <mbm/shard.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

namespace mbm {
namespace {

TEST(Shard, ParsesIOfN) {
  const Shard s = parseShard("2/8");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 8);
  EXPECT_EQ(s.text(), "2/8");
  EXPECT_TRUE(parseShard("1/1").whole());
  EXPECT_EQ(parseShard("100000/100000").count, kMaxShards);
}

TEST(Shard, BadTextNamesTheFieldAndWhatWasExpected) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"", "expected i/N"},          {"3", "expected i/N"},         {"0/4", "i from 1 to N = 4"},
      {"5/4", "i from 1 to N = 4"},  {"1/0", "N from 1 to 100000"}, {"a/4", "i is 'a'"},
      {"1/4x", "N is '4x'"},         {"-1/4", "i from 1 to N = 4"},         {"1/100001", "N from 1 to 100000"},
      {" 1/4", "i is ' 1'"},         {"1//4", "N is '/4'"}};
  for (const auto& [text, why] : bad) {
    SCOPED_TRACE(text);
    try {
      parseShard(text, "--shard");
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("--shard"));
      EXPECT_THAT(e.what(), ::testing::HasSubstr(why));
    }
  }
}

// Every item belongs to exactly one shard, shard i's items are i-1, i-1+N, ..., and share()
// counts them.
TEST(Shard, ShardsPartitionTheItems) {
  for (int n : {1, 2, 3, 7}) {
    for (std::uint64_t items : {0u, 1u, 5u, 21u, 100u}) {
      std::vector<int> owners(items, 0);
      for (int i = 1; i <= n; ++i) {
        const Shard s{i, n};
        std::uint64_t mine = 0;
        for (std::uint64_t k = 0; k < items; ++k)
          if (s.owns(k)) {
            ++owners[k];
            ++mine;
            EXPECT_EQ(k % static_cast<std::uint64_t>(n), static_cast<std::uint64_t>(i - 1));
          }
        EXPECT_EQ(s.share(items), mine) << i << "/" << n << " of " << items;
      }
      for (int o : owners) EXPECT_EQ(o, 1);
    }
  }
}

}  // namespace
}  // namespace mbm
