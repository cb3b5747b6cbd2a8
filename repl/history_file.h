// HistoryFile: the typed lines of every session, in one file that sessions
// share. Each line is appended under an exclusive lock (flock), so two
// sessions at once keep each other's lines; the file is never rewritten
// except to drop its oldest lines, through a temporary file and a rename.
// It starts with the line kHistoryHeader: a file that does not (a path set
// by mistake) is refused, never written; libedit's format, which earlier
// versions wrote, is read and rewritten in this one.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "lang/base/status.h"

namespace els {

inline constexpr char kHistoryHeader[] = "# els history";
/// Lines kept: Open drops older ones once the file holds twice as many.
inline constexpr size_t kHistoryLines = 1000;

class HistoryFile {
 public:
  /// Reads `path` (a missing file is an empty history, created on the first
  /// Append). InvalidArgument when the file is not an els history.
  static StatusOr<HistoryFile> Open(const std::string& path);

  /// The newest kHistoryLines lines, oldest first.
  const std::vector<std::string>& lines() const { return lines_; }

  /// Appends `line` (without newlines) to the file.
  Status Append(std::string_view line);

 private:
  explicit HistoryFile(std::string path) : path_(std::move(path)) {}
  static StatusOr<HistoryFile> FromLibedit(const std::string& path, const std::vector<std::string_view>& lines);
  std::string path_;
  std::vector<std::string> lines_;
};

}  // namespace els
