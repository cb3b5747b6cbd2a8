#include "lang/base/suggest.h"

#include <gtest/gtest.h>

namespace els {
namespace {

TEST(SuggestTest, EditDistanceCountsInsertionsDeletionsSubstitutions) {
  EXPECT_EQ(EditDistance("", ""), 0);
  EXPECT_EQ(EditDistance("cube", "cube"), 0);
  EXPECT_EQ(EditDistance("cube", "Cube"), 0);
  EXPECT_EQ(EditDistance("cyliner", "cylinder"), 1);
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3);
  EXPECT_EQ(EditDistance("", "abc"), 3);
  EXPECT_EQ(EditDistance("rde", "red"), 1);  // a transposition
  EXPECT_EQ(EditDistance("ca", "abc"), 3);
}

TEST(SuggestTest, ClosestKeepsOnlyPlausibleTyposNearestFirst) {
  const std::vector<std::string> words = {"scene generate", "scene show", "snapshot", "source"};
  EXPECT_EQ(Closest("scene genrate", words), std::vector<std::string>{"scene generate"});
  EXPECT_EQ(Closest("sorce", words), std::vector<std::string>{"source"});
  EXPECT_TRUE(Closest("xyzzy", words).empty());
}

TEST(SuggestTest, DidYouMeanFormatsOneOrTwoSuggestions) {
  const std::vector<std::string> words = {"red", "rod", "blue"};
  EXPECT_EQ(DidYouMean("blu", words), " (did you mean \"blue\"?)");
  EXPECT_EQ(DidYouMean("rad", words), " (did you mean \"red\" or \"rod\"?)");
  EXPECT_EQ(DidYouMean("purple", words), "");
}

}  // namespace
}  // namespace els
