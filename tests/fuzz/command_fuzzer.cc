// The command line itself: splitting into commands and words, quoting, and
// every command's flags (Args::Parse against the command table). Commands
// that neither write files nor run long are also run in one session, which
// must go on after each: parse, help, set, and the scene commands below.
#include <string>

#include "repl/command.h"
#include "repl/session.h"
#include "tests/fuzz/fuzz.h"

namespace {

bool Runnable(const std::string& name) {
  static const char* const kSafe[] = {"parse",         "help",         "set",         "scene show", "scene clear",
                                      "scene undo",    "scene check",  "scene relations"};
  for (const char* safe : kSafe)
    if (name == safe) return true;
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static els::Session* session = [] {
    auto* s = new els::Session(els::SessionOptions{});
    (void)s->Run("scene generate --objects 4 --seed 1");
    return s;
  }();
  const std::string_view line = els::fuzz::Text(data, size);
  (void)els::EndsInsideQuote(line);
  els::StatusOr<std::vector<els::CommandLine>> commands = els::SplitCommands(line);
  if (!commands.ok()) return 0;
  for (const els::CommandLine& command : *commands) {
    els::fuzz::Require(!command.words.empty());
    for (const els::Command& c : els::Commands()) {
      const std::string name(c.name);
      const size_t n = name.find(' ') == std::string::npos ? 1 : 2;
      if (command.words.size() < n) continue;
      const std::string typed = n == 1 ? command.words[0] : command.words[0] + " " + command.words[1];
      if (typed != name) continue;
      const std::vector<std::string> rest(command.words.begin() + static_cast<long>(n), command.words.end());
      (void)els::Args::Parse(name, rest, c.flags);
      if (Runnable(name)) (void)session->Run(command.text);
    }
  }
  (void)session->NeedsMore(line);
  (void)session->Complete(line);
  return 0;
}
