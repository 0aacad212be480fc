#pragma once
// The linearly interpolated quantile of a sample (numpy's default "linear" method): position
// p (n - 1) among the sorted values, interpolated between the two order statistics either side.
// Only those two are needed, so they are selected (nth_element, then the smallest value after
// it) rather than the whole sample sorted: the same numbers as a sort, in linear time.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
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

// Two quantiles p_lo <= p_hi of `v` (non-empty), each exactly as interpolated_quantile gives
// it, from one copy: p_hi's order statistics are selected first, which leaves the smaller
// values before them, among which p_lo's are then selected. The bootstraps' 95 % intervals.
inline std::pair<double, double> interpolated_quantiles(std::vector<double> v, double p_lo,
                                                        double p_hi) {
  const std::size_t n = v.size();
  const double pos_hi = p_hi * static_cast<double>(n - 1);
  const auto k_hi = static_cast<std::size_t>(std::floor(pos_hi));
  const auto at_hi = v.begin() + static_cast<std::ptrdiff_t>(k_hi);
  std::nth_element(v.begin(), at_hi, v.end());
  const double a_hi = *at_hi;
  const double b_hi = k_hi + 1 < n ? *std::min_element(at_hi + 1, v.end()) : a_hi;
  const double pos_lo = p_lo * static_cast<double>(n - 1);
  const auto k_lo = static_cast<std::size_t>(std::floor(pos_lo));
  double a_lo = a_hi, b_lo = b_hi;  // the same two order statistics when k_lo == k_hi
  if (k_lo < k_hi) {
    // [begin, at_hi) holds the k_hi smallest values: order statistics k_lo and k_lo + 1 of
    // the whole sample are theirs (the latter is a_hi when k_lo + 1 == k_hi).
    const auto at_lo = v.begin() + static_cast<std::ptrdiff_t>(k_lo);
    std::nth_element(v.begin(), at_lo, at_hi);
    a_lo = *at_lo;
    b_lo = k_lo + 1 < k_hi ? *std::min_element(at_lo + 1, at_hi) : a_hi;
  }
  return {a_lo + (pos_lo - static_cast<double>(k_lo)) * (b_lo - a_lo),
          a_hi + (pos_hi - static_cast<double>(k_hi)) * (b_hi - a_hi)};
}

}  // namespace quadwalk
