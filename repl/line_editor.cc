#include "repl/line_editor.h"

#include <editline/readline.h>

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
  stifle_history(1000);
  if (!history_path_.empty()) read_history(history_path_.c_str());
}

LineEditor::~LineEditor() = default;

std::optional<std::string> LineEditor::Read(const std::string& prompt) {
  char* line = readline(prompt.c_str());
  if (line == nullptr) return std::nullopt;
  std::string text(line);
  std::free(line);
  if (!text.empty()) {
    add_history(text.c_str());
    // Save at once (at most 1000 lines), so that a crash or a kill loses nothing.
    if (!history_path_.empty()) write_history(history_path_.c_str());
  }
  return text;
}

}  // namespace els
