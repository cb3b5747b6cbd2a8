#include "lang/base/file.h"

#include <gtest/gtest.h>

#include "tests/temp_path.h"

namespace els {
namespace {

TEST(FileTest, WriteThenReadGivesTheSameBytes) {
  const std::string path = TempPath("roundtrip");
  const std::string bytes("a\0b\nc", 5);
  ASSERT_TRUE(WriteFile(path, bytes).ok());
  StatusOr<std::string> read = ReadFile(path);
  ASSERT_TRUE(read.ok()) << read.status().message();
  EXPECT_EQ(*read, bytes);
}

TEST(FileTest, MissingFileIsNotFoundAndNamesThePath) {
  StatusOr<std::string> read = ReadFile("/nonexistent/dir/x.json");
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.status().code(), StatusCode::kNotFound);
  EXPECT_EQ(read.status().message(), "/nonexistent/dir/x.json: cannot open: No such file or directory");
}

TEST(FileTest, UnwritablePathIsAnIoErrorNamingThePath) {
  const Status s = WriteFile("/nonexistent/dir/out.png", "x");
  EXPECT_EQ(s.code(), StatusCode::kIoError);
  EXPECT_EQ(s.message(), "/nonexistent/dir/out.png: cannot write: No such file or directory");
}

}  // namespace
}  // namespace els
