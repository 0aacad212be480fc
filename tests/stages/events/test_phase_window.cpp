// Which fore-foot contact is F1 in the phase (Eq. 1): "after" (default) the
// first at or after H1, phase in [0, 50) %; "nearest" the closest to H1,
// phase in [-25, 25] %.

#include <gtest/gtest.h>

#include "stages/events/events.hpp"
#include "synthetic_gait.hpp"

namespace quadwalk {
namespace {

using test::kFrame;

Gait run_with(double phase_pct, const char* window) {
  test::GaitSpec spec;
  spec.phase_pct = phase_pct;
  EventsParams p;
  p.phase_window = window;
  return run_events(test::make_gait(spec).input, p);
}

TEST(EventsPhaseWindow, UsualPhaseIsTheSameEitherWay) {
  const Gait after = run_with(12.0, "after");
  const Gait nearest = run_with(12.0, "nearest");
  EXPECT_EQ(after.F1_foot, Foot::LF);
  EXPECT_EQ(nearest.F1_foot, Foot::LF);
  EXPECT_NEAR(after.phase_pct, 12.0, 0.5);
  EXPECT_DOUBLE_EQ(nearest.phase_pct, after.phase_pct);
}

TEST(EventsPhaseWindow, LateForeFootIsAnEarlyOneWhenNearest) {
  // LF lands 45 % of T after LH (H1 = 0.93 s), so RF landed 5 % before it.
  const Gait after = run_with(45.0, "after");
  EXPECT_EQ(after.F1_foot, Foot::LF);
  EXPECT_NEAR(after.F1_s, 0.93 + 0.45 * 0.73, kFrame);
  EXPECT_NEAR(after.phase_pct, 45.0, 0.5);

  const Gait nearest = run_with(45.0, "nearest");
  EXPECT_EQ(nearest.F1_foot, Foot::RF);
  EXPECT_NEAR(nearest.F1_s, 0.93 - 0.05 * 0.73, kFrame);
  EXPECT_NEAR(nearest.phase_pct, -5.0, 0.5);
  // same H1, T: only the choice of F1 differs
  EXPECT_DOUBLE_EQ(nearest.H1_s, after.H1_s);
  EXPECT_DOUBLE_EQ(nearest.T_s, after.T_s);
}

TEST(EventsPhaseWindow, ForeFootBeforeHindFoot) {
  // The fore foot lands 10 % of T before the hind foot.
  const Gait nearest = run_with(-10.0, "nearest");
  EXPECT_EQ(nearest.F1_foot, Foot::LF);
  EXPECT_NEAR(nearest.phase_pct, -10.0, 0.5);
  // "after" takes the contralateral fore foot half a stride later.
  const Gait after = run_with(-10.0, "after");
  EXPECT_EQ(after.F1_foot, Foot::RF);
  EXPECT_NEAR(after.phase_pct, 40.0, 0.5);
}

}  // namespace
}  // namespace quadwalk
