#include "lang/steps.h"

#include <cctype>
#include <optional>

#include "lang/lexicon.h"

namespace els {
namespace {

struct Token {
  size_t begin, end;  // bytes
  std::string lower;
};

bool WordByte(unsigned char c) { return std::isalnum(c) || c == '\'' || c == '-' || c == '(' || c == ')' || c >= 0x80; }

std::vector<Token> Tokens(std::string_view text) {
  std::vector<Token> tokens;
  for (size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (WordByte(c)) {
      size_t j = i;
      while (j < text.size() && WordByte(static_cast<unsigned char>(text[j]))) ++j;
      std::string lower(text.substr(i, j - i));
      for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      tokens.push_back({i, j, std::move(lower)});
      i = j;
    } else {
      if (c == ',' || c == ';' || c == '.') tokens.push_back({i, i + 1, std::string(1, static_cast<char>(c))});
      ++i;
    }
  }
  return tokens;
}

bool IsVerb(const Token& t) {
  const std::optional<Lexeme> l = LookUp(t.lower);
  return l && l->word_class == WordClass::kVerb;
}

bool Separates(const Token& t) {
  return t.lower == "," || t.lower == ";" || t.lower == "." || t.lower == "and" || t.lower == "then";
}

// `text` with every character outside [begin, end) one space.
std::string Keep(std::string_view text, size_t begin, size_t end) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (i >= begin && i < end) out += text[i];
    else if ((c & 0xC0) != 0x80) out += ' ';  // one space a character
  }
  return out;
}

}  // namespace

std::vector<std::string> SplitSteps(std::string_view text) {
  const std::vector<Token> tokens = Tokens(text);
  if (tokens.empty() || !IsVerb(tokens[0])) return {std::string(text)};
  std::vector<std::string> steps;
  size_t begin = tokens[0].begin;
  for (size_t i = 1; i < tokens.size(); ++i) {
    if (!IsVerb(tokens[i]) || !Separates(tokens[i - 1])) continue;
    size_t first = i - 1;  // the run of separators before the verb
    while (first > 0 && Separates(tokens[first - 1])) --first;
    steps.push_back(Keep(text, begin, tokens[first].begin));
    begin = tokens[i].begin;
  }
  steps.push_back(Keep(text, begin, text.size()));
  return steps;
}

}  // namespace els
