// FilterParams::validate messages and the reading's config strings.

#include "stages/filter/params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {

using quadwalk::FilterParams;
using quadwalk::FilterReading;

// The one problem reported, or a failure if there is not exactly one.
std::string only(const std::vector<std::string>& problems) {
  EXPECT_EQ(problems.size(), 1u);
  return problems.empty() ? std::string() : problems.front();
}

TEST(FilterParamsValidate, DefaultsAreValidAndThePapers) {
  const FilterParams p;
  EXPECT_TRUE(p.validate().empty());
  EXPECT_TRUE(p.validate(1000.0, 240.0).empty());
  EXPECT_EQ(p.reading, FilterReading::second_order_twice);
  EXPECT_EQ(p.force_cutoff_hz, 25.0);
  EXPECT_EQ(p.marker_cutoff_hz, 10.0);
  EXPECT_TRUE(p.filter_markers);
  EXPECT_EQ(p.pad_factor, 3);
}

TEST(FilterParamsValidate, CutoffMustBePositive) {
  FilterParams p;
  p.force_cutoff_hz = -5.0;
  EXPECT_EQ(only(p.validate()), "filter.cutoff_hz must be a positive number of Hz, got -5.");
  p.force_cutoff_hz = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(only(p.validate()), "filter.cutoff_hz must be a positive number of Hz, got nan.");
  p = FilterParams{};
  p.marker_cutoff_hz = 0.0;
  EXPECT_EQ(only(p.validate()), "filter.marker_cutoff_hz must be a positive number of Hz, got 0.");
  // Not checked when markers are not filtered.
  p.filter_markers = false;
  EXPECT_TRUE(p.validate().empty());
}

TEST(FilterParamsValidate, CutoffMustBeBelowNyquist) {
  FilterParams p;
  p.force_cutoff_hz = 500.0;
  EXPECT_TRUE(p.validate().empty());  // rate-independent checks pass
  EXPECT_EQ(only(p.validate(1000.0, 240.0)),
            "filter.cutoff_hz (500 Hz) must be below the Nyquist frequency of the force record "
            "(500 Hz at 1000 Hz sampling).");
  p = FilterParams{};
  p.marker_cutoff_hz = 130.0;
  EXPECT_EQ(only(p.validate(1000.0, 240.0)),
            "filter.marker_cutoff_hz (130 Hz) must be below the Nyquist frequency of the marker "
            "record (120 Hz at 240 Hz sampling).");
  p.filter_markers = false;
  EXPECT_TRUE(p.validate(1000.0, 240.0).empty());
}

TEST(FilterParamsValidate, RatesMustBePositive) {
  const FilterParams p;
  EXPECT_EQ(only(p.validate(0.0, 240.0)),
            "The force record sampling rate must be a positive number of Hz, got 0.");
  EXPECT_EQ(only(p.validate(1000.0, -1.0)),
            "The marker record sampling rate must be a positive number of Hz, got -1.");
}

TEST(FilterParamsValidate, PaddingAndGaps) {
  FilterParams p;
  p.pad_factor = 2;
  EXPECT_EQ(only(p.validate()),
            "filter.pad_factor must be at least 3 (scipy's default, 3 x the filter length of "
            "padding at each end), got 2.");
  p = FilterParams{};
  p.max_force_gap_s = -0.001;
  EXPECT_EQ(only(p.validate()),
            "filter.max_force_gap_s must be zero or a positive number of seconds, got -0.001.");
  p = FilterParams{};
  p.max_marker_gap_s = std::numeric_limits<double>::infinity();
  EXPECT_EQ(only(p.validate()),
            "filter.max_marker_gap_s must be zero or a positive number of seconds, got inf.");
}

TEST(FilterParamsValidate, ReportsEveryProblem) {
  FilterParams p;
  p.force_cutoff_hz = 0.0;
  p.marker_cutoff_hz = 0.0;
  p.pad_factor = 0;
  EXPECT_EQ(p.validate(1000.0, 240.0).size(), 3u);
}

TEST(FilterParamsValidate, ReadingStrings) {
  EXPECT_EQ(quadwalk::to_string(FilterReading::second_order_twice), "second_order_twice");
  EXPECT_EQ(quadwalk::to_string(FilterReading::fourth_order_design), "fourth_order_design");
  for (FilterReading r : {FilterReading::second_order_twice, FilterReading::fourth_order_design}) {
    EXPECT_EQ(quadwalk::parse_filter_reading(quadwalk::to_string(r)), r);
  }
  EXPECT_FALSE(quadwalk::parse_filter_reading("fourth_order").has_value());
  EXPECT_FALSE(quadwalk::parse_filter_reading("Second_Order_Twice").has_value());
  EXPECT_FALSE(quadwalk::parse_filter_reading("").has_value());
}

}  // namespace
