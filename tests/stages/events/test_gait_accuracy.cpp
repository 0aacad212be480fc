// run_events on a generated walk with known contact times: the accuracies
// issue 2 asks for (events within a frame, phase within 0.5 percentage point,
// T within a frame, V within 0.5 %) and Eq. 2 / Froude against hand values.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "stages/events/events.hpp"
#include "synthetic_gait.hpp"

namespace quadwalk {
namespace {

using test::GaitSpec;
using test::make_gait;

using test::kFrame;

// A moderate walk of the paper's Dog 3 (L_hind 0.46 m): V = 1.0 m/s,
// T = 0.73 s (so theta_hind = 23.4 deg, its Table 1 mean), phase 12 %,
// duty factor 0.6; 1 mm marker noise, then the 10 Hz zero-lag low-pass.
GaitSpec moderate_walk() {
  return GaitSpec{};
}

TEST(EventsAccuracy, EveryContactWithinOneFrame) {
  const auto g = make_gait(moderate_walk());
  const Gait gait = run_events(g.input, EventsParams{});
  const auto e = test::compare_events(gait, g);
  std::printf("foot-on  error: max %.2f frames, mean %+.2f (%d events)\n", e.max_on_frames,
              e.mean_on_frames, e.detected_on);
  std::printf("foot-off error: max %.2f frames, mean %+.2f (%d events)\n", e.max_off_frames,
              e.mean_off_frames, e.detected_off);
  RecordProperty("max_on_error_frames", std::to_string(e.max_on_frames));
  RecordProperty("max_off_error_frames", std::to_string(e.max_off_frames));
  EXPECT_EQ(e.missed, 0);
  EXPECT_GE(e.detected_on, 12);  // 13 true foot-ons inside the 2.5 s record
  EXPECT_LE(e.max_on_frames, 1.0);
  EXPECT_LE(e.max_off_frames, 1.0);
}

TEST(EventsAccuracy, StepPhaseStrideAndSpeed) {
  const GaitSpec spec = moderate_walk();
  const auto g = make_gait(spec);
  const Gait gait = run_events(g.input, EventsParams{});

  EXPECT_EQ(gait.direction, +1);
  // LH lands at 0.20 + k 0.73 s, RH half a stride later; the step whose
  // centre is nearest the force record's centre (1.25 s) is LH 0.93 -> RH 1.295.
  EXPECT_EQ(gait.H1_foot, Foot::LH);
  EXPECT_EQ(gait.H2_foot, Foot::RH);
  EXPECT_NEAR(gait.H1_s, 0.93, kFrame);
  EXPECT_NEAR(gait.H2_s, 1.295, kFrame);
  EXPECT_NEAR(gait.step_s, gait.H2_s - gait.H1_s, 1e-12);
  EXPECT_NEAR(gait.T_s, 2.0 * gait.step_s, 1e-12);
  EXPECT_NEAR(gait.T_s, spec.T_s, kFrame);

  // F1: the left fore foot, 12 % of the stride after H1 (Eq. 1).
  EXPECT_EQ(gait.F1_foot, Foot::LF);
  EXPECT_NEAR(gait.F1_s, 0.93 + 0.12 * 0.73, kFrame);
  EXPECT_NEAR(gait.phase_pct, 12.0, 0.5);
  EXPECT_NEAR(gait.phase_pct, 100.0 * (gait.F1_s - gait.H1_s) / gait.T_s, 1e-9);

  EXPECT_NEAR(gait.V_mps / spec.V_mps, 1.0, 0.005);

  std::printf("T error %+.3f frames, phase error %+.3f pp, V error %+.3f %%\n",
              (gait.T_s - spec.T_s) / kFrame, gait.phase_pct - 12.0,
              100.0 * (gait.V_mps / spec.V_mps - 1.0));
  RecordProperty("T_error_frames", std::to_string((gait.T_s - spec.T_s) / kFrame));
  RecordProperty("phase_error_pp", std::to_string(gait.phase_pct - 12.0));
  RecordProperty("V_error_pct", std::to_string(100.0 * (gait.V_mps / spec.V_mps - 1.0)));
}

TEST(EventsAccuracy, ThetaHindAndFroudeAgainstHandValues) {
  const auto g = make_gait(moderate_walk());
  const Gait gait = run_events(g.input, EventsParams{});
  // Eq. 2 with the true V = 1.0 m/s, T = 0.73 s, L_hind = 0.46 m:
  // asin(0.73 / 1.84) = 0.407962 rad = 23.37 deg. The tolerance carries the
  // allowed V (0.5 %) and T (one frame) errors: 0.0022 + 0.0025 rad.
  EXPECT_NEAR(gait.theta_hind_rad, 0.407961696266906, 0.005);
  // Froude 1.0^2 / (9.81 x 0.46) = 0.221602; 1 % for the 0.5 % in V.
  EXPECT_NEAR(gait.froude, 0.22160173735762084, 0.0022);
  // And exactly the equations applied to the measured V and T.
  EXPECT_NEAR(gait.theta_hind_rad, std::asin(gait.V_mps * gait.T_s / (4.0 * 0.46)), 1e-12);
  EXPECT_NEAR(gait.froude, gait.V_mps * gait.V_mps / (9.81 * 0.46), 1e-12);
}

TEST(EventsAccuracy, DutyFactorsAndStrideWindow) {
  const GaitSpec spec = moderate_walk();
  const auto g = make_gait(spec);
  const Gait gait = run_events(g.input, EventsParams{});
  for (Foot f : kAllFeet) {
    // One frame of error at each end of the stance: 2 / (240 x 0.73) = 0.011.
    EXPECT_NEAR(gait.foot(f).duty_factor, spec.duty, 0.012) << foot_name(f);
    EXPECT_NEAR(gait.foot(f).stance_height_m, 0.015, 0.002) << foot_name(f);
  }
  EXPECT_DOUBLE_EQ(gait.window_start_s, gait.H1_s);
  EXPECT_DOUBLE_EQ(gait.window_end_s, gait.H1_s + gait.T_s);
  // Contacts overlapping [H1, H1 + T] with H1 = LH on, phase 12 %, duty 0.6:
  // RH the one ending at H1 + 0.1 T and the one from H1 + 0.5 T; LF only the
  // one from H1 + 0.12 T; RF the one ending at H1 + 0.22 T and the one from
  // H1 + 0.62 T; LH the H1 contact (its next one lands at the window's end,
  // in or out by a fraction of a frame).
  const std::array<std::size_t, 4> expected = {1, 2, 1, 2};
  for (Foot f : kAllFeet) {
    const auto& w = gait.window_contacts[foot_index(f)];
    if (f == Foot::LH) {
      EXPECT_GE(w.size(), 1u);
      EXPECT_LE(w.size(), 2u);
    } else {
      EXPECT_EQ(w.size(), expected[foot_index(f)]) << foot_name(f);
    }
    for (const auto& c : w) {
      EXPECT_LT(c.on_s, gait.window_end_s);
      EXPECT_GT(c.off_s, gait.window_start_s);
    }
  }
  const auto& rf = gait.window_contacts[foot_index(Foot::RF)];
  ASSERT_EQ(rf.size(), 2u);
  EXPECT_NEAR(rf[0].off_s, 0.93 + 0.22 * 0.73, kFrame);  // true H1 = 0.93 s
  EXPECT_NEAR(rf[1].on_s, 0.93 + 0.62 * 0.73, kFrame);
  // The H1 contact opens the window.
  EXPECT_DOUBLE_EQ(gait.window_contacts[foot_index(Foot::LH)].front().on_s, gait.H1_s);
}

TEST(EventsAccuracy, RecordEdgesInStanceGiveOpenContacts) {
  const auto g = make_gait(moderate_walk());
  const Gait gait = run_events(g.input, EventsParams{});
  // RH is in stance at t = 0 (it landed at 0.2 - 0.365 s) and LH at the end
  // of the record (it landed at 2.39 s): no on, resp. no off, for those.
  const auto& rh = gait.foot(Foot::RH).contacts;
  ASSERT_FALSE(rh.empty());
  EXPECT_TRUE(std::isnan(rh.front().on_s));
  EXPECT_NEAR(rh.front().off_s, -0.165 + 0.6 * 0.73, kFrame);
  const auto& lh = gait.foot(Foot::LH).contacts;
  ASSERT_FALSE(lh.empty());
  EXPECT_NEAR(lh.back().on_s, 2.39, kFrame);
  EXPECT_TRUE(std::isnan(lh.back().off_s));
}

}  // namespace
}  // namespace quadwalk
