#pragma once
// The p-quantile of a sample, linear between order statistics (R's type 7, Hyndman and Fan
// 1996 definition 7): the bootstrap intervals (identification, psychometric fit) and the
// validation programs' tables use this one definition.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

namespace balance::sim {

// `sorted` in ascending order; NaN when it is empty.
inline double sortedQuantile(std::span<const double> sorted, double p) {
  if (sorted.empty()) return std::nan("");
  const double h = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(sorted.size() - 1, lo + 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

// Any order (sorted here, on the copy).
inline double quantile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  return sortedQuantile(values, p);
}

}  // namespace balance::sim
