#include "lang/base/lines.h"

#include <gtest/gtest.h>

namespace els {
namespace {

TEST(LinesTest, SplitsOnNewlinesAndDropsCarriageReturns) {
  EXPECT_EQ(SplitLines("a\nb\r\n\nc"), (std::vector<std::string_view>{"a", "b", "", "c"}));
  EXPECT_EQ(SplitLines("a\n"), (std::vector<std::string_view>{"a"}));
  EXPECT_TRUE(SplitLines("").empty());
}

}  // namespace
}  // namespace els
