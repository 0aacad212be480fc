#include "stages/filter/filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <utility>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"
#include "stages/filter/zero_lag.hpp"

namespace quadwalk {

namespace {

// A number as messages show it ("25", "0.05", not std::to_string's "25.000000").

// Fills x[i0+1 .. i1-1] (x[i0], x[i1] present) on a straight line.
void fill_linear(double* x, Eigen::Index i0, Eigen::Index i1) {
  const double h = static_cast<double>(i1 - i0);
  for (Eigen::Index i = i0 + 1; i < i1; ++i) {
    const double t = static_cast<double>(i - i0) / h;
    x[i] = (1.0 - t) * x[i0] + t * x[i1];
  }
}

// Fills x[i0+1 .. i1-1] with a cubic Hermite curve through x[i0] and x[i1]. The end slopes are
// the one-sided differences to the outer neighbours (x[i0] - x[i0-1], x[i1+1] - x[i1]) where those
// were present in the input, else the secant; then the Fritsch-Carlson (PCHIP) limiter: a slope
// of the wrong sign is zeroed and large slopes are scaled so the fill stays monotone between
// x[i0] and x[i1] (no overshoot from a noisy slope). A straight line is reproduced exactly.
void fill_monotone_cubic(double* x, const std::vector<char>& present, Eigen::Index n,
                         Eigen::Index i0, Eigen::Index i1) {
  const double h = static_cast<double>(i1 - i0);
  const double d = (x[i1] - x[i0]) / h;  // secant slope per sample
  double m0 = (i0 > 0 && present[i0 - 1]) ? x[i0] - x[i0 - 1] : d;
  double m1 = (i1 + 1 < n && present[i1 + 1]) ? x[i1 + 1] - x[i1] : d;
  if (d == 0.0) {
    m0 = 0.0;
    m1 = 0.0;
  } else {
    if (m0 * d <= 0.0) m0 = 0.0;
    if (m1 * d <= 0.0) m1 = 0.0;
    const double alpha = m0 / d;
    const double beta = m1 / d;
    const double r2 = alpha * alpha + beta * beta;
    if (r2 > 9.0) {
      const double tau = 3.0 / std::sqrt(r2);
      m0 = tau * alpha * d;
      m1 = tau * beta * d;
    }
  }
  for (Eigen::Index i = i0 + 1; i < i1; ++i) {
    const double t = static_cast<double>(i - i0) / h;
    const double t2 = t * t;
    const double t3 = t2 * t;
    const double h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
    const double h10 = t3 - 2.0 * t2 + t;
    const double h01 = -2.0 * t3 + 3.0 * t2;
    const double h11 = t3 - t2;
    x[i] = h00 * x[i0] + h10 * h * m0 + h01 * x[i1] + h11 * h * m1;
  }
}

// True when no sample of x[0 .. n) is NaN or infinite. x - x is 0 for a finite x and NaN
// otherwise, and a sum with a NaN in it is NaN: four partial sums, so the additions do not each
// wait on the one before (Eigen's allFinite took as long as a filter pass over the markers).
bool all_finite(const double* x, Eigen::Index n) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  Eigen::Index i = 0;
  for (; i + 4 <= n; i += 4) {
    s0 += x[i] - x[i];
    s1 += x[i + 1] - x[i + 1];
    s2 += x[i + 2] - x[i + 2];
    s3 += x[i + 3] - x[i + 3];
  }
  for (; i < n; ++i) s0 += x[i] - x[i];
  return (s0 + s1) + (s2 + s3) == 0.0;
}

}  // namespace

FilterDesign design_filter(FilterReading reading, double cutoff_hz, double rate_hz,
                           int pad_factor) {
  FilterDesign d;
  d.reading = reading;
  d.applied = true;
  d.rate_hz = rate_hz;
  d.passes = 2;
  d.cutoff_hz = cutoff_hz;
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    throw NumericsError("filter", "sampling rate must be positive, got " + message_number(rate_hz));
  }
  if (!(cutoff_hz > 0.0 && cutoff_hz < rate_hz / 2.0)) {
    throw NumericsError("filter", "cutoff " + message_number(cutoff_hz) +
                                      " Hz must lie between 0 and the Nyquist frequency (" +
                                      message_number(rate_hz / 2.0) + " Hz)");
  }
  switch (reading) {
    case FilterReading::second_order_twice:
      // Each pass designed above the requested cutoff so the two passes together are -3 dB
      // there: tan(pi fd / fs) = tan(pi fc / fs) / C, C = (sqrt(2) - 1)^(1/4) = 0.802.
      d.order_per_pass = 2;
      d.wn = cascade_design_wn(cutoff_hz, rate_hz, d.order_per_pass, d.passes);
      break;
    case FilterReading::fourth_order_design:
      // scipy.signal.butter(4, fc / (fs / 2)): no correction.
      d.order_per_pass = 4;
      d.wn = cutoff_hz / (rate_hz / 2.0);
      break;
  }
  d.overall_order = d.order_per_pass * d.passes;
  d.design_cutoff_hz = d.wn * rate_hz / 2.0;
  d.minus3db_hz = cascade_minus3db_hz(d.wn, rate_hz, d.order_per_pass, d.passes);
  d.padlen = default_padlen(d.order_per_pass, pad_factor);
  d.sos = butter_lowpass_sos(d.order_per_pass, d.wn);
  return d;
}

