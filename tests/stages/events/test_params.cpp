// EventsParams::validate(): one sentence per problem, naming the key.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "stages/events/params.hpp"

namespace quadwalk {
namespace {

using ::testing::HasSubstr;

TEST(EventsParams, DefaultsAreValid) {
  const EventsParams p;
  EXPECT_TRUE(p.validate().empty());
  EXPECT_DOUBLE_EQ(p.contact_speed_mps, 0.2);
  EXPECT_DOUBLE_EQ(p.contact_height_m, 0.02);
  EXPECT_DOUBLE_EQ(p.force_margin_s, 0.1);
  EXPECT_EQ(p.phase_window, "after");
}

TEST(EventsParams, EachBadValueIsReportedWithItsKey) {
  struct Case {
    void (*spoil)(EventsParams&);
    const char* expected;
  };
  const Case cases[] = {
      {[](EventsParams& p) { p.contact_speed_mps = 0.0; },
       "events.contact_speed_mps must be a positive number of m/s, got 0"},
      {[](EventsParams& p) { p.contact_height_m = -0.02; },
       "events.contact_height_m must be a positive number of metres, got -0.02"},
      {[](EventsParams& p) { p.stance_height_percentile = 80.0; },
       "events.stance_height_percentile must be a percentile in [0, 50]"},
      {[](EventsParams& p) { p.min_stance_s = 0.0; }, "events.min_stance_s must be a positive"},
      {[](EventsParams& p) { p.min_swing_s = -1.0; }, "events.min_swing_s must be a positive"},
      {[](EventsParams& p) { p.max_gap_s = -0.1; }, "events.max_gap_s must be >= 0 seconds"},
      {[](EventsParams& p) { p.force_margin_s = -0.1; },
       "events.force_margin_s must be >= 0 seconds, got -0.1"},
      {[](EventsParams& p) { p.min_travel_m = 0.0; }, "events.min_travel_m must be a positive"},
      {[](EventsParams& p) { p.phase_window = "before"; },
       "events.phase_window must be \"after\" or \"nearest\", got \"before\""},
  };
  for (const auto& c : cases) {
    EventsParams p;
    c.spoil(p);
    const auto problems = p.validate();
    ASSERT_EQ(problems.size(), 1u) << c.expected;
    EXPECT_THAT(problems[0], HasSubstr(c.expected));
  }
}

TEST(EventsParams, NaNIsRejectedAndProblemsAccumulate) {
  EventsParams p;
  p.contact_speed_mps = std::numeric_limits<double>::quiet_NaN();
  p.phase_window = "";
  EXPECT_EQ(p.validate().size(), 2u);
  p.phase_window = "nearest";
  EXPECT_EQ(p.validate().size(), 1u);
}

}  // namespace
}  // namespace quadwalk
