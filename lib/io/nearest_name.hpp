#pragma once
/// \file nearest_name.hpp
/// The valid name nearest to a misspelt one, for "did you mean" hints on commands, options,
/// sections and keys.

#include <string>
#include <vector>

namespace wingbeat::io {

/// The candidate nearest to `word`: the fewest single-letter insertions, deletions, changes and
/// swaps of neighbours (at most a third of the word, and at least 2, are allowed), or the one
/// candidate `word` begins; "" where none is near. Case-sensitive.
std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace wingbeat::io