Eigen::Index max_gap_samples(double max_gap_s, double rate_hz) {
  if (!(max_gap_s > 0.0) || !(rate_hz > 0.0)) return 0;
  return static_cast<Eigen::Index>(std::floor(max_gap_s * rate_hz + 1e-6));
}

std::vector<ChannelGaps> fill_and_filter(Eigen::Ref<Eigen::MatrixXd> x, const FilterDesign& design,
                                         Eigen::Index max_gap_samples, GapFill fill) {
  std::vector<double*> columns;
  for (Eigen::Index c = 0; c < x.cols(); ++c) columns.push_back(x.col(c).data());
  return fill_and_filter(columns, x.rows(), design, max_gap_samples, fill);
}

std::vector<ChannelGaps> fill_and_filter(std::span<double* const> columns, Eigen::Index n,
                                         const FilterDesign& design, Eigen::Index max_gap_samples,
                                         GapFill fill) {
  const auto nc = static_cast<Eigen::Index>(columns.size());
  std::vector<ChannelGaps> gaps(static_cast<std::size_t>(nc));
  // Contiguous segments (start, length) -> the columns that have exactly that segment; columns
  // sharing segments (the usual case: a whole row missing) are filtered together.
  std::map<std::pair<Eigen::Index, Eigen::Index>, std::vector<Eigen::Index>> segments;
  // Which samples were present in the input, per column.
  std::vector<std::vector<char>> present_cols(static_cast<std::size_t>(nc));

  for (Eigen::Index c = 0; c < nc; ++c) {
    double* const col = columns[static_cast<std::size_t>(c)];
    if (n > 0 && all_finite(col, n)) {  // nothing to fill
      segments[{0, n}].push_back(c);
      continue;
    }
    ChannelGaps& g = gaps[static_cast<std::size_t>(c)];
    std::vector<char>& present = present_cols[static_cast<std::size_t>(c)];
    present.assign(static_cast<std::size_t>(n), 0);
    Eigen::Index first = -1;
    Eigen::Index last = -1;
    for (Eigen::Index i = 0; i < n; ++i) {
      present[i] = std::isfinite(col[i]) ? 1 : 0;
      if (present[i]) {
        if (first < 0) first = i;
        last = i;
      } else {
        col[i] = kNaN;  // +-inf counts as missing too
      }
    }
    if (first < 0) continue;
    // Interior gaps.
    Eigen::Index prev = first;  // last present sample seen
    for (Eigen::Index i = first + 1; i <= last; ++i) {
      if (!present[i]) continue;
      const Eigen::Index gap = i - prev - 1;
      if (gap > 0 && gap <= max_gap_samples) {
        if (fill == GapFill::linear) {
          fill_linear(col, prev, i);
        } else {
          fill_monotone_cubic(col, present, n, prev, i);
        }
        g.filled += gap;
      }
      prev = i;
    }
    // Segments of finite samples after filling.
    Eigen::Index i = first;
    while (i <= last) {
      if (std::isnan(col[i])) {
        ++i;
        continue;
      }
      Eigen::Index j = i;
      while (j <= last && !std::isnan(col[j])) ++j;
      segments[{i, j - i}].push_back(c);
      i = j;
    }
  }

  const ZeroLagFilter filter(design.sos, design.padlen);
  std::vector<double*> ptrs;
  std::vector<Eigen::Index> kept(static_cast<std::size_t>(nc), 0);  // samples filtered, per column
  for (const auto& [seg, cols] : segments) {
    const auto [start, len] = seg;
    if (len < filter.min_length()) {
      for (Eigen::Index c : cols) {
        double* col = columns[static_cast<std::size_t>(c)];
        const std::vector<char>& present = present_cols[static_cast<std::size_t>(c)];
        ChannelGaps& g = gaps[static_cast<std::size_t>(c)];
        for (Eigen::Index i = start; i < start + len; ++i) {
          col[i] = kNaN;
          // Filled samples go back to missing; only samples that were present are data lost.
          if (present.empty() || present[i]) {
            ++g.dropped;
          } else {
            --g.filled;
          }
        }
      }
      continue;
    }
    ptrs.clear();
    for (Eigen::Index c : cols) {
      ptrs.push_back(columns[static_cast<std::size_t>(c)] + start);
      ChannelGaps& g = gaps[static_cast<std::size_t>(c)];
      ++g.segments;
      kept[static_cast<std::size_t>(c)] += len;
    }
    filter.apply_inplace(ptrs, len);
  }

  for (std::size_t c = 0; c < gaps.size(); ++c) gaps[c].missing = n - kept[c];
  return gaps;
}

