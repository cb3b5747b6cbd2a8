#include "repl/history_file.h"

#include "lang/base/file.h"
#include "lang/base/lines.h"

namespace els {
namespace {

// A line as libedit writes it: spaces and other bytes as octal "\\040".
std::string Unvis(std::string_view line) {
  std::string out;
  for (size_t i = 0; i < line.size(); ++i) {
    const auto octal = [&](size_t k) { return k < line.size() && line[k] >= '0' && line[k] <= '7'; };
    if (line[i] == '\\' && octal(i + 1) && octal(i + 2) && octal(i + 3)) {
      out.push_back(static_cast<char>((line[i + 1] - '0') * 64 + (line[i + 2] - '0') * 8 + (line[i + 3] - '0')));
      i += 3;
    } else if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '\\') {
      out.push_back('\\');
      ++i;
    } else {
      out.push_back(line[i]);
    }
  }
  return out;
}

}  // namespace

// The history file of earlier els versions (libedit's own format), rewritten
// in this one's.
StatusOr<HistoryFile> HistoryFile::FromLibedit(const std::string& path, const std::vector<std::string_view>& lines) {
  HistoryFile history(path);
  const size_t first = lines.size() > kHistoryLines + 1 ? lines.size() - kHistoryLines : 1;
  std::string text = std::string(kHistoryHeader) + "\n";
  for (size_t i = first; i < lines.size(); ++i) {
    history.lines_.push_back(Unvis(lines[i]));
    text += history.lines_.back() + "\n";
  }
  ELS_RETURN_IF_ERROR(WriteFile(path, text));
  return history;
}

StatusOr<HistoryFile> HistoryFile::Open(const std::string& path) {
  HistoryFile history(path);
  StatusOr<std::string> text = ReadFile(path, size_t{64} << 20);
  if (!text.ok()) {
    if (text.status().code() == StatusCode::kNotFound) return history;
    return text.status();
  }
  std::vector<std::string_view> lines = SplitLines(*text);
  if (!lines.empty() && lines[0] == "_HiStOrY_V2_") return FromLibedit(path, lines);
  if (!lines.empty() && lines[0] != kHistoryHeader)
    return InvalidArgument(InFile(path, std::string("not an els history (its first line is not \"") +
                                            kHistoryHeader + "\"); it is left as it is"));
  const size_t first = lines.size() > kHistoryLines + 1 ? lines.size() - kHistoryLines : 1;
  for (size_t i = first; i < lines.size(); ++i) history.lines_.emplace_back(lines[i]);
  if (lines.size() > 2 * kHistoryLines + 1) {  // drop the oldest, unless a session appended meanwhile
    std::string kept = std::string(kHistoryHeader) + "\n";
    for (const std::string& line : history.lines_) kept += line + "\n";
    (void)ReplaceFileIf(path, *text, kept);
  }
  return history;
}

Status HistoryFile::Append(std::string_view line) {
  std::string entry(line);
  for (char& c : entry)
    if (c == '\n' || c == '\r') c = ' ';
  ELS_RETURN_IF_ERROR(AppendFile(path_, entry + "\n", std::string(kHistoryHeader) + "\n"));
  lines_.push_back(std::move(entry));
  if (lines_.size() > kHistoryLines) lines_.erase(lines_.begin());
  return Status::Ok();
}

}  // namespace els
