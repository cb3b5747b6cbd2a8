#include "repl/args.h"

#include <cctype>
#include <charconv>
#include <cmath>

#include "lang/base/quote.h"
#include "lang/base/suggest.h"

namespace els {
namespace {

bool IsFlag(std::string_view word) {
  return word.size() >= 2 && word[0] == '-' && (std::isalpha(static_cast<unsigned char>(word[1])) || word[1] == '-');
}

}  // namespace

bool EndsInsideQuote(std::string_view line) {
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '\\' && i + 1 < line.size()) {
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (!quoted && c == '#') {
      return false;
    }
  }
  return quoted;
}

StatusOr<std::vector<CommandLine>> SplitCommands(std::string_view line) {
  std::vector<CommandLine> commands(1);
  size_t text_start = 0;
  auto end_text = [&](size_t end) {
    std::string_view t = line.substr(text_start, end - text_start);
    while (!t.empty() && std::isspace(static_cast<unsigned char>(t.front()))) t.remove_prefix(1);
    while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back()))) t.remove_suffix(1);
    commands.back().text = t;
  };
  std::string word;
  bool in_word = false, quoted = false;
  size_t quote_column = 0;
  auto end_word = [&] {
    if (in_word) commands.back().words.push_back(std::move(word));
    word.clear();
    in_word = false;
  };
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '\\' && i + 1 < line.size() && (line[i + 1] == '"' || line[i + 1] == '\\')) {
        word += line[++i];
      } else if (c == '"') {
        quoted = false;
      } else {
        word += c;
      }
    } else if (c == '"') {
      quoted = true;
      in_word = true;
      quote_column = i + 1;
    } else if (c == '#') {
      end_word();
      end_text(i);
      text_start = line.size();
      break;
    } else if (c == ';') {
      end_word();
      end_text(i);
      text_start = i + 1;
      commands.emplace_back();
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      end_word();
    } else {
      word += c;
      in_word = true;
    }
  }
  if (quoted) return InvalidArgument("unterminated quote that opens at column " + std::to_string(quote_column));
  end_word();
  if (text_start < line.size()) end_text(line.size());
  std::erase_if(commands, [](const CommandLine& c) { return c.words.empty(); });
  return commands;
}

StatusOr<Args> Args::Parse(std::string_view command, const std::vector<std::string>& words,
                           const std::vector<FlagSpec>& flags) {
  Args args;
  args.command_ = command;
  std::vector<std::string> known;
  for (const FlagSpec& f : flags) known.emplace_back(f.name);
  const FlagSpec* current = nullptr;  // the flag that takes the next values
  for (const std::string& w : words) {
    if (!IsFlag(w)) {
      // A flag takes one value, or all up to the next flag if its value
      // ends in "..."; a switch takes none. Other words are positional.
      const bool many = current != nullptr && current->value.ends_with("...");
      if (current != nullptr && !current->value.empty() && (many || args.flags_.back().second.empty())) {
        args.flags_.back().second.push_back(w);
      } else {
        args.positional_.push_back(w);
      }
      continue;
    }
    current = nullptr;
    for (const FlagSpec& f : flags)
      if (w == f.name || (!f.alias.empty() && w == f.alias)) current = &f;
    if (current == nullptr) {
      if (flags.empty()) return args.Error("takes no flags, got " + Quote(w));
      return args.Error("unknown flag " + Quote(w) + DidYouMean(w, known));
    }
    if (args.Has(current->name)) return args.Error(std::string(current->name) + " is given twice");
    args.flags_.emplace_back(std::string(current->name), std::vector<std::string>{});
  }
  for (const auto& [name, values] : args.flags_)
    for (const FlagSpec& f : flags)
      if (name == f.name && !f.value.empty() && values.empty())
        return args.Error(name + " needs its value, " + name + " " + std::string(f.value) + ": " + std::string(f.help));
  for (const FlagSpec& f : flags)
    if (f.required && !args.Has(f.name))
      return args.Error("needs " + std::string(f.alias.empty() ? f.name : f.alias) + " " + std::string(f.value));
  return args;
}