FilterOutput run_filter(const FilterInput& input, const FilterParams& params) {
  return run_filter(FilterInput(input), params);
}

FilterOutput run_filter(FilterInput&& input, const FilterParams& params) {
  // Without markers their rate and cutoff do not matter.
  const bool markers = params.filter_markers && !input.markers_m.empty();
  FilterParams checked = params;
  checked.filter_markers = markers;
  const std::vector<std::string> problems =
      checked.validate(input.force_rate_hz, input.marker_rate_hz);
  if (!problems.empty()) {
    std::string msg = "invalid parameters:";
    for (const std::string& p : problems) msg += " " + p;
    throw NumericsError("filter", msg);
  }
  if (input.force_N.cols() != 3) {
    throw NumericsError("filter", "force must have 3 columns (Fx, Fy, Fz), got " +
                                      std::to_string(input.force_N.cols()));
  }
  for (std::size_t k = 0; k < input.markers_m.size(); ++k) {
    if (input.markers_m[k].cols() != 3) {
      throw NumericsError("filter", "marker " + std::to_string(k) +
                                        " must have 3 columns (x, y, z), got " +
                                        std::to_string(input.markers_m[k].cols()));
    }
    if (input.markers_m[k].rows() != input.markers_m.front().rows()) {
      throw NumericsError("filter", "marker " + std::to_string(k) + " has " +
                                        std::to_string(input.markers_m[k].rows()) +
                                        " samples, marker 0 " +
                                        std::to_string(input.markers_m.front().rows()) +
                                        ": the markers share one time base");
    }
  }

  FilterOutput out;
  out.force_design =
      design_filter(params.reading, params.force_cutoff_hz, input.force_rate_hz, params.pad_factor);
  out.force_N = std::move(input.force_N);
  const std::vector<ChannelGaps> fg = fill_and_filter(
      out.force_N, out.force_design, max_gap_samples(params.max_force_gap_s, input.force_rate_hz),
      GapFill::linear);
  std::copy(fg.begin(), fg.end(), out.force_gaps.begin());

  out.markers_m = std::move(input.markers_m);
  out.marker_gaps.resize(out.markers_m.size());
  if (markers) {
    out.marker_design = design_filter(params.reading, params.marker_cutoff_hz, input.marker_rate_hz,
                                      params.pad_factor);
    const Eigen::Index max_gap = max_gap_samples(params.max_marker_gap_s, input.marker_rate_hz);
    // Every marker's columns in one call: those with the same segments (all of them, without
    // gaps) share the filter's lanes, four at a time instead of three per marker.
    std::vector<double*> columns;
    for (auto& m : out.markers_m) {
      for (Eigen::Index c = 0; c < 3; ++c) columns.push_back(m.col(c).data());
    }
    const std::vector<ChannelGaps> mg = fill_and_filter(
        columns, out.markers_m.front().rows(), out.marker_design, max_gap, GapFill::monotone_cubic);
    for (std::size_t k = 0; k < out.markers_m.size(); ++k) {
      const auto first = mg.begin() + static_cast<std::ptrdiff_t>(3 * k);
      std::copy(first, first + 3, out.marker_gaps[k].begin());
    }
  } else {
    out.marker_design.reading = params.reading;
    out.marker_design.applied = false;
    out.marker_design.rate_hz = input.marker_rate_hz;
    for (std::size_t k = 0; k < out.markers_m.size(); ++k) {
      for (Eigen::Index c = 0; c < 3; ++c) {
        out.marker_gaps[k][static_cast<std::size_t>(c)].missing =
            out.markers_m[k].col(c).array().isNaN().count();
      }
    }
  }
  return out;
}

}  // namespace quadwalk
