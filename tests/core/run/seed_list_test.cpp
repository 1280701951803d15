#include "leggen/run/seed_list.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_support.h"

namespace leggen {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(SeedListTest, ABareNumberCountsSeedsFromOne) {
  EXPECT_THAT(parseSeedList("4"), ElementsAre(1, 2, 3, 4));
  EXPECT_THAT(parseSeedList(" 1 "), ElementsAre(1));
}

TEST(SeedListTest, AListNamesSeedsAndRangesInTheOrderGiven) {
  EXPECT_THAT(parseSeedList("7, 3,11-13"), ElementsAre(7, 3, 11, 12, 13));
  EXPECT_THAT(parseSeedList("0, 5-5"), ElementsAre(0, 5));
  EXPECT_THAT(parseSeedList("9223372036854775807,1"), ElementsAre(9223372036854775807ull, 1));
}

TEST(SeedListTest, MistakesAreNamed) {
  EXPECT_THAT(testing::inputErrorOf([] { parseSeedList(""); }), HasSubstr("seeds: none given"));
  EXPECT_THAT(testing::inputErrorOf([] { parseSeedList("0"); }),
              HasSubstr("a count of seeds is 1 or more (seeds 1 to n), got 0"));
  EXPECT_THAT(testing::inputErrorOf([] { parseSeedList("3, x"); }), HasSubstr("'x' is not a whole number"));
  EXPECT_THAT(testing::inputErrorOf([] { parseSeedList("5-3"); }), HasSubstr("the range 5-3 runs backwards"));
  EXPECT_THAT(testing::inputErrorOf([] { parseSeedList("2, 1-3"); }), HasSubstr("2 is given twice"));
  EXPECT_THAT(testing::inputErrorOf([] { parseSeedList("1, 9223372036854775808"); }),
              HasSubstr("at most 9223372036854775807, got 9223372036854775808"));
  EXPECT_THAT(testing::inputErrorOf([] { parseSeedList("1-1000000000"); }), HasSubstr("at most 100000"));
  EXPECT_THAT(testing::inputErrorOf([] { parseSeedList("1,"); }), HasSubstr("'' is not a whole number"));
}

TEST(SeedListTest, TheTextOfASeedListReadsBackAsIt) {
  EXPECT_EQ(seedListText({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}), "1-10");
  EXPECT_EQ(seedListText({3, 7, 11, 12, 13}), "3, 7, 11-13");
  EXPECT_EQ(seedListText({1}), "1");
  EXPECT_EQ(seedListText({5}), "5-5");  // "5" would be seeds 1 to 5
  for (const std::vector<std::uint64_t>& seeds :
       std::vector<std::vector<std::uint64_t>>{{1, 2, 3}, {3, 7, 11, 12, 13}, {5}, {1}, {2, 1}, {0, 1, 2}})
    EXPECT_EQ(parseSeedList(seedListText(seeds)), seeds);
}

}  // namespace
}  // namespace leggen
