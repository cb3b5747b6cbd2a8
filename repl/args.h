// Command lines: splitting text into commands and words, and typed access
// to one command's flags and positional arguments.
//
// Words are separated by blanks; double quotes group a word ("a b", with \"
// and \\ escapes); outside quotes ';' ends a command and '#' starts a
// comment. A flag is a word that starts with '-' and a letter; it takes one
// value (all words up to the next flag if its value reads "... ..."; a
// switch takes none), and other words are positional wherever they stand.
// Errors name the flag and the value.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lang/base/number.h"
#include "lang/base/status.h"

namespace els {

/// One command of a line: its text (without the comment, trimmed) and words.
struct CommandLine {
  std::string text;
  std::vector<std::string> words;
};

/// The commands of one line (empty ones dropped). Fails on an unterminated
/// quote.
StatusOr<std::vector<CommandLine>> SplitCommands(std::string_view line);

/// True when `line` ends inside a double-quoted word (more input is needed).
bool EndsInsideQuote(std::string_view line);

struct FlagSpec {
  std::string_view name;      // "--objects"
  std::string_view alias;     // "-o", or empty
  std::string_view value;     // "N"; "AZ,EL ..." for several; empty for a switch
  std::string_view help;      // one line
  bool required = false;
};

class Args {
 public:
  /// `command` names the command in messages; `words` follow its name.
  static StatusOr<Args> Parse(std::string_view command, const std::vector<std::string>& words,
                              const std::vector<FlagSpec>& flags);

  const std::vector<std::string>& positional() const { return positional_; }
  bool Has(std::string_view flag) const;

  /// The flag's single value, or `fallback` when absent.
  StatusOr<long long> Int(std::string_view flag, long long fallback, long long lo, long long hi) const;
  StatusOr<double> Number(std::string_view flag, double fallback, double lo, double hi) const;
  StatusOr<std::string> Text(std::string_view flag, std::string fallback) const;
  /// All values of the flag (a flag may take several), empty when absent.
  std::vector<std::string> Values(std::string_view flag) const;

  /// The arguments of a typed utterance: its whole text as one positional.
  static StatusOr<Args> Utterance(std::string_view text);

  /// The command as it could be typed again: its name, the positional
  /// arguments, then each flag with its values (a word with a blank quoted).
  std::string Line() const;

  /// Messages that start "COMMAND: ".
  Status Error(std::string_view message) const;

 private:
  StatusOr<std::optional<std::string>> Single(std::string_view flag) const;

  std::string command_;
  std::vector<std::string> positional_;
  std::vector<std::pair<std::string, std::vector<std::string>>> flags_;
};

/// "320x240" into width and height, each in [1, max]. Error messages say
/// what was expected ("WIDTHxHEIGHT with ...") for the caller to prefix.
StatusOr<std::pair<int, int>> ParseSize(std::string_view text, int max);
/// "30,40" into two numbers; errors as for ParseSize.
StatusOr<std::pair<double, double>> ParsePair(std::string_view text);

}  // namespace els
