#pragma once
// The linearly interpolated quantile of a sample (numpy's default "linear" method): position
// p (n - 1) among the sorted values, interpolated between the two order statistics either side.
// Only those two are needed, so they are selected (nth_element, then the smallest value after
// it) rather than the whole sample sorted: the same numbers as a sort, in linear time.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace quadwalk {

// p in [0, 1]; `v` non-empty (its order is changed, hence taken by value).
inline double interpolated_quantile(std::vector<double> v, double p) {
  const double pos = p * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto at_lo = v.begin() + static_cast<std::ptrdiff_t>(lo);
  std::nth_element(v.begin(), at_lo, v.end());
  const double a = *at_lo;
  const double b = lo + 1 < v.size() ? *std::min_element(at_lo + 1, v.end()) : a;
  return a + (pos - static_cast<double>(lo)) * (b - a);
}

}  // namespace quadwalk
