#include "lang/base/file.h"

#include <gtest/gtest.h>

#include <filesystem>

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

// The old file stays whole until the new one replaces it, and no temporary
// file is left beside it; its permissions are kept.
TEST(FileTest, AWriteReplacesTheOldFileWholeAndLeavesNothingBeside) {
  const std::filesystem::path dir = TempPath("replace");
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "scene.json").string();
  ASSERT_TRUE(WriteFile(path, "old").ok());
  std::filesystem::permissions(path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  ASSERT_TRUE(WriteFile(path, "new contents").ok());
  EXPECT_EQ(ReadFile(path).value(), "new contents");
  EXPECT_EQ(std::filesystem::status(path).permissions(),
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

// A directory is not replaced: the write fails and names the path.
TEST(FileTest, ADirectoryIsNotWrittenOver) {
  const std::filesystem::path dir = TempPath("a_dir");
  std::filesystem::create_directories(dir);
  const Status s = WriteFile(dir.string(), "x");
  EXPECT_EQ(s.code(), StatusCode::kIoError);
  EXPECT_EQ(s.message(), dir.string() + ": cannot write: Is a directory");
  EXPECT_TRUE(std::filesystem::is_directory(dir));
}

TEST(FileTest, FoldersDevicesAndOversizedFilesAreRefusedNotRead) {
  const std::filesystem::path dir = TempPath("read_dir");
  std::filesystem::create_directories(dir);
  EXPECT_EQ(ReadFile(dir.string()).status().message(), dir.string() + ": is a folder, not a file");
  const StatusOr<std::string> zero = ReadFile("/dev/zero");
  EXPECT_EQ(zero.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(zero.status().message(), "/dev/zero: is a device, not a file");
  const std::string path = TempPath("big");
  ASSERT_TRUE(WriteFile(path, std::string(3 << 20, 'x')).ok());
  EXPECT_EQ(ReadFile(path, 2 << 20).status().message(), path + ": larger than 2 MiB, the most a file may be");
  EXPECT_TRUE(ReadFile(path, 3 << 20).ok());
}

TEST(FileTest, ReplaceFileIfLeavesAFileThatChangedMeanwhile) {
  const std::string path = TempPath("replace_if");
  ASSERT_TRUE(WriteFile(path, "a\n").ok());
  ASSERT_TRUE(AppendFile(path, "b\n", "header\n").ok());
  EXPECT_EQ(ReadFile(path).value(), "a\nb\n") << "the header goes only into a new file";
  ASSERT_TRUE(ReplaceFileIf(path, "a\n", "x\n").ok());
  EXPECT_EQ(ReadFile(path).value(), "a\nb\n");
  ASSERT_TRUE(ReplaceFileIf(path, "a\nb\n", "x\n").ok());
  EXPECT_EQ(ReadFile(path).value(), "x\n");
}

// errno is read where the write failed: a full device says so.
TEST(FileTest, AFullDiskIsNamedAsOne) {
  const Status s = WriteFile("/dev/full", "x");
  EXPECT_EQ(s.code(), StatusCode::kIoError);
  EXPECT_EQ(s.message(), "/dev/full: cannot write: No space left on device");
}

}  // namespace
}  // namespace els
