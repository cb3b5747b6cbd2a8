// Closest known words to a misspelt one, for "did you mean" messages.
//
// Pure functions; thread-safe.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace els {

/// Levenshtein distance between `a` and `b` (ASCII case-insensitive).
int EditDistance(std::string_view a, std::string_view b);

/// The candidates nearest to `word`, closest first, ties in input order;
/// only those within a distance that makes a typo plausible (about a third of
/// the word's length, at least 1, at most 3). Empty when nothing is close.
std::vector<std::string> Closest(std::string_view word, std::span<const std::string> candidates,
                                 size_t max_results = 3);

/// " (did you mean "x"?)" or " (did you mean "x" or "y"?)" for the first
/// two suggestions, or "" when there are none.
std::string DidYouMeanText(std::span<const std::string> suggestions);

/// DidYouMeanText of the candidates closest to `word`.
std::string DidYouMean(std::string_view word, std::span<const std::string> candidates);

}  // namespace els
