#pragma once
// The "did you mean ...?" of error messages: the known name nearest a misspelt one.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace castor {

/// Levenshtein distance: the fewest one-character insertions, deletions or substitutions that
/// turn `a` into `b`.
std::size_t editDistance(const std::string& a, const std::string& b);

/// The name in `known` nearest `name` by edit distance, if it is at most `max_distance` away;
/// of equally near names, the first. None if `known` is empty or every name is farther.
std::optional<std::string> nearestName(const std::string& name, const std::vector<std::string>& known, std::size_t max_distance);

}  // namespace castor
