#include "lang/base/json_reader.h"

#include <gtest/gtest.h>

namespace els::json_reader {
namespace {

TEST(JsonReaderTest, SyntaxErrorNamesLineAndColumn) {
  StatusOr<Json> doc = Parse("{\n  \"a\": [1,\n  }", "f.json");
  ASSERT_FALSE(doc.ok());
  EXPECT_EQ(doc.status().code(), StatusCode::kCorrupt);
  EXPECT_EQ(doc.status().message(), "f.json:3:3: JSON syntax error: unexpected '}'; expected '[', '{', or a literal");
}

TEST(JsonReaderTest, NumberPastDoublesRangeIsAnErrorNotAThrow) {
  for (const char* text : {"[0, 1e400]", "{\"x\":\n -1e999}", "[1E+309]"}) {
    StatusOr<Json> doc = Parse(text, "f.json");
    ASSERT_FALSE(doc.ok()) << text;
    EXPECT_EQ(doc.status().code(), StatusCode::kCorrupt);
    EXPECT_NE(doc.status().message().find("is out of range"), std::string::npos) << doc.status().message();
  }
  EXPECT_EQ(Parse("{\"x\":\n -1e999}", "f.json").status().message(),
            "f.json:2:2: number -1e999 is out of range (beyond +-1.8e308)");
}

TEST(JsonReaderTest, StringsThatAreNotUtf8AreASyntaxError) {
  StatusOr<Json> doc = Parse("[\"\xff\"]", "f.json");
  ASSERT_FALSE(doc.ok());
  EXPECT_NE(doc.status().message().find("f.json:1:"), std::string::npos) << doc.status().message();
}

}  // namespace
}  // namespace els::json_reader
