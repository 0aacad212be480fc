#pragma once
// Tunables of the filter stage. docs/stages/filter.md explains each, with the config keys
// (filter: {reading, cutoff_hz, marker_cutoff_hz, filter_markers}).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace quadwalk {

// Two readings of the paper's "low-pass filtered at 25 Hz with a zero-lag digital fourth-order
// Butterworth filter" (Methods, Empirical measurements).
enum class FilterReading {
  // A 2nd-order Butterworth run forward and backward: 4th order overall, zero lag, with the
  // cutoff of each pass raised (Winter's correction) so the overall -3 dB point is at the
  // requested cutoff. Biomechanics practice (Winter, "Biomechanics and Motor Control of Human
  // Movement").
  second_order_twice,
  // A 4th-order Butterworth designed at the requested cutoff and run forward and backward, as
  // scipy.signal.filtfilt(*butter(4, fc / (fs / 2)), x): 8th order overall, no correction (the
  // overall -3 dB point falls below the requested cutoff, 22.4 Hz for 25 Hz at 1000 Hz).
  fourth_order_design,
};

// "second_order_twice" / "fourth_order_design".
std::string_view to_string(FilterReading reading);
// Inverse of to_string; nullopt for any other string (the caller names the file and key).
std::optional<FilterReading> parse_filter_reading(std::string_view text);

struct FilterParams {
  // Which reading of "zero-lag fourth-order Butterworth" (config key filter.reading).
  FilterReading reading = FilterReading::second_order_twice;
  // Cutoff for the ground reaction force, Hz (config key filter.cutoff_hz); the paper's 25 Hz.
  double force_cutoff_hz = 25.0;
  // Cutoff for the marker trajectories before differentiation, Hz (filter.marker_cutoff_hz).
  double marker_cutoff_hz = 10.0;
  // Whether markers are filtered at all (filter.filter_markers); if not they pass unchanged.
  bool filter_markers = true;
  // Odd-reflection padding at each end = pad_factor * (order per pass + 1) samples; 3 is
  // scipy.signal.filtfilt's default (3 * max(len(a), len(b))).
  int pad_factor = 3;
  // Interior force gaps up to this long are filled by linear interpolation before filtering
  // (5 samples at 1000 Hz); longer gaps split the record into separately filtered segments.
  double max_force_gap_s = 0.005;
  // Interior marker gaps up to this long are filled by monotone cubic Hermite interpolation
  // (12 frames at 240 Hz).
  double max_marker_gap_s = 0.05;

  // One sentence per problem that does not depend on the data (empty = valid).
  std::vector<std::string> validate() const;
  // The same plus the checks against the sampling rates (cutoffs below Nyquist). The marker rate
  // is checked only when filter_markers is set.
  std::vector<std::string> validate(double force_rate_hz, double marker_rate_hz) const;
};

}  // namespace quadwalk
