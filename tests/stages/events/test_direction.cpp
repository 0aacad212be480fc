// Direction of travel from the trunk marker; everything else is the same
// walk whichever way the dog goes and wherever the lab origin is.

#include <gtest/gtest.h>

#include <string>

#include "stages/common/errors.hpp"
#include "stages/events/events.hpp"
#include "synthetic_gait.hpp"

namespace quadwalk {
namespace {

using test::kFrame;

TEST(EventsDirection, WalkingTowardsMinusX) {
  test::GaitSpec spec;
  spec.direction = -1;
  auto g = test::make_gait(spec);
  // start 3 m out on +x so positions stay positive as the dog comes back
  g.input.trunk_m.col(0).array() += 3.0;
  for (Foot f : kAllFeet) test::marker(g.input, f).col(0).array() += 3.0;
  const Gait gait = run_events(g.input, EventsParams{});

  EXPECT_EQ(gait.direction, -1);
  EXPECT_GT(gait.V_mps, 0.0);
  EXPECT_NEAR(gait.V_mps / spec.V_mps, 1.0, 0.005);
  EXPECT_NEAR(gait.T_s, spec.T_s, kFrame);
  EXPECT_EQ(gait.H1_foot, Foot::LH);
  EXPECT_NEAR(gait.H1_s, 0.93, kFrame);
  EXPECT_EQ(gait.F1_foot, Foot::LF);
  EXPECT_NEAR(gait.phase_pct, 12.0, 0.5);
  EXPECT_NEAR(gait.theta_hind_rad, 0.407961696266906, 0.005);
  const auto e = test::compare_events(gait, g);
  EXPECT_EQ(e.missed, 0);
  EXPECT_LE(e.max_on_frames, 1.0);
  EXPECT_LE(e.max_off_frames, 1.0);

  // Same walk towards +x gives the same gait numbers (each within its own
  // error of the truth).
  const Gait forward = run_events(test::make_gait(test::GaitSpec{}).input, EventsParams{});
  EXPECT_EQ(forward.direction, +1);
  EXPECT_NEAR(gait.phase_pct, forward.phase_pct, 0.3);
  EXPECT_NEAR(gait.T_s, forward.T_s, 2 * kFrame);
  EXPECT_NEAR(gait.V_mps, forward.V_mps, 0.003);
}

TEST(EventsDirection, StationaryTrunkIsAnError) {
  auto g = test::make_gait(test::GaitSpec{});
  g.input.trunk_m.col(0).setConstant(0.4);
  try {
    run_events(g.input, EventsParams{});
    FAIL() << "expected NumericsError";
  } catch (const NumericsError& e) {
    EXPECT_EQ(e.stage(), "events");
    EXPECT_NE(std::string(e.what()).find("direction of travel undetermined"), std::string::npos)
        << e.what();
  }
}

TEST(EventsDirection, TrunkBackwardsOverTheStepIsAnError) {
  // Net travel +x over the record, but the trunk goes back over the step.
  auto g = test::make_gait(test::GaitSpec{});
  const auto clean = run_events(g.input, EventsParams{});
  for (Eigen::Index i = 0; i < g.input.trunk_m.rows(); ++i) {
    const double t = static_cast<double>(i) / 240.0;
    if (t > clean.H1_s - 0.05 && t < clean.H2_s + 0.05) {
      g.input.trunk_m(i, 0) = 2.0 - t;  // a jump, then backwards
    } else {
      g.input.trunk_m(i, 0) = t < clean.H1_s ? t : t + 1.0;
    }
  }
  try {
    run_events(g.input, EventsParams{});
    FAIL() << "expected NumericsError";
  } catch (const NumericsError& e) {
    EXPECT_NE(std::string(e.what()).find("against the direction of travel"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace quadwalk
