#pragma once
// Zero-lag (forward-backward) application of a cascade of second-order sections, computing what
// scipy.signal.filtfilt(b, a, x) computes with its defaults (method='pad', padtype='odd'):
//   1. extend x at both ends by `padlen` samples of odd reflection about the end samples,
//      2 x[0] - x[padlen..1] before and 2 x[n-1] - x[n-2..n-1-padlen] after;
//   2. run the filter forward from the steady state it would have for a constant input equal to
//      the first extended sample (scipy: lfilter_zi(b, a) * ext[0]);
//   3. run it backward over the result, from the steady state for its last sample;
//   4. drop the padding.
// The sections run as a cascade (better conditioned than the expanded (b, a) polynomials, same
// filter); docs/stages/filter.md records how closely this matches scipy's (b, a) form.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "stages/filter/butterworth.hpp"

namespace quadwalk {

// scipy.signal.filtfilt's default pad length for an order-`order` filter:
// 3 * max(len(a), len(b)) = 3 * (order + 1). pad_factor replaces the 3.
int default_padlen(int order, int pad_factor = 3);

class ZeroLagFilter {
 public:
  // Throws NumericsError("filter", ...) if padlen < 0 or a section has no steady state (a pole at
  // z = 1).
  ZeroLagFilter(std::vector<Biquad> sos, int padlen);

  const std::vector<Biquad>& sections() const { return sos_; }
  int padlen() const { return padlen_; }
  // Shortest signal accepted (scipy needs more samples than padlen).
  Eigen::Index min_length() const { return static_cast<Eigen::Index>(padlen_) + 1; }

  // Filters `channels.size()` signals of `n` contiguous finite samples each, in place. Several
  // channels are run together, which hides the latency of the recursion; results do not depend
  // on how channels are grouped (bit for bit unless the compiler contracts into FMA).
  // Throws NumericsError if n < min_length().
  void apply_inplace(std::span<double* const> channels, Eigen::Index n) const;

  Eigen::VectorXd apply(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  // Each column of x is one channel.
  Eigen::MatrixXd apply_columns(const Eigen::Ref<const Eigen::MatrixXd>& x) const;
  void apply_columns_inplace(Eigen::Ref<Eigen::MatrixXd> x) const;

 private:
  std::vector<Biquad> sos_;
  // Per section (z1, z2) of the steady state for a unit constant input to the cascade.
  std::vector<double> zi_;
  int padlen_;
};

// One-call form: ZeroLagFilter(sos, padlen).apply(x).
Eigen::VectorXd filtfilt(const std::vector<Biquad>& sos, const Eigen::Ref<const Eigen::VectorXd>& x,
                         int padlen);

}  // namespace quadwalk
