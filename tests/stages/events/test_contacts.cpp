// detect_contacts on single-foot trajectories built in closed form: timing of
// an abrupt stop, record edges, the height criterion, debouncing and gaps.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "stages/events/contacts.hpp"
#include "synthetic_gait.hpp"

namespace quadwalk {
namespace {

constexpr double kRate = 240.0;
using test::kFrame;  // 1 / kRate
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kGround = 0.015;

Eigen::MatrixXd sample(double duration_s, const std::function<Eigen::Vector3d(double)>& p) {
  const auto n = static_cast<Eigen::Index>(std::llround(duration_s * kRate)) + 1;
  Eigen::MatrixXd m(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) m.row(i) = p(static_cast<double>(i) / kRate).transpose();
  return m;
}

// Swing at 1 m/s, 4 cm up, until it stops dead at t_on (sub-frame); stands
// until t_off, then leaves at 1 m/s again.
constexpr double t_on = 0.3021;
constexpr double t_off = 0.6513;
Eigen::Vector3d stop_and_go(double t) {
  if (t < t_on) return {t - t_on, 0.1, kGround + 0.04 * std::min(1.0, (t_on - t) / 0.02)};
  if (t < t_off) return {0.0, 0.1, kGround};
  return {t - t_off, 0.1, kGround + 0.04 * std::min(1.0, (t - t_off) / 0.02)};
}

TEST(DetectContacts, AbruptStopAndStartTimedWithinAFrame) {
  const auto m = sample(1.0, stop_and_go);
  const auto fc = detect_contacts(m, kRate, 0.0, EventsParams{});
  ASSERT_EQ(fc.contacts.size(), 1u);
  EXPECT_NEAR(fc.contacts[0].on_s, t_on, kFrame);
  EXPECT_NEAR(fc.contacts[0].off_s, t_off, kFrame);
  EXPECT_NEAR(fc.stance_height_m, kGround, 1e-12);
  EXPECT_EQ(fc.valid_samples, m.rows());
}

TEST(DetectContacts, MarkerClockOffsetShiftsEvents) {
  const auto m = sample(1.0, stop_and_go);
  const auto a = detect_contacts(m, kRate, 0.0, EventsParams{});
  const auto b = detect_contacts(m, kRate, 12.5, EventsParams{});
  ASSERT_EQ(b.contacts.size(), 1u);
  EXPECT_NEAR(b.contacts[0].on_s - a.contacts[0].on_s, 12.5, 1e-9);
  EXPECT_NEAR(b.contacts[0].off_s - a.contacts[0].off_s, 12.5, 1e-9);
}

TEST(DetectContacts, StillFootWithNoiseIsOneOpenContact) {
  auto m = sample(1.0, [](double) { return Eigen::Vector3d(0.2, 0.1, kGround); });
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.001);
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (int c = 0; c < 3; ++c) m(i, c) += noise(rng);
  }
  test::filtfilt_butter2(m, 10.0, kRate);
  const auto fc = detect_contacts(m, kRate, 0.0, EventsParams{});
  ASSERT_EQ(fc.contacts.size(), 1u);  // the record starts and ends in stance
  EXPECT_TRUE(std::isnan(fc.contacts[0].on_s));
  EXPECT_TRUE(std::isnan(fc.contacts[0].off_s));
}

TEST(DetectContacts, MovingFootNeverContacts) {
  const auto m = sample(1.0, [](double t) { return Eigen::Vector3d(t, 0.1, kGround); });
  EXPECT_TRUE(detect_contacts(m, kRate, 0.0, EventsParams{}).contacts.empty());
}

TEST(DetectContacts, FootHoveringAboveStanceHeightIsNotAContact) {
  // On the ground 0-0.3 s and 0.7-1.0 s; stops in the air 5 cm up from
  // 0.4 to 0.6 s (a slow-down at the top of a swing).
  auto p = [](double t) -> Eigen::Vector3d {
    if (t < 0.3) return {0.0, 0.1, kGround};
    if (t < 0.4) return {(t - 0.3) * 2.0, 0.1, kGround + 0.05 * (t - 0.3) / 0.1};
    if (t < 0.6) return {0.2, 0.1, kGround + 0.05};
    if (t < 0.7) return {0.2 + (t - 0.6) * 2.0, 0.1, kGround + 0.05 * (0.7 - t) / 0.1};
    return {0.4, 0.1, kGround};
  };
  const auto m = sample(1.0, p);
  const auto fc = detect_contacts(m, kRate, 0.0, EventsParams{});
  ASSERT_EQ(fc.contacts.size(), 2u);
  EXPECT_TRUE(std::isnan(fc.contacts[0].on_s));
  EXPECT_NEAR(fc.contacts[0].off_s, 0.3, kFrame);
  EXPECT_NEAR(fc.contacts[1].on_s, 0.7, kFrame);
  EXPECT_TRUE(std::isnan(fc.contacts[1].off_s));
}

TEST(DetectContacts, MarkerJumpInStanceDoesNotSplitIt) {
  auto m = sample(1.0, stop_and_go);
  // a 2-frame 5 mm marker jump mid-stance: ~0.6 m/s for ~3 frames
  const auto i = static_cast<Eigen::Index>(0.45 * kRate);
  m(i, 0) += 0.005;
  m(i + 1, 0) += 0.005;
  const auto fc = detect_contacts(m, kRate, 0.0, EventsParams{});
  ASSERT_EQ(fc.contacts.size(), 1u);
  EXPECT_NEAR(fc.contacts[0].on_s, t_on, kFrame);
  EXPECT_NEAR(fc.contacts[0].off_s, t_off, kFrame);
}

