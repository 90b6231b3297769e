// Problem numbers as users write them (--problems) and named splits (--split).
#include <mbm/error.h>
#include <mbm/index_set.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace mbm {
namespace {

TEST(IndexRanges, ListsAndRanges) {
  EXPECT_EQ(parseIndexRanges("1-5", "--problems", 10), (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(parseIndexRanges("9,2-3,3,10", "--problems", 10), (std::vector<int>{2, 3, 9, 10}));
  EXPECT_EQ(parseIndexRanges("4", "--problems", 4), (std::vector<int>{4}));
  EXPECT_EQ(indexRangesText({1, 2, 3, 5, 7, 8}), "1-3,5,7-8");
  EXPECT_EQ(indexRangesText({}), "");
}

TEST(IndexRanges, BadTextNamesWhatWasExpected) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"", "expected problem numbers"}, {"a", "expected a number or a range"}, {"1-", "range A-B"},
      {"-3", "range A-B"},             {"5-2", "starts past its end"},        {"0-3", "numbered from 1"},
      {"1-11", "past the dataset's last problem (10)"},                        {"1,,2", "expected a number"},
      {"1,", "expected a number"},      {"+2", "expected a number"}};
  for (const auto& [text, why] : bad) {
    SCOPED_TRACE(text);
    try {
      parseIndexRanges(text, "--problems", 10);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("--problems"));
      EXPECT_THAT(e.what(), ::testing::HasSubstr(why));
    }
  }
}

TEST(Splits, InOrderByPercent) {
  const Splits s = parseSplits("train=80,test=20", "--split");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(splitsText(s), "train=80,test=20");
  const auto r = splitRanges(s, 100);
  EXPECT_EQ(indexRangesText(r[0]), "1-80");
  EXPECT_EQ(indexRangesText(r[1]), "81-100");
  // Every problem in exactly one split, whatever the rounding.
  for (int n : {1, 3, 7, 10, 33}) {
    const auto t = splitRanges(parseSplits("a=33,b=34,c=33", "--split"), n);
    std::vector<int> all;
    for (const auto& part : t) all.insert(all.end(), part.begin(), part.end());
    std::vector<int> expected(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) expected[static_cast<std::size_t>(k)] = k + 1;
    EXPECT_EQ(all, expected) << n;
  }
}

TEST(Splits, BadTextNamesWhatWasExpected) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"train=80,test=10", "sum to 90, expected 100"}, {"train", "NAME=PERCENT"},
      {"train=0,test=100", "from 1 to 100"},           {"train=abc,test=20", "from 1 to 100"},
      {"=50,test=50", "split name"},                   {"12=50,test=50", "split name"},
      {"a b=50,c=50", "split name"},                   {"train=50,train=50", "given twice"}};
  for (const auto& [text, why] : bad) {
    SCOPED_TRACE(text);
    try {
      parseSplits(text, "--split");
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("--split"));
      EXPECT_THAT(e.what(), ::testing::HasSubstr(why));
    }
  }
}

}  // namespace
}  // namespace mbm
