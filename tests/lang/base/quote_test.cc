#include "lang/base/quote.h"

#include <gtest/gtest.h>

namespace els {
namespace {

TEST(QuoteTest, EscapesWhatWouldBeInvisible) {
  EXPECT_EQ(Quote("cube"), "\"cube\"");
  EXPECT_EQ(Quote("\x04help"), "\"\\x04help\"");
  EXPECT_EQ(Quote("a\tb\n"), "\"a\\x09b\\x0a\"");
  EXPECT_EQ(Quote("say \"hi\" \\"), "\"say \\\"hi\\\" \\\\\"");
  EXPECT_EQ(Quote("würfel"), "\"würfel\"");
}

}  // namespace
}  // namespace els
