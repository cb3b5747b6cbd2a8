#include "lang/base/suggest.h"

#include <algorithm>
#include <cctype>
#include <numeric>

namespace els {

int EditDistance(std::string_view a, std::string_view b) {
  // Optimal string alignment: insertions, deletions, substitutions and
  // transpositions of neighbours ("rde" -> "red") each cost one.
  auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  const size_t m = b.size();
  std::vector<int> before(m + 1), previous(m + 1), row(m + 1);
  std::iota(previous.begin(), previous.end(), 0);
  for (size_t i = 1; i <= a.size(); ++i) {
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= m; ++j) {
      const int cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      row[j] = std::min({previous[j] + 1, row[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
        row[j] = std::min(row[j], before[j - 2] + 1);
    }
    std::swap(before, previous);
    std::swap(previous, row);
  }
  return previous[m];
}

std::vector<std::string> Closest(std::string_view word, std::span<const std::string> candidates,
                                 size_t max_results) {
  const int limit = std::clamp(static_cast<int>(word.size()) / 3, 1, 3);
  std::vector<std::pair<int, size_t>> scored;
  for (size_t i = 0; i < candidates.size(); ++i) {
    int d = EditDistance(word, candidates[i]);
    if (d <= limit) scored.emplace_back(d, i);
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::string> result;
  for (size_t k = 0; k < scored.size() && k < max_results; ++k)
    result.push_back(candidates[scored[k].second]);
  return result;
}

std::string DidYouMean(std::string_view word, std::span<const std::string> candidates) {
  return DidYouMeanText(Closest(word, candidates, 2));
}

std::string DidYouMeanText(std::span<const std::string> near) {
  if (near.empty()) return "";
  std::string text = " (did you mean \"" + near[0] + "\"";
  if (near.size() > 1) text += " or \"" + near[1] + "\"";
  return text + "?)";
}

}  // namespace els
