// How the detector's timing depends on the walk: speeds from a slow to a
// fast walk, and two swing profiles (the arc of the main tests and a
// minimum-jerk swing whose speed leaves and reaches zero smoothly). After
// the 10 Hz marker filter a speed threshold meets the true contact only to
// within a few frames, in a way that depends on how sharply the foot stops
// and starts; the bias is nearly the same for all four feet, so it cancels in
// the phase and in T. docs/stages/events.md tabulates what this test prints.

#include <gtest/gtest.h>

#include <cstdio>

#include "stages/events/events.hpp"
#include "synthetic_gait.hpp"

namespace quadwalk {
namespace {

using test::kFrame;

struct Walk {
  double V_mps;
  double T_s;
};

TEST(EventsProfileSweep, PhaseAndStrideHoldWhereAbsoluteTimingDrifts) {
  // V T kept near 4 L sin(23 deg) of a 0.46 m hindlimb... and slower/faster
  const Walk walks[] = {{0.5, 1.0}, {0.8, 0.85}, {1.0, 0.73}, {1.3, 0.62}, {1.6, 0.55}};
  std::printf(
      "profile   V     T    | on bias/max  | off bias/max (frames) | dT fr | dphase pp | "
      "dV %%   | duty LH\n");
  for (auto profile : {test::SwingProfile::arc, test::SwingProfile::min_jerk}) {
    for (const Walk& w : walks) {
      test::GaitSpec spec;
      spec.profile = profile;
      spec.V_mps = w.V_mps;
      spec.T_s = w.T_s;
      const auto g = test::make_gait(spec);
      const Gait gait = run_events(g.input, EventsParams{});
      const auto e = test::compare_events(gait, g, 10.0);
      const double dT = (gait.T_s - w.T_s) / kFrame;
      const double dphase = gait.phase_pct - spec.phase_pct;
      std::printf(
          "%-8s %4.1f  %4.2f  | %+5.2f / %4.2f | %+5.2f / %4.2f         | %+5.2f | %+6.3f    | "
          "%+6.3f | %.3f\n",
          profile == test::SwingProfile::arc ? "arc" : "min-jerk", w.V_mps, w.T_s, e.mean_on_frames,
          e.max_on_frames, e.mean_off_frames, e.max_off_frames, dT, dphase,
          100.0 * (gait.V_mps / w.V_mps - 1.0), gait.foot(Foot::LH).duty_factor);
      const std::string label =
          (profile == test::SwingProfile::arc ? "arc V=" : "min-jerk V=") + std::to_string(w.V_mps);
      EXPECT_EQ(e.missed, 0) << label;
      // docs/stages/events.md quotes up to 8 frames (slow minimum-jerk walk)
      EXPECT_LE(e.max_on_frames, 9.0) << label;
      EXPECT_LE(e.max_off_frames, 9.0) << label;
      EXPECT_LE(std::abs(dT), 1.0) << label;
      EXPECT_LE(std::abs(dphase), 0.5) << label;
      EXPECT_NEAR(gait.V_mps / w.V_mps, 1.0, 0.005) << label;
    }
  }
}

}  // namespace
}  // namespace quadwalk
