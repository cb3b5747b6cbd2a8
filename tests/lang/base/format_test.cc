#include "lang/base/format.h"

#include <gtest/gtest.h>

#include <string>

namespace els {
namespace {

TEST(FormatTest, FormatsLikePrintf) {
  EXPECT_EQ(Format("%d of %s: %.2f", 3, "cubes", 0.125), "3 of cubes: 0.12");
  EXPECT_EQ(Format("%s", ""), "");
}

TEST(FormatTest, KeepsTextLongerThanItsBuffer) {
  const std::string long_word(2000, 'x');
  const std::string out = Format("<%s>", long_word.c_str());
  ASSERT_EQ(out.size(), 2002u);
  EXPECT_EQ(out.front(), '<');
  EXPECT_EQ(out.back(), '>');
}

}  // namespace
}  // namespace els
