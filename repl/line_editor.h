// LineEditor: interactive line input with history and completion (libedit).
//
// History is read from and appended to one file (history_file.h). Completion asks a
// callback for the words that complete the text before the cursor. One
// LineEditor per process (libedit's readline interface is global).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "repl/history_file.h"

namespace els {

class LineEditor {
 public:
  using Completer = std::function<std::vector<std::string>(std::string_view line_prefix)>;

  LineEditor(std::string history_path, Completer completer);
  ~LineEditor();

  /// The next line without its newline, or nullopt at end of input (Ctrl-D)
  /// or when a signal (Ctrl-C) interrupts the typing.
  std::optional<std::string> Read(const std::string& prompt);

 private:
  std::string history_path_;
  std::unique_ptr<HistoryFile> history_;  // null: lines are not saved
};

}  // namespace els
