// Short marker gaps (5 frames NaN, left after the filter stage's gap fill)
// in a foot during stance and during swing, and in the trunk at H1.

#include <gtest/gtest.h>

#include <limits>

#include "stages/events/events.hpp"
#include "synthetic_gait.hpp"

namespace quadwalk {
namespace {

using test::kFrame;

TEST(EventsGaps, FiveFrameGapsInStanceAndSwing) {
  const test::GaitSpec spec;  // moderate walk: LH on at 0.20 + k 0.73 s, duty 0.6
  const auto clean = run_events(test::make_gait(spec).input, EventsParams{});

  auto g = test::make_gait(spec);
  // LF stands 1.0176-1.4556 s (the F1 contact): gap mid-stance.
  test::blank(g, Foot::LF, 1.20, 5);
  // LH swings 1.368-1.66 s: gap mid-swing.
  test::blank(g, Foot::LH, 1.50, 5);
  // RH stands 1.295-1.733 s (the H2 contact): gap mid-stance.
  test::blank(g, Foot::RH, 1.50, 5);
  // RF swings 1.0906-1.3826 s: gap mid-swing.
  test::blank(g, Foot::RF, 1.25, 5);
  const Gait gait = run_events(g.input, EventsParams{});

  const auto e = test::compare_events(gait, g);
  EXPECT_EQ(e.missed, 0);
  EXPECT_LE(e.max_on_frames, 1.0);
  EXPECT_LE(e.max_off_frames, 1.0);
  for (Foot f : kAllFeet) {
    // no stance split at a gap, no contact invented
    EXPECT_EQ(gait.foot(f).contacts.size(), clean.foot(f).contacts.size()) << foot_name(f);
  }
  EXPECT_NEAR(gait.H1_s, clean.H1_s, 1e-9);
  EXPECT_NEAR(gait.H2_s, clean.H2_s, 1e-9);
  EXPECT_NEAR(gait.F1_s, clean.F1_s, 1e-9);
  EXPECT_NEAR(gait.phase_pct, 12.0, 0.5);
  EXPECT_NEAR(gait.T_s, spec.T_s, kFrame);
}

TEST(EventsGaps, GapOverAFootOnStillFindsIt) {
  const test::GaitSpec spec;
  auto g = test::make_gait(spec);
  test::blank(g, Foot::LF, 1.0176 - 2 * kFrame, 5);  // the F1 landing inside the gap
  const Gait gait = run_events(g.input, EventsParams{});
  EXPECT_EQ(gait.F1_foot, Foot::LF);
  EXPECT_NEAR(gait.F1_s, 1.0176, 3 * kFrame);
  EXPECT_NEAR(gait.phase_pct, 12.0, 0.75);
}

TEST(EventsGaps, TrunkGapAtH1IsInterpolated) {
  const test::GaitSpec spec;
  auto g = test::make_gait(spec);
  const auto clean = run_events(g.input, EventsParams{});
  const auto i0 = static_cast<Eigen::Index>(clean.H1_s * 240.0) - 2;
  for (Eigen::Index i = i0; i < i0 + 5; ++i) {
    g.input.trunk_m.row(i).setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  const Gait gait = run_events(g.input, EventsParams{});
  EXPECT_NEAR(gait.V_mps / spec.V_mps, 1.0, 0.005);
}

}  // namespace
}  // namespace quadwalk
