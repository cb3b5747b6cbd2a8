#include "lang/suggest.h"

#include <algorithm>
#include <cctype>
#include <numeric>

namespace els {

int EditDistance(std::string_view a, std::string_view b) {
  auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  std::vector<int> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      int substitute = diagonal + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitute});
    }
  }
  return row[b.size()];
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
  std::vector<std::string> near = Closest(word, candidates, 2);
  if (near.empty()) return "";
  std::string text = " (did you mean \"" + near[0] + "\"";
  if (near.size() > 1) text += " or \"" + near[1] + "\"";
  return text + "?)";
}

}  // namespace els
