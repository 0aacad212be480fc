#include "stages/filter/zero_lag.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "stages/common/errors.hpp"

namespace quadwalk {

namespace {

// Samples per block: every section runs over one block before the next block, so the block
// stays in L1 cache while the sections pass over it.
constexpr Eigen::Index kBlock = 1024;
constexpr std::size_t kMaxLanes = 4;

// Two lanes in one SIMD register (SSE2 on x86-64, NEON on arm64), so the per-sample arithmetic
// of two channels costs one instruction stream. Each lane rounds exactly as scalar code does.
#if defined(__GNUC__)
using Pair = double __attribute__((vector_size(16)));
#else
struct Pair {
  double v[2];
  double operator[](int i) const { return v[i]; }
  friend Pair operator+(Pair a, Pair b) { return {{a.v[0] + b.v[0], a.v[1] + b.v[1]}}; }
  friend Pair operator-(Pair a, Pair b) { return {{a.v[0] - b.v[0], a.v[1] - b.v[1]}}; }
  friend Pair operator*(Pair a, Pair b) { return {{a.v[0] * b.v[0], a.v[1] * b.v[1]}}; }
};
#endif

struct PairBiquad {
  Pair b0, b1, b2, a1, a2;
};

// Runs NS consecutive sections over samples [base, base + m) of L lanes, in place, forward or
// backward, in transposed direct form II (scipy's lfilter, same operation order). Lanes go in
// pairs; with odd L the last pair computes its lane twice and stores it once. `st` holds (z1, z2)
// of each of the NS sections for each lane: st[(2 s + k) L + l].
template <int L, int NS, bool Reverse>
void run_block(const Biquad* sos, double* const* p, Eigen::Index base, Eigen::Index m, double* st) {
  constexpr int V = (L + 1) / 2;
  constexpr auto hi = [](int v) { return 2 * v + 1 < L ? 2 * v + 1 : 2 * v; };
  PairBiquad q[NS];
  Pair z1[NS][V];
  Pair z2[NS][V];
  for (int s = 0; s < NS; ++s) {
    const Biquad& c = sos[s];
    q[s] = {Pair{c.b0, c.b0}, Pair{c.b1, c.b1}, Pair{c.b2, c.b2}, Pair{c.a1, c.a1},
            Pair{c.a2, c.a2}};
    const double* s1 = st + 2 * s * L;
    const double* s2 = s1 + L;
    for (int v = 0; v < V; ++v) {
      z1[s][v] = Pair{s1[2 * v], s1[hi(v)]};
      z2[s][v] = Pair{s2[2 * v], s2[hi(v)]};
    }
  }
  for (Eigen::Index k = 0; k < m; ++k) {
    const Eigen::Index j = Reverse ? base + m - 1 - k : base + k;
    // Unrolled so every state lives in a register. The lane pairs' recursions are independent,
    // and section 2 of one sample is independent of section 1 of the next, so the CPU overlaps
    // them instead of waiting on one recursion's latency.
#pragma GCC unroll 2
    for (int v = 0; v < V; ++v) {
      Pair x = Pair{p[2 * v][j], p[hi(v)][j]};
#pragma GCC unroll 2
      for (int s = 0; s < NS; ++s) {
        // The chain from z1 back to z1 is one add, one multiply and one subtraction.
        const Pair y = z1[s][v] + q[s].b0 * x;
        z1[s][v] = (z2[s][v] + q[s].b1 * x) - q[s].a1 * y;
        z2[s][v] = q[s].b2 * x - q[s].a2 * y;
        x = y;
      }
      p[2 * v][j] = x[0];
      if (2 * v + 1 < L) p[2 * v + 1][j] = x[1];
    }
  }
  for (int s = 0; s < NS; ++s) {
    double* s1 = st + 2 * s * L;
    double* s2 = s1 + L;
    for (int v = 0; v < V; ++v) {
      s1[2 * v] = z1[s][v][0];
      s2[2 * v] = z2[s][v][0];
      if (2 * v + 1 < L) {
        s1[2 * v + 1] = z1[s][v][1];
        s2[2 * v + 1] = z2[s][v][1];
      }
    }
  }
}

// Runs the whole cascade over samples [0, count) of L lanes (lane l at ptr[l][0 .. count)), in
// place. `state` holds (z1, z2) of every section for every lane, state[(2 s + k) L + l], and is
// carried across calls, so a pass can be split over the left pad, the signal and the right pad
// without copying them together. Blocks keep the samples in L1 cache while the sections (two at
// a time) pass over them.
template <int L, bool Reverse>
void run_sections(const std::vector<Biquad>& sos, double* const* ptr, Eigen::Index count,
                  double* state) {
  double* p[L];
  for (int l = 0; l < L; ++l) p[l] = ptr[l];
  const std::size_t ns = sos.size();
  for (Eigen::Index done = 0; done < count; done += kBlock) {
    const Eigen::Index m = std::min(kBlock, count - done);
    const Eigen::Index base = Reverse ? count - done - m : done;  // the block is [base, base + m)
    std::size_t s = 0;
    for (; s + 2 <= ns; s += 2) run_block<L, 2, Reverse>(&sos[s], p, base, m, state + 2 * s * L);
    if (s < ns) run_block<L, 1, Reverse>(&sos[s], p, base, m, state + 2 * s * L);
  }
}

// Sets every section's state to its steady state for a constant input equal to u[l] per lane.
template <int L>
void steady_state(const std::vector<double>& zi, std::size_t ns, const double* u, double* state) {
  for (std::size_t s = 0; s < ns; ++s) {
    for (int l = 0; l < L; ++l) {
      state[2 * s * L + l] = zi[2 * s] * u[l];
      state[(2 * s + 1) * L + l] = zi[2 * s + 1] * u[l];
    }
  }
}

// filtfilt of L lanes of n samples each, in place. Only the 2 x padlen padding samples per lane
// are stored apart; the signal itself is filtered where it lies.
template <int L>
void filtfilt_lanes(const std::vector<Biquad>& sos, const std::vector<double>& zi,
                    Eigen::Index padlen, double* const* ch, Eigen::Index n,
                    std::vector<double>& pads, std::vector<double>& state) {
  const Eigen::Index p = padlen;
  const std::size_t ns = sos.size();
  pads.resize(static_cast<std::size_t>(2 * p * L));
  state.resize(2 * ns * L);
  double* left[L];
  double* right[L];
  double* sig[L];
  double u[L];
  for (int l = 0; l < L; ++l) {
    sig[l] = ch[l];
    left[l] = pads.data() + 2 * p * l;
    right[l] = left[l] + p;
    const double* x = ch[l];
    const double x0 = x[0];
    const double xn = x[n - 1];
    // Odd reflection about the end samples (scipy's odd_ext).
    for (Eigen::Index i = 0; i < p; ++i) left[l][i] = 2.0 * x0 - x[p - i];
    for (Eigen::Index k = 0; k < p; ++k) right[l][k] = 2.0 * xn - x[n - 2 - k];
    u[l] = p > 0 ? left[l][0] : x0;
  }
  // Forward over left pad, signal, right pad, from the steady state for the first sample.
  steady_state<L>(zi, ns, u, state.data());
  run_sections<L, false>(sos, left, p, state.data());
  run_sections<L, false>(sos, sig, n, state.data());
  run_sections<L, false>(sos, right, p, state.data());
  // Backward from the steady state for the last forward output; the left pad's backward output
  // would be discarded, so it is not computed.
  for (int l = 0; l < L; ++l) u[l] = p > 0 ? right[l][p - 1] : sig[l][n - 1];
  steady_state<L>(zi, ns, u, state.data());
  run_sections<L, true>(sos, right, p, state.data());
  run_sections<L, true>(sos, sig, n, state.data());
}

}  // namespace

int default_padlen(int order, int pad_factor) {
  return pad_factor * (order + 1);
}

ZeroLagFilter::ZeroLagFilter(std::vector<Biquad> sos, int padlen)
    : sos_(std::move(sos)), padlen_(padlen) {
  if (padlen_ < 0) {
    throw NumericsError("filter", "pad length must be >= 0, got " + std::to_string(padlen_));
  }
  // Steady state of each section (transposed direct form II) for a constant input u:
  //   y = g u with g = (b0 + b1 + b2) / (1 + a1 + a2), z2 = (b2 - a2 g) u,
  //   z1 = (b1 + b2 - (a1 + a2) g) u.
  // Section s sees the input scaled by the DC gains of the sections before it (scipy's
  // sosfilt_zi); the cascade's state is then the one lfilter_zi gives for the product (b, a).
  zi_.reserve(2 * sos_.size());
  double scale = 1.0;
  for (const Biquad& q : sos_) {
    const double den = 1.0 + q.a1 + q.a2;
    if (den == 0.0) {
      throw NumericsError("filter",
                          "a filter section has a pole at z = 1, so it has no steady "
                          "state to start from");
    }
    const double g = (q.b0 + q.b1 + q.b2) / den;
    zi_.push_back(scale * (q.b1 + q.b2 - (q.a1 + q.a2) * g));
    zi_.push_back(scale * (q.b2 - q.a2 * g));
    scale *= g;
  }
}

void ZeroLagFilter::apply_inplace(std::span<double* const> channels, Eigen::Index n) const {
  if (channels.empty()) return;
  if (n < min_length()) {
    throw NumericsError("filter", "a signal of " + std::to_string(n) +
                                      " samples is too short for zero-lag filtering with " +
                                      std::to_string(padlen_) +
                                      " samples of padding (needs at least " +
                                      std::to_string(min_length()) + ")");
  }
  std::vector<double> pads;
  std::vector<double> state;
  for (std::size_t c = 0; c < channels.size(); c += kMaxLanes) {
    const std::size_t lanes = std::min(kMaxLanes, channels.size() - c);
    double* const* ch = channels.data() + c;
    switch (lanes) {
      case 1:
        filtfilt_lanes<1>(sos_, zi_, padlen_, ch, n, pads, state);
        break;
      case 2:
        filtfilt_lanes<2>(sos_, zi_, padlen_, ch, n, pads, state);
        break;
      case 3:
        filtfilt_lanes<3>(sos_, zi_, padlen_, ch, n, pads, state);
        break;
      default:
        filtfilt_lanes<4>(sos_, zi_, padlen_, ch, n, pads, state);
        break;
    }
  }
}

Eigen::VectorXd ZeroLagFilter::apply(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  Eigen::VectorXd y = x;
  double* const ptr[1] = {y.data()};
  apply_inplace(ptr, y.size());
  return y;
}

Eigen::MatrixXd ZeroLagFilter::apply_columns(const Eigen::Ref<const Eigen::MatrixXd>& x) const {
  Eigen::MatrixXd y = x;
  apply_columns_inplace(y);
  return y;
}

void ZeroLagFilter::apply_columns_inplace(Eigen::Ref<Eigen::MatrixXd> x) const {
  std::vector<double*> cols;
  cols.reserve(static_cast<std::size_t>(x.cols()));
  for (Eigen::Index c = 0; c < x.cols(); ++c) cols.push_back(x.col(c).data());
  apply_inplace(cols, x.rows());
}

Eigen::VectorXd filtfilt(const std::vector<Biquad>& sos, const Eigen::Ref<const Eigen::VectorXd>& x,
                         int padlen) {
  return ZeroLagFilter(sos, padlen).apply(x);
}

}  // namespace quadwalk
