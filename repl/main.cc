// els: the embodied language shell. A thin loop over a Session.
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <optional>
#include <string>

#include "lang/base/file.h"
#include "repl/line_editor.h"
#include "repl/session.h"

namespace {

constexpr char kUsage[] =
    "usage: els [--json] [--keep-going] [--echo] [-c COMMANDS] [SCRIPT.els]\n"
    "\n"
    "With no SCRIPT and no -c, reads commands from the terminal (line editing,\n"
    "history in ~/.els_history or $ELS_HISTORY, Tab completes) or from piped input.\n"
    "\n"
    "  -c COMMANDS    run COMMANDS (';' or newlines between them), then exit\n"
    "  --json         print one JSON object per command\n"
    "  --keep-going   in a script, go on after a failed command (exit code still 1)\n"
    "  --echo         print each line of a script as \"els> LINE\" before its output\n"
    "  --version      print the version\n"
    "  --help         print this help\n"
    "\n"
    "Scripts stop at the first failed command with FILE:LINE: and exit code 1,\n"
    "or at Ctrl-C with exit code 130. Piped input runs line by line as it comes.\n"
    "Type \"help\" in the shell for its commands.\n";

void OnInterrupt(int) { els::Session::Interrupt(); }

// 0, or 130 after Ctrl-C (as shells report SIGINT), or 1.
int ExitCode(const els::Status& status) {
  if (status.ok()) return 0;
  return status.code() == els::StatusCode::kInterrupted ? 130 : 1;
}

// The next line of `f` without its "\n" or "\r\n"; false at the end, or
// when a signal cuts the read short.
bool ReadLine(std::FILE* f, std::string& line) {
  line.clear();
  for (int c; (c = std::getc(f)) != EOF;) {
    if (c == '\n') {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return true;
    }
    line.push_back(static_cast<char>(c));
  }
  return !line.empty() && !std::ferror(f);
}

void PrintLine(std::FILE* f, std::string_view s) {
  std::fwrite(s.data(), 1, s.size(), f);
  std::fputc('\n', f);
  std::fflush(f);
}

int Interactive(els::Session& session) {
  const char* env = std::getenv("ELS_HISTORY");
  const char* home = std::getenv("HOME");
  std::string history = env ? env : home ? std::string(home) + "/.els_history" : "";
  els::LineEditor editor(history, [&](std::string_view prefix) { return session.Complete(prefix); });
  std::printf("els %s: the embodied language shell. Type \"help\" for the commands, Ctrl-D to leave.\n",
              ELS_VERSION);
  std::string pending;  // lines typed so far of an incomplete input
  while (!session.quit_requested()) {
    std::optional<std::string> line = editor.Read(pending.empty() ? "els> " : "...> ");
    if (!line && els::Session::interrupted()) {  // Ctrl-C at the prompt: a fresh line
      els::Session::ClearInterrupt();
      pending.clear();
      std::printf("\n");
      continue;
    }
    if (!line) break;
    std::string text = pending.empty() ? *line : pending + "\n" + *line;
    if (session.NeedsMore(text)) {  // an open quote, a trailing "and", ...
      pending = std::move(text);
      continue;
    }
    pending.clear();
    (void)session.Run(text);  // errors are printed; the session goes on
  }
  return 0;
}

// The source tree els was built in: the folder above its binary's
// (build/els), where models/ and world/robots/ are.
std::string Home() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return ".";
  return exe.parent_path().parent_path().string();
}

}  // namespace

int main(int argc, char** argv) {
  els::SessionOptions options;
  options.home = Home();
  std::string commands, script;
  bool have_commands = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--json") {
      options.json = true;
    } else if (arg == "--keep-going") {
      options.keep_going = true;
    } else if (arg == "--echo") {
      options.echo = true;
    } else if (arg == "-c") {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "els: -c needs COMMANDS\n%s", kUsage);
        return 2;
      }
      commands = argv[++i];
      have_commands = true;
    } else if (arg == "--version") {
      std::printf("els %s\n", ELS_VERSION);
      return 0;
    } else if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (!arg.empty() && arg[0] == '-') {
      std::fprintf(stderr, "els: unknown option \"%s\"\n%s", arg.c_str(), kUsage);
      return 2;
    } else if (script.empty()) {
      script = arg;
    } else {
      std::fprintf(stderr, "els: one script at a time (got \"%s\" and \"%s\")\n", script.c_str(), arg.c_str());
      return 2;
    }
  }
  options.out = [](std::string_view s) { PrintLine(stdout, s); };
  options.err = [](std::string_view s) { PrintLine(stderr, s); };
  if (isatty(STDERR_FILENO)) {
    options.progress_bar = [](std::string_view s) {  // redraw one line; "" ends it
      std::fprintf(stderr, s.empty() ? "\r\x1b[K" : "\r\x1b[K%.*s", static_cast<int>(s.size()), s.data());
      std::fflush(stderr);
    };
  }

  struct sigaction action = {};
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);

  els::Session session(options);
  if (have_commands) return ExitCode(session.RunScript(commands, "-c"));
  if (!script.empty()) {
    els::StatusOr<std::string> text = els::ReadFile(script);
    if (!text.ok()) {
      std::fprintf(stderr, "els: %s\n", text.status().message().c_str());
      return ExitCode(text.status());
    }
    return ExitCode(session.RunScript(*text, script));
  }
  if (isatty(STDIN_FILENO)) return Interactive(session);
  // Piped input: each line runs as it arrives.
  std::string line;
  return ExitCode(session.RunScript(
      [&]() -> std::optional<std::string_view> {
        if (!ReadLine(stdin, line)) return std::nullopt;
        return line;
      },
      "<stdin>"));
}
