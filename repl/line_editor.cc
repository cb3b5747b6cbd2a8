#include "repl/line_editor.h"

#include <editline/readline.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace els {
namespace {

LineEditor::Completer* g_completer = nullptr;
std::vector<std::string> g_matches;

char* Generate(const char* text, int state) {
  if (state == 0) {
    // Complete against the whole line so far, so "scene g" finds "scene generate".
    std::string line(rl_line_buffer, static_cast<size_t>(rl_point));
    const size_t word_start = line.size() - std::strlen(text);
    std::vector<std::string> full = (*g_completer)(line);
    g_matches.clear();
    for (const std::string& f : full)
      if (f.size() >= word_start) g_matches.push_back(f.substr(word_start));
  }
  if (state < static_cast<int>(g_matches.size())) return strdup(g_matches[state].c_str());
  return nullptr;
}

char** Complete(const char* text, int start, int end) {
  rl_attempted_completion_over = 1;  // no file-name completion
  return rl_completion_matches(text, Generate);
}

}  // namespace

LineEditor::LineEditor(std::string history_path, Completer completer)
    : history_path_(std::move(history_path)) {
  static Completer stored;
  stored = std::move(completer);
  g_completer = &stored;
  rl_readline_name = "els";
  rl_attempted_completion_function = Complete;
  using_history();
  stifle_history(static_cast<int>(kHistoryLines));
  if (history_path_.empty()) return;
  StatusOr<HistoryFile> history = HistoryFile::Open(history_path_);
  if (!history.ok()) {
    std::fprintf(stderr, "els: %s; this session's lines are not saved\n", history.status().message().c_str());
    return;
  }
  for (const std::string& line : history->lines()) add_history(line.c_str());
  history_ = std::make_unique<HistoryFile>(std::move(*history));
}

LineEditor::~LineEditor() = default;

std::optional<std::string> LineEditor::Read(const std::string& prompt) {
  char* line = readline(prompt.c_str());
  if (line == nullptr) return std::nullopt;
  std::string text(line);
  std::free(line);
  if (!text.empty()) {
    add_history(text.c_str());
    // Saved at once, so that a crash or a kill loses nothing.
    if (history_) {
      const Status saved = history_->Append(text);
      if (!saved.ok()) std::fprintf(stderr, "els: %s\n", saved.message().c_str());
    }
  }
  return text;
}

}  // namespace els
