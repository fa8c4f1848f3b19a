#include "io/nearest_name.hpp"

#include <algorithm>

namespace wingbeat::io {

namespace {

/// Optimal string alignment distance: Levenshtein with a swap of neighbours as one edit
/// ("rnu" is one edit from "run").
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

}  // namespace

std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best, begun;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  int begins = 0;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) best_distance = d, best = c;
    if (word.size() >= 2 && c.rfind(word, 0) == 0) ++begins, begun = c;
  }
  if (best.empty() && begins == 1) return begun;
  return best;
}

}  // namespace wingbeat::io
