#include "stages/filter/params.hpp"

#include <cmath>
#include <sstream>
#include "stages/common/errors.hpp"

namespace quadwalk {

namespace {

void check_cutoff(std::vector<std::string>& out, const char* key, double cutoff_hz) {
  if (!std::isfinite(cutoff_hz) || cutoff_hz <= 0.0) {
    out.push_back(std::string("filter.") + key + " must be a positive number of Hz, got " +
                  message_number(cutoff_hz) + ".");
  }
}

void check_nyquist(std::vector<std::string>& out, const char* key, double cutoff_hz,
                   const char* record, double rate_hz) {
  if (!std::isfinite(rate_hz) || rate_hz <= 0.0) {
    out.push_back(std::string("The ") + record +
                  " sampling rate must be a positive number of Hz, got " + message_number(rate_hz) +
                  ".");
    return;
  }
  if (std::isfinite(cutoff_hz) && cutoff_hz > 0.0 && cutoff_hz >= rate_hz / 2.0) {
    out.push_back(std::string("filter.") + key + " (" + message_number(cutoff_hz) +
                  " Hz) must be below the Nyquist frequency of the " + record + " (" +
                  message_number(rate_hz / 2.0) + " Hz at " + message_number(rate_hz) +
                  " Hz sampling).");
  }
}

void check_gap(std::vector<std::string>& out, const char* key, double gap_s) {
  if (!std::isfinite(gap_s) || gap_s < 0.0) {
    out.push_back(std::string("filter.") + key +
                  " must be zero or a positive number of seconds, got " + message_number(gap_s) +
                  ".");
  }
}

}  // namespace

std::string_view to_string(FilterReading reading) {
  switch (reading) {
    case FilterReading::second_order_twice:
      return "second_order_twice";
    case FilterReading::fourth_order_design:
      return "fourth_order_design";
  }
  return "unknown";
}

std::optional<FilterReading> parse_filter_reading(std::string_view text) {
  if (text == "second_order_twice") return FilterReading::second_order_twice;
  if (text == "fourth_order_design") return FilterReading::fourth_order_design;
  return std::nullopt;
}

std::vector<std::string> FilterParams::validate() const {
  std::vector<std::string> out;
  if (reading != FilterReading::second_order_twice &&
      reading != FilterReading::fourth_order_design) {
    out.push_back("filter.reading must be \"second_order_twice\" or \"fourth_order_design\".");
  }
  check_cutoff(out, "cutoff_hz", force_cutoff_hz);
  if (filter_markers) check_cutoff(out, "marker_cutoff_hz", marker_cutoff_hz);
  if (pad_factor < 3) {
    out.push_back(
        "filter.pad_factor must be at least 3 (scipy's default, 3 x the filter length "
        "of padding at each end), got " +
        std::to_string(pad_factor) + ".");
  } else if (pad_factor > 1000) {
    out.push_back("filter.pad_factor must be at most 1000, got " + std::to_string(pad_factor) +
                  ".");
  }
  check_gap(out, "max_force_gap_s", max_force_gap_s);
  check_gap(out, "max_marker_gap_s", max_marker_gap_s);
  return out;
}

std::vector<std::string> FilterParams::validate(double force_rate_hz, double marker_rate_hz) const {
  std::vector<std::string> out = validate();
  check_nyquist(out, "cutoff_hz", force_cutoff_hz, "force record", force_rate_hz);
  if (filter_markers) {
    check_nyquist(out, "marker_cutoff_hz", marker_cutoff_hz, "marker record", marker_rate_hz);
  }
  return out;
}

}  // namespace quadwalk
