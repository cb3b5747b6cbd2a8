#include "repl/history_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <thread>

#include "lang/base/file.h"
#include "lang/base/lines.h"
#include "tests/temp_path.h"

namespace els {
namespace {

std::string Fresh(const char* name) {
  const std::string path = TempPath(name).string();
  std::filesystem::remove(path);
  return path;
}

TEST(HistoryFileTest, AMissingFileStartsEmptyAndIsCreatedWithItsHeader) {
  const std::string path = Fresh("history_new");
  StatusOr<HistoryFile> history = HistoryFile::Open(path);
  ASSERT_TRUE(history.ok()) << history.status().message();
  EXPECT_TRUE(history->lines().empty());
  ASSERT_TRUE(history->Append("scene generate").ok());
  EXPECT_EQ(ReadFile(path).value(), "# els history\nscene generate\n");
  EXPECT_EQ(HistoryFile::Open(path)->lines(), (std::vector<std::string>{"scene generate"}));
}

// Two sessions at once: each appends, neither rewrites the other's lines.
TEST(HistoryFileTest, SessionsSharingAFileKeepEachOthersLines) {
  const std::string path = Fresh("history_shared");
  StatusOr<HistoryFile> a = HistoryFile::Open(path), b = HistoryFile::Open(path);
  ASSERT_TRUE(a.ok() && b.ok());
  std::thread first([&] {
    for (int i = 0; i < 200; ++i) ASSERT_TRUE(a->Append("a " + std::to_string(i)).ok());
  });
  std::thread second([&] {
    for (int i = 0; i < 200; ++i) ASSERT_TRUE(b->Append("b " + std::to_string(i)).ok());
  });
  first.join();
  second.join();
  const std::string text = ReadFile(path).value();
  const std::vector<std::string_view> lines = SplitLines(text);
  ASSERT_EQ(lines.size(), 401u);
  EXPECT_EQ(lines[0], kHistoryHeader);
  EXPECT_EQ(HistoryFile::Open(path)->lines().size(), 400u);
}

TEST(HistoryFileTest, AFileThatIsNotAHistoryIsRefusedAndLeftAsItIs) {
  const std::string path = Fresh("history_not");
  ASSERT_TRUE(WriteFile(path, "my notes\n").ok());
  const StatusOr<HistoryFile> history = HistoryFile::Open(path);
  EXPECT_EQ(history.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(history.status().message(),
            path + ": not an els history (its first line is not \"# els history\"); it is left as it is");
  EXPECT_EQ(ReadFile(path).value(), "my notes\n");
}

TEST(HistoryFileTest, ReadsAndRewritesLibeditsFormat) {
  const std::string path = Fresh("history_libedit");
  ASSERT_TRUE(WriteFile(path, "_HiStOrY_V2_\nset\\040seed\\0407\nhelp\n").ok());
  StatusOr<HistoryFile> history = HistoryFile::Open(path);
  ASSERT_TRUE(history.ok()) << history.status().message();
  EXPECT_EQ(history->lines(), (std::vector<std::string>{"set seed 7", "help"}));
  EXPECT_EQ(ReadFile(path).value(), "# els history\nset seed 7\nhelp\n");
}

TEST(HistoryFileTest, KeepsTheNewestLinesAndTrimsALongFile) {
  const std::string path = Fresh("history_long");
  std::string text = "# els history\n";
  for (size_t i = 0; i < 2 * kHistoryLines + 5; ++i) text += "line " + std::to_string(i) + "\n";
  ASSERT_TRUE(WriteFile(path, text).ok());
  StatusOr<HistoryFile> history = HistoryFile::Open(path);
  ASSERT_TRUE(history.ok());
  ASSERT_EQ(history->lines().size(), kHistoryLines);
  EXPECT_EQ(history->lines().back(), "line " + std::to_string(2 * kHistoryLines + 4));
  EXPECT_EQ(SplitLines(ReadFile(path).value()).size(), kHistoryLines + 1) << "the file was trimmed";
  ASSERT_TRUE(history->Append("new").ok());
  EXPECT_EQ(HistoryFile::Open(path)->lines().back(), "new");
}

}  // namespace
}  // namespace els
