// Choice of the analysed step H1..H2 among the hind contacts of the record:
// inside the force record with force_margin_s on both sides, nearest its
// centre.

#include <gtest/gtest.h>

#include <string>

#include "stages/common/errors.hpp"
#include "stages/events/events.hpp"
#include "synthetic_gait.hpp"

namespace quadwalk {
namespace {

using test::kFrame;

// Hind contacts of the generated walk: LH 0.20, 0.93, 1.66, 2.39 s and
// RH 0.565, 1.295, 2.025 s.
EventsInput walk_with_force(double t0, double t_end) {
  test::GaitSpec spec;
  spec.force_t0_s = t0;
  spec.force_t_end_s = t_end;
  return test::make_gait(spec).input;
}

TEST(EventsSelection, StepNearestTheForceRecordCentre) {
  // Steps inside 1.3-2.5 s with 0.1 s margin: LH 1.66 -> RH 2.025 (centre
  // 1.84) and RH 2.025 -> LH 2.39 (2.21); the centre is 1.9 s.
  const Gait g = run_events(walk_with_force(1.3, 2.5), EventsParams{});
  EXPECT_EQ(g.H1_foot, Foot::LH);
  EXPECT_NEAR(g.H1_s, 1.66, kFrame);
  EXPECT_EQ(g.H2_foot, Foot::RH);
  EXPECT_NEAR(g.H2_s, 2.025, kFrame);

  // Centre 0.6 s: RH 0.565 -> LH 0.93 (centre 0.75) beats LH 0.20 -> RH
  // 0.565 (0.38).
  const Gait early = run_events(walk_with_force(0.0, 1.2), EventsParams{});
  EXPECT_EQ(early.H1_foot, Foot::RH);
  EXPECT_NEAR(early.H1_s, 0.565, kFrame);
  EXPECT_EQ(early.H2_foot, Foot::LH);
  EXPECT_NEAR(early.H2_s, 0.93, kFrame);
}

TEST(EventsSelection, MarginIsConfigurable) {
  // Force 1.15-2.2 s: with 0.1 s margin RH 1.295 -> LH 1.66 and LH 1.66 ->
  // RH 2.025 fit; the second is nearer the centre 1.675.
  const auto in = walk_with_force(1.15, 2.2);
  const Gait g = run_events(in, EventsParams{});
  EXPECT_NEAR(g.H1_s, 1.66, kFrame);

  // With 0.2 s neither fits.
  EventsParams wide;
  wide.force_margin_s = 0.2;
  try {
    run_events(in, wide);
    FAIL() << "expected NumericsError";
  } catch (const NumericsError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("force record 1.15-2.20 s does not cover any full "
                       "hind-to-contralateral-hind step with 0.20 s margin"),
              std::string::npos)
        << msg;
  }

  // With no margin the step may touch the record's ends.
  EventsParams none;
  none.force_margin_s = 0.0;
  const Gait tight = run_events(walk_with_force(1.29, 1.67), none);
  EXPECT_EQ(tight.H1_foot, Foot::RH);
  EXPECT_NEAR(tight.H1_s, 1.295, kFrame);
}

TEST(EventsSelection, ForceClockOffsetFromMarkers) {
  // The marker record starts at t = 5 s on the shared clock: every event
  // moves with it.
  test::GaitSpec spec;
  spec.t0_s = 5.0;
  spec.first_LH_on_s = 5.2;
  spec.force_t0_s = 5.0;
  spec.force_t_end_s = 7.5;
  const Gait g = run_events(test::make_gait(spec).input, EventsParams{});
  EXPECT_NEAR(g.H1_s, 5.93, kFrame);
  EXPECT_NEAR(g.T_s, 0.73, kFrame);
  EXPECT_NEAR(g.phase_pct, 12.0, 0.5);
}

}  // namespace
}  // namespace quadwalk
