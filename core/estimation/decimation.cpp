#include "estimation/decimation.h"

#include <algorithm>

namespace passo {

std::vector<std::size_t> minMaxDecimate(const std::vector<double>& values, std::size_t buckets) {
  std::vector<std::size_t> indices;
  const std::size_t n = values.size();
  if (buckets == 0 || n <= 2 * buckets) {
    indices.resize(n);
    for (std::size_t i = 0; i < n; ++i) indices[i] = i;
    return indices;
  }
  indices.reserve(2 * buckets);
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t begin = b * n / buckets;
    const std::size_t end = (b + 1) * n / buckets;
    const auto first = values.begin() + static_cast<std::ptrdiff_t>(begin);
    const auto last = values.begin() + static_cast<std::ptrdiff_t>(end);
    const auto [lo, hi] = std::minmax_element(first, last);
    const auto iLo = static_cast<std::size_t>(lo - values.begin());
    const auto iHi = static_cast<std::size_t>(hi - values.begin());
    indices.push_back(std::min(iLo, iHi));
    if (iHi != iLo) indices.push_back(std::max(iLo, iHi));
  }
  return indices;
}

}  // namespace passo
