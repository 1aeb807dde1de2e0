#include "castor/core/nearest_name.hpp"

#include <algorithm>

namespace castor {

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::optional<std::string> nearestName(const std::string& name, const std::vector<std::string>& known, std::size_t max_distance) {
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const std::string& k : known) {
    const std::size_t d = editDistance(k, name);
    if (d <= max_distance && (!best || d < best_distance)) best_distance = d, best = k;
  }
  return best;
}

}  // namespace castor
