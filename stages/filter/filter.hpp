#pragma once
// The filter stage: zero-lag Butterworth low-pass of the ground reaction force (the paper's
// "low-pass filtered at 25 Hz with a zero-lag digital fourth-order Butterworth filter") and of
// the marker trajectories, with short gaps filled first. docs/stages/filter.md.

#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

#include "stages/filter/butterworth.hpp"
#include "stages/filter/params.hpp"

namespace quadwalk {

struct FilterInput {
  double force_rate_hz = 0.0;
  Eigen::MatrixXd force_N;  // N x 3 (Fx, Fy, Fz); NaN = missing
  double marker_rate_hz = 0.0;
  std::vector<Eigen::MatrixXd> markers_m;  // each M x 3 (x, y, z); NaN = missing
};

// The filter actually used for one record (force or markers).
struct FilterDesign {
  FilterReading reading = FilterReading::second_order_twice;
  bool applied = false;           // false for markers when filter_markers is off
  double rate_hz = 0.0;           // sampling rate of the record
  int order_per_pass = 0;         // Butterworth order of the designed filter (2 or 4)
  int passes = 0;                 // forward + backward = 2
  int overall_order = 0;          // order_per_pass * passes (roll-off 6 dB/octave per order)
  double cutoff_hz = 0.0;         // requested cutoff
  double design_cutoff_hz = 0.0;  // cutoff of each pass, after the double-pass correction
  double wn = 0.0;                // design_cutoff_hz / (rate_hz / 2): scipy's Wn
  double minus3db_hz = 0.0;       // where the whole zero-lag filter is 3 dB down
  int padlen = 0;                 // odd-reflection padding at each end, samples
  std::vector<Biquad> sos;        // the per-pass sections
};

// Gap handling of one channel (one column).
struct ChannelGaps {
  Eigen::Index filled = 0;    // interior missing samples filled by interpolation, then filtered
  Eigen::Index segments = 0;  // contiguous segments that were filtered
  Eigen::Index dropped = 0;   // present samples set to NaN: their segment was too short to filter
  Eigen::Index missing = 0;   // NaN samples in the output (leading/trailing, long gaps, dropped)
};

struct FilterOutput {
  Eigen::MatrixXd force_N;                 // same shape as the input, filtered
  std::vector<Eigen::MatrixXd> markers_m;  // same shapes; unchanged if filter_markers is off
  FilterDesign force_design;
  FilterDesign marker_design;
  std::array<ChannelGaps, 3> force_gaps{};              // Fx, Fy, Fz
  std::vector<std::array<ChannelGaps, 3>> marker_gaps;  // per marker: x, y, z
};

// Designs the filter of `reading` for a record sampled at rate_hz with the requested cutoff.
// Throws NumericsError("filter", ...) if the cutoff is not between 0 and Nyquist.
FilterDesign design_filter(FilterReading reading, double cutoff_hz, double rate_hz,
                           int pad_factor = 3);

// How interior gaps are filled before filtering.
enum class GapFill {
  linear,         // straight line between the samples either side (force)
  monotone_cubic  // cubic Hermite, end slopes from the neighbouring samples, PCHIP limiter
};

// Gap filling and segment-wise zero-lag filtering of the columns of x, in place (the core of
// run_filter, exposed for tests). Interior runs of missing (non-finite) samples up to
// max_gap_samples long are filled; longer runs and leading/trailing runs stay NaN; each remaining
// contiguous segment is filtered on its own, or set to NaN if shorter than the filter accepts.
std::vector<ChannelGaps> fill_and_filter(Eigen::Ref<Eigen::MatrixXd> x, const FilterDesign& design,
                                         Eigen::Index max_gap_samples, GapFill fill);
// The same for n samples of each of `columns` (every marker's x, y and z at once: columns with
// the same segments are filtered side by side, in the filter's SIMD lanes). Gaps per column.
std::vector<ChannelGaps> fill_and_filter(std::span<double* const> columns, Eigen::Index n,
                                         const FilterDesign& design, Eigen::Index max_gap_samples,
                                         GapFill fill);

// Longest gap, in samples, that max_gap_s allows at rate_hz: floor(max_gap_s * rate_hz), with a
// tolerance of 1e-6 samples for the rounding of the product.
Eigen::Index max_gap_samples(double max_gap_s, double rate_hz);

// The stage. Throws NumericsError("filter", ...) for invalid parameters (see
// FilterParams::validate) or inputs of the wrong shape. Missing data are not an error: what
// cannot be filtered comes back NaN and is counted in the gap reports. With no markers, the
// marker rate and cutoff are not checked and marker_design.applied is false.
FilterOutput run_filter(const FilterInput& input, const FilterParams& params);
// The same, filtering the input's arrays in place and moving them into the output (no copy).
FilterOutput run_filter(FilterInput&& input, const FilterParams& params);

}  // namespace quadwalk