StatusOr<Args> Args::Utterance(std::string_view text) {
  Args args;
  args.command_ = "utterance";
  args.positional_.emplace_back(text);
  return args;
}

bool Args::Has(std::string_view flag) const {
  for (const auto& f : flags_)
    if (f.first == flag) return true;
  return false;
}

std::vector<std::string> Args::Values(std::string_view flag) const {
  for (const auto& f : flags_)
    if (f.first == flag) return f.second;
  return {};
}

std::string Args::Line() const {
  auto word = [](const std::string& w) { return w.find_first_of(" \t\"") == std::string::npos ? w : Quote(w); };
  std::string line = command_;
  for (const std::string& p : positional_) line.append(" ").append(word(p));
  for (const auto& [flag, values] : flags_) {
    line.append(" ").append(flag);
    for (const std::string& v : values) line.append(" ").append(word(v));
  }
  return line;
}

Status Args::Error(std::string_view message) const {
  return InvalidArgument(command_ + ": " + std::string(message));
}

StatusOr<std::optional<std::string>> Args::Single(std::string_view flag) const {
  for (const auto& f : flags_) {
    if (f.first != flag) continue;
    if (f.second.size() != 1)
      return Error(std::string(flag) + " takes one value, got " + std::to_string(f.second.size()));
    return std::optional<std::string>(f.second[0]);
  }
  return std::optional<std::string>();
}

StatusOr<long long> Args::Int(std::string_view flag, long long fallback, long long lo, long long hi) const {
  ELS_ASSIGN_OR_RETURN(text, Single(flag));
  if (!text) return fallback;
  std::optional<long long> v = ParseInt(*text);
  if (!v || *v < lo || *v > hi)
    return Error(std::string(flag) + " expects an integer from " + std::to_string(lo) + " to " +
                 std::to_string(hi) + ", got " + Quote(*text));
  return *v;
}

StatusOr<double> Args::Number(std::string_view flag, double fallback, double lo, double hi) const {
  ELS_ASSIGN_OR_RETURN(text, Single(flag));
  if (!text) return fallback;
  std::optional<double> v = ParseNumber(*text);
  if (!v || *v < lo || *v > hi) {
    char range[96];
    std::snprintf(range, sizeof range, "a number from %g to %g", lo, hi);
    return Error(std::string(flag) + " expects " + range + ", got " + Quote(*text));
  }
  return *v;
}

StatusOr<std::string> Args::Text(std::string_view flag, std::string fallback) const {
  ELS_ASSIGN_OR_RETURN(text, Single(flag));
  return text ? *text : fallback;
}


StatusOr<std::pair<int, int>> ParseSize(std::string_view text, int max) {
  const size_t x = text.find('x');
  std::optional<long long> w, h;
  if (x != std::string_view::npos) {
    w = ParseInt(text.substr(0, x));
    h = ParseInt(text.substr(x + 1));
  }
  if (!w || !h || *w < 1 || *h < 1 || *w > max || *h > max)
    return InvalidArgument("WIDTHxHEIGHT with each from 1 to " + std::to_string(max) + ", got " +
                           Quote(text));
  return std::pair<int, int>(static_cast<int>(*w), static_cast<int>(*h));
}

StatusOr<std::pair<double, double>> ParsePair(std::string_view text) {
  const size_t comma = text.find(',');
  std::optional<double> a, b;
  if (comma != std::string_view::npos) {
    a = ParseNumber(text.substr(0, comma));
    b = ParseNumber(text.substr(comma + 1));
  }
  if (!a || !b) return InvalidArgument("AZIMUTH,ELEVATION in degrees, got " + Quote(text));
  return std::pair<double, double>(*a, *b);
}

}  // namespace els
