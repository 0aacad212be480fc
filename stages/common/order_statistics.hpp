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

// The quantiles p_lo <= p_hi of `v` (non-empty; its order is changed, hence taken by value),
// from one copy: p_hi's order statistics are selected first, which leaves the smaller values
// before them, among which p_lo's are then selected. The bootstraps' 95 % intervals.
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

// One quantile, p in [0, 1]: one selection (the second one above never runs).
inline double interpolated_quantile(std::vector<double> v, double p) {
  return interpolated_quantiles(std::move(v), p, p).first;
}

}  // namespace quadwalk
