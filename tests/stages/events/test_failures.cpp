// Trials run_events must refuse, each with a message that says why.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "stages/common/errors.hpp"
#include "stages/events/events.hpp"
#include "synthetic_gait.hpp"

namespace quadwalk {
namespace {

using ::testing::HasSubstr;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The message of the NumericsError run_events throws ("" if none).
std::string failure(const EventsInput& in, const EventsParams& p = {}) {
  try {
    run_events(in, p);
  } catch (const NumericsError& e) {
    EXPECT_EQ(e.stage(), "events");
    return e.what();
  }
  ADD_FAILURE() << "run_events did not throw";
  return "";
}

TEST(EventsFailures, ForceRecordShorterThanAnyStep) {
  auto g = test::make_gait(test::GaitSpec{});
  g.input.force_t0_s = 0.9;  // 0.3 s of force: no 0.365 s step fits
  g.input.force_t_end_s = 1.2;
  const std::string msg = failure(g.input);
  EXPECT_THAT(msg, HasSubstr("force record 0.90-1.20 s does not cover any full "
                             "hind-to-contralateral-hind step with 0.10 s margin"));
  EXPECT_THAT(msg, HasSubstr("steps found: LH 0.20"));
  EXPECT_THAT(msg, HasSubstr("LH 0.93"));
  EXPECT_THAT(msg, HasSubstr("-> RH 1.29"));
}

TEST(EventsFailures, AllNaNFootIsNamed) {
  auto g = test::make_gait(test::GaitSpec{});
  test::marker(g.input, Foot::LF).setConstant(kNaN);
  EXPECT_THAT(failure(g.input), HasSubstr("foot LF: marker never seen (all samples missing)"));
}

TEST(EventsFailures, FootThatNeverContactsIsNamed) {
  auto g = test::make_gait(test::GaitSpec{});
  // RF glides along with the trunk at floor level: never slow, never stance
  test::marker(g.input, Foot::RF) = g.input.trunk_m;
  test::marker(g.input, Foot::RF).col(2).setConstant(0.015);
  EXPECT_THAT(failure(g.input), HasSubstr("foot RF: no contact found in the marker record"));
}

TEST(EventsFailures, AllNaNTrunk) {
  auto g = test::make_gait(test::GaitSpec{});
  g.input.trunk_m.setConstant(kNaN);
  EXPECT_THAT(failure(g.input), HasSubstr("trunk marker: no valid sample"));
}

TEST(EventsFailures, NoHindStepInAShortRecord) {
  test::GaitSpec spec;
  spec.duration_s = 0.5;  // LH lands at 0.2 s, RH not again before 0.565 s
  spec.force_t_end_s = 0.5;
  const std::string msg = failure(test::make_gait(spec).input);
  EXPECT_THAT(msg, HasSubstr("no hind-to-contralateral-hind step in the marker record"));
  EXPECT_THAT(msg, HasSubstr("RH on at (none)"));
}

TEST(EventsFailures, NoForeContactInsideTheStep) {
  // The step is LH 0.93 -> RH 1.295 s; LF would land at 1.018 s. Keep LF
  // sliding along the floor until 1.30 s, so no fore foot lands in the step.
  auto g = test::make_gait(test::GaitSpec{});
  auto& lf = test::marker(g.input, Foot::LF);
  for (Eigen::Index i = 0; i < lf.rows(); ++i) {
    const double t = static_cast<double>(i) / 240.0;
    if (t >= 0.95 && t < 1.30) lf(i, 0) = lf(static_cast<Eigen::Index>(0.95 * 240), 0) + (t - 0.95);
  }
  const std::string msg = failure(g.input);
  EXPECT_THAT(msg, HasSubstr("no fore-foot contact between H1 (LH 0.93"));
  EventsParams nearest;
  nearest.phase_window = "nearest";  // then the RF contact before H1 is taken
  EXPECT_EQ(run_events(g.input, nearest).F1_foot, Foot::RF);
}

TEST(EventsFailures, ThetaHindUndefined) {
  auto g = test::make_gait(test::GaitSpec{});
  g.input.hindlimb_m = 0.15;  // V T / (4 L) = 0.73 / 0.6 > 1
  const std::string msg = failure(g.input);
  EXPECT_THAT(msg, HasSubstr("theta_hind (Eq. 2) undefined"));
  EXPECT_THAT(msg, HasSubstr("L_hind = 0.150 m"));
}

TEST(EventsFailures, MalformedInput) {
  const auto good = test::make_gait(test::GaitSpec{}).input;
  {
    auto in = good;
    in.RH_m.conservativeResize(in.RH_m.rows() - 1, 3);
    EXPECT_THAT(failure(in), HasSubstr("foot RH marker has"));
  }
  {
    auto in = good;
    in.LF_m.conservativeResize(Eigen::NoChange, 2);
    EXPECT_THAT(failure(in), HasSubstr("foot LF marker must have 3 columns"));
  }
  {
    auto in = good;
    in.marker_rate_hz = 0.0;
    EXPECT_THAT(failure(in), HasSubstr("marker_rate_hz must be > 0"));
  }
  {
    auto in = good;
    in.hindlimb_m = -0.4;
    EXPECT_THAT(failure(in), HasSubstr("hindlimb length must be > 0"));
  }
  {
    auto in = good;
    in.force_t_end_s = in.force_t0_s;
    EXPECT_THAT(failure(in), HasSubstr("force record span"));
  }
}

TEST(EventsFailures, InvalidParamsAreRefused) {
  const auto in = test::make_gait(test::GaitSpec{}).input;
  EventsParams p;
  p.contact_speed_mps = -0.1;
  EXPECT_THAT(failure(in, p), HasSubstr("invalid parameters: events.contact_speed_mps"));
}

}  // namespace
}  // namespace quadwalk