TEST(DetectContacts, BriefLowPauseInSwingIsNotAContact) {
  // The foot skims the floor and halts for 4 frames mid-swing (shorter than
  // min_stance_s = 0.05 s) between two real stances.
  auto p = [](double t) -> Eigen::Vector3d {
    if (t < 0.2) return {0.0, 0.1, kGround};
    if (t < 0.4) return {t - 0.2, 0.1, kGround + 0.005};
    if (t < 0.4 + 4 * kFrame) return {0.2, 0.1, kGround + 0.005};
    if (t < 0.6 + 4 * kFrame) return {0.2 + (t - 0.4 - 4 * kFrame), 0.1, kGround + 0.005};
    return {0.4, 0.1, kGround};
  };
  const auto fc = detect_contacts(sample(1.0, p), kRate, 0.0, EventsParams{});
  ASSERT_EQ(fc.contacts.size(), 2u);
  EXPECT_NEAR(fc.contacts[0].off_s, 0.2, kFrame);
  EXPECT_NEAR(fc.contacts[1].on_s, 0.6 + 4 * kFrame, kFrame);
}

TEST(DetectContacts, FlickerAtRecordStartIsAbsorbed) {
  // The record opens 2 frames before the foot stops: too short a swing to
  // be trusted, so the stance is reported as already under way.
  auto p = [](double t) -> Eigen::Vector3d {
    if (t < 2 * kFrame) return {t - 2 * kFrame, 0.1, kGround};
    return {0.0, 0.1, kGround};
  };
  const auto fc = detect_contacts(sample(0.5, p), kRate, 0.0, EventsParams{});
  ASSERT_EQ(fc.contacts.size(), 1u);
  EXPECT_TRUE(std::isnan(fc.contacts[0].on_s));
}

void blank_rows(Eigen::MatrixXd& m, double t_s, int frames) {
  const auto i0 = static_cast<Eigen::Index>(std::llround(t_s * kRate));
  for (Eigen::Index i = i0; i < i0 + frames; ++i) m.row(i).setConstant(kNaN);
}

TEST(DetectContacts, ShortGapInStanceOrSwingChangesNothing) {
  const auto clean = detect_contacts(sample(1.0, stop_and_go), kRate, 0.0, EventsParams{});
  for (double gap_at : {0.45, 0.15, 0.8}) {  // mid-stance, swing before, swing after
    auto m = sample(1.0, stop_and_go);
    blank_rows(m, gap_at, 5);
    const auto fc = detect_contacts(m, kRate, 0.0, EventsParams{});
    ASSERT_EQ(fc.contacts.size(), 1u) << "gap at " << gap_at;
    EXPECT_NEAR(fc.contacts[0].on_s, clean.contacts[0].on_s, 1e-9) << "gap at " << gap_at;
    EXPECT_NEAR(fc.contacts[0].off_s, clean.contacts[0].off_s, 1e-9) << "gap at " << gap_at;
    EXPECT_EQ(fc.valid_samples, m.rows() - 5);
  }
}

TEST(DetectContacts, ShortGapOverAFootOnIsInterpolatedAcrossIt) {
  auto m = sample(1.0, stop_and_go);
  const double gap_start = t_on - 2.5 * kFrame;
  blank_rows(m, gap_start, 5);
  const auto fc = detect_contacts(m, kRate, 0.0, EventsParams{});
  ASSERT_EQ(fc.contacts.size(), 1u);
  // the true on lies inside the gap; the estimate must too (to a frame)
  EXPECT_NEAR(fc.contacts[0].on_s, t_on, 4 * kFrame);
  EXPECT_NEAR(fc.contacts[0].off_s, t_off, kFrame);
}

TEST(DetectContacts, LongGapEndsTheRecordThere) {
  auto m = sample(1.0, stop_and_go);
  blank_rows(m, 0.4, 36);  // 0.15 s > max_gap_s = 0.1 s, inside the stance
  const auto fc = detect_contacts(m, kRate, 0.0, EventsParams{});
  ASSERT_EQ(fc.contacts.size(), 2u);
  EXPECT_NEAR(fc.contacts[0].on_s, t_on, kFrame);
  EXPECT_TRUE(std::isnan(fc.contacts[0].off_s));  // unknown: the marker was lost
  EXPECT_TRUE(std::isnan(fc.contacts[1].on_s));
  EXPECT_NEAR(fc.contacts[1].off_s, t_off, kFrame);

  EventsParams lenient;
  lenient.max_gap_s = 0.25;  // now bridged: one stance again
  const auto bridged = detect_contacts(m, kRate, 0.0, lenient);
  ASSERT_EQ(bridged.contacts.size(), 1u);
  EXPECT_NEAR(bridged.contacts[0].on_s, t_on, kFrame);
  EXPECT_NEAR(bridged.contacts[0].off_s, t_off, kFrame);
}

TEST(DetectContacts, AllMissingMarker) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Constant(100, 3, kNaN);
  const auto fc = detect_contacts(m, kRate, 0.0, EventsParams{});
  EXPECT_EQ(fc.valid_samples, 0);
  EXPECT_TRUE(fc.contacts.empty());
  EXPECT_TRUE(std::isnan(fc.stance_height_m));
}

}  // namespace
}  // namespace quadwalk
