// The filter stage core: run_filter on the scipy fixtures, the design record, gap filling and
// segment-wise filtering.

#include "stages/filter/filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "stages/common/errors.hpp"
#include "stages/filter/zero_lag.hpp"
#include "tests/stages/filter/fixture_csv.hpp"

namespace {

using quadwalk::FilterDesign;
using quadwalk::FilterInput;
using quadwalk::FilterOutput;
using quadwalk::FilterParams;
using quadwalk::FilterReading;
using quadwalk::GapFill;
using quadwalk::ZeroLagFilter;
using quadwalk::test::Csv;
using quadwalk::test::filter_fixture_path;
using quadwalk::test::read_csv;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::MatrixXd fixture_columns(const std::vector<std::string>& cases, const std::string& column) {
  std::vector<Eigen::VectorXd> cols;
  for (const std::string& c : cases)
    cols.push_back(read_csv(filter_fixture_path(c + ".csv")).column(column));
  Eigen::MatrixXd m(cols.front().size(), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t k = 0; k < cols.size(); ++k) m.col(static_cast<Eigen::Index>(k)) = cols[k];
  return m;
}

FilterInput fixture_input() {
  FilterInput in;
  in.force_rate_hz = 1000.0;
  in.force_N = fixture_columns({"step", "dc_offset", "grf"}, "x");
  in.marker_rate_hz = 240.0;
  in.markers_m.push_back(fixture_columns({"marker_x", "marker_y", "marker_z"}, "x"));
  return in;
}

// A smooth force-like test signal of n samples with a non-zero start.
Eigen::VectorXd smooth_signal(Eigen::Index n) {
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / 1000.0;
    x[i] = 150.0 + 100.0 * std::sin(2.0 * 3.14159265358979 * 1.3 * t) +
           5.0 * std::sin(2.0 * 3.14159265358979 * 60.0 * t);
  }
  return x;
}

FilterDesign force_design() {
  return quadwalk::design_filter(FilterReading::second_order_twice, 25.0, 1000.0);
}

// A design that does nothing to the data, to see the gap filling on its own.
FilterDesign identity_design() {
  FilterDesign d;
  d.padlen = 0;
  return d;
}

TEST(FilterStage, MatchesScipyForBothReadings) {
  const FilterInput in = fixture_input();
  for (FilterReading reading :
       {FilterReading::second_order_twice, FilterReading::fourth_order_design}) {
    FilterParams p;
    p.reading = reading;
    const FilterOutput out = quadwalk::run_filter(in, p);
    const std::string name(quadwalk::to_string(reading));
    const Eigen::MatrixXd force_ref = fixture_columns({"step", "dc_offset", "grf"}, name);
    const Eigen::MatrixXd marker_ref = fixture_columns({"marker_x", "marker_y", "marker_z"}, name);
    ASSERT_EQ(out.force_N.rows(), in.force_N.rows());
    ASSERT_EQ(out.markers_m.size(), 1u);
    for (Eigen::Index c = 0; c < 3; ++c) {
      const double frange = in.force_N.col(c).maxCoeff() - in.force_N.col(c).minCoeff();
      EXPECT_LT((out.force_N.col(c) - force_ref.col(c)).cwiseAbs().maxCoeff(), 1e-9 * frange)
          << name << " force column " << c;
      const double mrange = in.markers_m[0].col(c).maxCoeff() - in.markers_m[0].col(c).minCoeff();
      EXPECT_LT((out.markers_m[0].col(c) - marker_ref.col(c)).cwiseAbs().maxCoeff(), 1e-9 * mrange)
          << name << " marker column " << c;
      EXPECT_EQ(out.force_gaps[static_cast<std::size_t>(c)].segments, 1);
      EXPECT_EQ(out.force_gaps[static_cast<std::size_t>(c)].filled, 0);
      EXPECT_EQ(out.force_gaps[static_cast<std::size_t>(c)].missing, 0);
      EXPECT_EQ(out.marker_gaps[0][static_cast<std::size_t>(c)].segments, 1);
    }
  }
}

TEST(FilterStage, RecordsTheDesignUsed) {
  const FilterInput in = fixture_input();
  const FilterOutput out = quadwalk::run_filter(in, FilterParams{});
  const FilterDesign& f = out.force_design;
  EXPECT_EQ(f.reading, FilterReading::second_order_twice);
  EXPECT_TRUE(f.applied);
  EXPECT_EQ(f.rate_hz, 1000.0);
  EXPECT_EQ(f.order_per_pass, 2);
  EXPECT_EQ(f.passes, 2);
  EXPECT_EQ(f.overall_order, 4);
  EXPECT_EQ(f.cutoff_hz, 25.0);
  // fd = fs/pi atan(tan(pi 25/1000) / 0.8022) = 31.127 Hz.
  EXPECT_NEAR(f.design_cutoff_hz, 31.127, 1e-3);
  EXPECT_NEAR(f.minus3db_hz, 25.0, 1e-10);
  EXPECT_EQ(f.padlen, 9);
  EXPECT_EQ(f.sos.size(), 1u);
  const FilterDesign& m = out.marker_design;
  EXPECT_TRUE(m.applied);
  EXPECT_EQ(m.rate_hz, 240.0);
  EXPECT_EQ(m.cutoff_hz, 10.0);
  EXPECT_NEAR(m.minus3db_hz, 10.0, 1e-10);

  FilterParams p;
  p.reading = FilterReading::fourth_order_design;
  const FilterDesign g = quadwalk::run_filter(in, p).force_design;
  EXPECT_EQ(g.order_per_pass, 4);
  EXPECT_EQ(g.overall_order, 8);
  EXPECT_EQ(g.design_cutoff_hz, 25.0);
  EXPECT_EQ(g.wn, 0.05);
  EXPECT_NEAR(g.minus3db_hz, 22.40, 0.01);
  EXPECT_EQ(g.padlen, 15);
  EXPECT_EQ(g.sos.size(), 2u);
}

TEST(FilterStage, ShortGapEqualsFilteringTheLinearlyInterpolatedSignal) {
  const Eigen::Index n = 1500;
  Eigen::MatrixXd x(n, 3);
  x.col(0) = smooth_signal(n);
  x.col(1) = 0.5 * smooth_signal(n);
  x.col(2) = 2.0 * smooth_signal(n);
  Eigen::MatrixXd gappy = x;
  for (Eigen::Index i = 700; i < 703; ++i) gappy(i, 2) = kNaN;
  // What the gap should be filled with: the straight line from sample 699 to 703.
  Eigen::MatrixXd interpolated = x;
  for (Eigen::Index i = 700; i < 703; ++i) {
    const double t = static_cast<double>(i - 699) / 4.0;
    interpolated(i, 2) = (1.0 - t) * x(699, 2) + t * x(703, 2);
  }
  const FilterDesign d = force_design();
  const std::vector<quadwalk::ChannelGaps> g = quadwalk::fill_and_filter(
      gappy, d, quadwalk::max_gap_samples(0.005, 1000.0), GapFill::linear);
  const Eigen::MatrixXd expected = ZeroLagFilter(d.sos, d.padlen).apply_columns(interpolated);
  EXPECT_LT((gappy - expected).cwiseAbs().maxCoeff(), 1e-12 * 400.0);
  EXPECT_EQ(g[2].filled, 3);
  EXPECT_EQ(g[2].segments, 1);
  EXPECT_EQ(g[2].missing, 0);
  EXPECT_EQ(g[0].filled, 0);
}

TEST(FilterStage, GapLimitIsInclusive) {
  EXPECT_EQ(quadwalk::max_gap_samples(0.005, 1000.0), 5);
  EXPECT_EQ(quadwalk::max_gap_samples(0.05, 240.0), 12);
  EXPECT_EQ(quadwalk::max_gap_samples(0.0, 240.0), 0);
  for (Eigen::Index len : {5, 6}) {
    Eigen::MatrixXd x = smooth_signal(400);
    for (Eigen::Index i = 200; i < 200 + len; ++i) x(i, 0) = kNaN;
    const auto g = quadwalk::fill_and_filter(x, force_design(), 5, GapFill::linear);
    EXPECT_EQ(g[0].filled, len == 5 ? 5 : 0);
    EXPECT_EQ(g[0].segments, len == 5 ? 1 : 2);
    EXPECT_EQ(g[0].missing, len == 5 ? 0 : 6);
  }
}

TEST(FilterStage, LongGapSplitsIntoSeparatelyFilteredSegments) {
  const Eigen::Index n = 1200;
  Eigen::MatrixXd x = smooth_signal(n);
  for (Eigen::Index i = 500; i < 520; ++i) x(i, 0) = kNaN;
  const Eigen::VectorXd original = x.col(0);
  const FilterDesign d = force_design();
  const auto g = quadwalk::fill_and_filter(x, d, 5, GapFill::linear);
  EXPECT_EQ(g[0].segments, 2);
  EXPECT_EQ(g[0].filled, 0);
  EXPECT_EQ(g[0].missing, 20);
  for (Eigen::Index i = 500; i < 520; ++i) EXPECT_TRUE(std::isnan(x(i, 0))) << i;
  // Each side is exactly what filtering it alone gives (edges handled as record ends).
  const ZeroLagFilter f(d.sos, d.padlen);
  const Eigen::VectorXd left = f.apply(original.head(500));
  const Eigen::VectorXd right = f.apply(original.tail(n - 520));
  EXPECT_EQ((x.col(0).head(500) - left).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((x.col(0).tail(n - 520) - right).cwiseAbs().maxCoeff(), 0.0);
}

TEST(FilterStage, LeadingAndTrailingMissingStayMissing) {
  const Eigen::Index n = 600;
  Eigen::MatrixXd x = smooth_signal(n);
  const Eigen::VectorXd original = x.col(0);
  for (Eigen::Index i = 0; i < 3; ++i) x(i, 0) = kNaN;
  for (Eigen::Index i = n - 2; i < n; ++i) x(i, 0) = std::numeric_limits<double>::infinity();
  const FilterDesign d = force_design();
  const auto g = quadwalk::fill_and_filter(x, d, 5, GapFill::linear);
  EXPECT_EQ(g[0].filled, 0);
  EXPECT_EQ(g[0].missing, 5);
  for (Eigen::Index i : {0, 1, 2, 598, 599}) EXPECT_TRUE(std::isnan(x(i, 0))) << i;
  const Eigen::VectorXd inner = ZeroLagFilter(d.sos, d.padlen).apply(original.segment(3, n - 5));
  EXPECT_EQ((x.col(0).segment(3, n - 5) - inner).cwiseAbs().maxCoeff(), 0.0);
}

// One missing or infinite sample anywhere is found, whichever of the finiteness check's four
// partial sums or its tail it falls in (401 samples: 100 groups of four and one more).
TEST(FilterStage, ASingleNonFiniteSampleAnywhereIsAGap) {
  const double bad[] = {kNaN, std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (Eigen::Index at : {200, 201, 202, 203, 400}) {
    for (const double v : bad) {
      Eigen::MatrixXd x(401, 2);
      x.col(0) = smooth_signal(401);
      x.col(1) = smooth_signal(401);
      x(at, 1) = v;
      const auto g = quadwalk::fill_and_filter(x, force_design(), 5, GapFill::linear);
      EXPECT_EQ(g[1].filled + g[1].missing, 1) << "sample " << at << ", value " << v;
      EXPECT_EQ(g[0].filled + g[0].missing, 0);
      EXPECT_TRUE(x.allFinite() || at == 400);
    }
  }
}

TEST(FilterStage, SegmentTooShortToFilterBecomesMissing) {
  const Eigen::Index n = 400;
  Eigen::MatrixXd x = smooth_signal(n);
  // Present: 0..99, 130..135 (6 samples, shorter than padlen 9 + 1), 160..399.
  for (Eigen::Index i = 100; i < 130; ++i) x(i, 0) = kNaN;
  for (Eigen::Index i = 136; i < 160; ++i) x(i, 0) = kNaN;
  const auto g = quadwalk::fill_and_filter(x, force_design(), 5, GapFill::linear);
  EXPECT_EQ(g[0].segments, 2);
  EXPECT_EQ(g[0].dropped, 6);
  EXPECT_EQ(g[0].missing, 30 + 6 + 24);
  for (Eigen::Index i = 130; i < 136; ++i) EXPECT_TRUE(std::isnan(x(i, 0))) << i;
  EXPECT_FALSE(std::isnan(x(99, 0)));
  EXPECT_FALSE(std::isnan(x(160, 0)));
}

TEST(FilterStage, FilledSamplesOfADroppedSegmentAreNotCounted) {
  Eigen::MatrixXd x = smooth_signal(300);
  // A 7-sample island (with a 2-sample gap inside) between two long gaps.
  for (Eigen::Index i = 100; i < 140; ++i) x(i, 0) = kNaN;
  for (Eigen::Index i = 149; i < 180; ++i) x(i, 0) = kNaN;
  x(143, 0) = kNaN;
  x(144, 0) = kNaN;
  const auto g = quadwalk::fill_and_filter(x, force_design(), 5, GapFill::linear);
  EXPECT_EQ(g[0].filled, 0);
  EXPECT_EQ(g[0].dropped, 7);
  EXPECT_EQ(g[0].segments, 2);
}

TEST(FilterStage, AllMissingChannelStaysMissing) {
  Eigen::MatrixXd x = Eigen::MatrixXd::Constant(100, 1, kNaN);
  const auto g = quadwalk::fill_and_filter(x, force_design(), 5, GapFill::linear);
  EXPECT_EQ(g[0].missing, 100);
  EXPECT_EQ(g[0].segments, 0);
  EXPECT_TRUE(x.array().isNaN().all());
}

TEST(FilterStage, MarkerGapFillIsMonotoneCubic) {
  // A straight line is filled exactly.
  Eigen::MatrixXd line(50, 1);
  for (Eigen::Index i = 0; i < 50; ++i) line(i, 0) = 0.3 + 0.004 * static_cast<double>(i);
  Eigen::MatrixXd x = line;
  for (Eigen::Index i = 20; i < 30; ++i) x(i, 0) = kNaN;
  quadwalk::fill_and_filter(x, identity_design(), 12, GapFill::monotone_cubic);
  EXPECT_LT((x - line).cwiseAbs().maxCoeff(), 1e-15);

  // A smooth curve is followed closely (unlike a straight chord).
  Eigen::MatrixXd wave(100, 1);
  for (Eigen::Index i = 0; i < 100; ++i) wave(i, 0) = std::sin(0.05 * static_cast<double>(i));
  x = wave;
  for (Eigen::Index i = 40; i < 52; ++i) x(i, 0) = kNaN;
  quadwalk::fill_and_filter(x, identity_design(), 12, GapFill::monotone_cubic);
  double chord_err = 0.0;
  for (Eigen::Index i = 40; i < 52; ++i) {
    const double t = static_cast<double>(i - 39) / 13.0;
    chord_err = std::max(chord_err, std::abs((1 - t) * wave(39, 0) + t * wave(52, 0) - wave(i, 0)));
  }
  const double cubic_err = (x - wave).cwiseAbs().maxCoeff();
  EXPECT_LT(cubic_err, 5e-3);
  EXPECT_LT(cubic_err, 0.1 * chord_err);

  // Steep approach to a plateau: no overshoot beyond the end values.
  Eigen::MatrixXd ramp(30, 1);
  for (Eigen::Index i = 0; i < 30; ++i) ramp(i, 0) = i < 10 ? 0.1 * static_cast<double>(i) : 1.0;
  ramp(9, 0) = 0.9;
  x = ramp;
  for (Eigen::Index i = 10; i < 15; ++i) x(i, 0) = kNaN;
  x(15, 0) = 1.0;
  quadwalk::fill_and_filter(x, identity_design(), 12, GapFill::monotone_cubic);
  for (Eigen::Index i = 10; i < 15; ++i) {
    EXPECT_GE(x(i, 0), 0.9) << i;
    EXPECT_LE(x(i, 0), 1.0) << i;
    EXPECT_GE(x(i, 0), x(i - 1, 0)) << i;
  }
}

// run_filter filters every marker's columns in one call (those with the same segments share the
// filter's lanes): each marker comes out bit for bit as when it is the only one, gaps included.
TEST(FilterStage, MarkersFilteredTogetherComeOutAsEachAlone) {
  const FilterInput one = fixture_input();
  Eigen::MatrixXd gappy = one.markers_m[0].reverse().eval();    // other values, same length
  for (Eigen::Index i = 200; i < 210; ++i) gappy(i, 0) = kNaN;  // filled (10 < 12 frames)
  for (Eigen::Index i = 300; i < 320; ++i) gappy(i, 2) = kNaN;  // kept (20 > 12 frames)
  FilterInput alone = one;
  alone.markers_m = {gappy};
  FilterInput three = one;
  three.markers_m = {one.markers_m[0], gappy, one.markers_m[0]};
  const FilterOutput a = quadwalk::run_filter(one, FilterParams{});
  const FilterOutput b = quadwalk::run_filter(alone, FilterParams{});
  const FilterOutput t = quadwalk::run_filter(three, FilterParams{});
  auto same_bits = [](const Eigen::MatrixXd& x, const Eigen::MatrixXd& y) {
    return x.size() == y.size() &&
           std::memcmp(x.data(), y.data(), sizeof(double) * static_cast<std::size_t>(x.size())) ==
               0;
  };
  ASSERT_EQ(t.markers_m.size(), 3u);
  EXPECT_TRUE(same_bits(t.markers_m[0], a.markers_m[0]));
  EXPECT_TRUE(same_bits(t.markers_m[1], b.markers_m[0]));
  EXPECT_TRUE(same_bits(t.markers_m[2], a.markers_m[0]));
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(t.marker_gaps[1][c].filled, b.marker_gaps[0][c].filled) << c;
    EXPECT_EQ(t.marker_gaps[1][c].segments, b.marker_gaps[0][c].segments) << c;
    EXPECT_EQ(t.marker_gaps[1][c].missing, b.marker_gaps[0][c].missing) << c;
    EXPECT_EQ(t.marker_gaps[0][c].segments, 1) << c;
    EXPECT_EQ(t.marker_gaps[2][c].missing, 0) << c;
  }
  EXPECT_EQ(t.marker_gaps[1][0].filled, 10);
  EXPECT_EQ(t.marker_gaps[1][2].missing, 20);
}

TEST(FilterStage, MarkersWithAGapThroughRunFilter) {
  FilterInput in = fixture_input();
  for (Eigen::Index i = 200; i < 210; ++i) in.markers_m[0](i, 1) = kNaN;  // 10 frames < 12
  for (Eigen::Index i = 300; i < 320; ++i) in.markers_m[0](i, 2) = kNaN;  // 20 frames > 12
  const FilterOutput out = quadwalk::run_filter(in, FilterParams{});
  EXPECT_EQ(out.marker_gaps[0][0].filled, 0);
  EXPECT_EQ(out.marker_gaps[0][1].filled, 10);
  EXPECT_EQ(out.marker_gaps[0][1].missing, 0);
  EXPECT_EQ(out.marker_gaps[0][2].segments, 2);
  EXPECT_EQ(out.marker_gaps[0][2].missing, 20);
  // The filled channel stays within the 1 mm marker noise of the filtered complete one (the
  // fill cannot know the noise of the missing frames), and away from the gap it is unchanged.
  const Eigen::VectorXd ref = fixture_columns({"marker_y"}, "second_order_twice").col(0);
  const Eigen::VectorXd diff = (out.markers_m[0].col(1) - ref).cwiseAbs();
  std::cout << "[ gap fill ] marker_y with 10 missing frames: max |diff| " << diff.maxCoeff()
            << " m\n";
  EXPECT_LT(diff.maxCoeff(), 3e-3);
  EXPECT_LT(diff.head(150).maxCoeff(), 1e-6);
  EXPECT_LT(diff.tail(200).maxCoeff(), 1e-6);
}

TEST(FilterStage, MarkersPassUnchangedWhenNotFiltered) {
  FilterInput in = fixture_input();
  in.markers_m[0](5, 0) = kNaN;
  FilterParams p;
  p.filter_markers = false;
  p.marker_cutoff_hz = -1.0;  // ignored
  const FilterOutput out = quadwalk::run_filter(in, p);
  EXPECT_FALSE(out.marker_design.applied);
  EXPECT_TRUE(std::isnan(out.markers_m[0](5, 0)));
  Eigen::MatrixXd a = out.markers_m[0];
  Eigen::MatrixXd b = in.markers_m[0];
  a(5, 0) = 0.0;
  b(5, 0) = 0.0;
  EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(out.marker_gaps[0][0].missing, 1);
}

TEST(FilterStage, RejectsInvalidParametersAndShapes) {
  FilterInput in = fixture_input();
  FilterParams p;
  p.force_cutoff_hz = 600.0;
  try {
    quadwalk::run_filter(in, p);
    FAIL() << "no exception";
  } catch (const quadwalk::NumericsError& e) {
    EXPECT_EQ(e.stage(), "filter");
    EXPECT_NE(std::string(e.what()).find("filter.cutoff_hz (600 Hz) must be below the Nyquist"),
              std::string::npos)
        << e.what();
  }
  in.force_N = Eigen::MatrixXd::Zero(100, 2);
  try {
    quadwalk::run_filter(in, FilterParams{});
    FAIL() << "no exception";
  } catch (const quadwalk::NumericsError& e) {
    EXPECT_STREQ(e.what(), "filter: force must have 3 columns (Fx, Fy, Fz), got 2");
  }
  in = fixture_input();
  in.markers_m.push_back(Eigen::MatrixXd::Zero(10, 4));
  EXPECT_THROW(quadwalk::run_filter(in, FilterParams{}), quadwalk::NumericsError);
  in = fixture_input();
  const Eigen::Index rows = in.markers_m[0].rows();
  in.markers_m.push_back(Eigen::MatrixXd::Zero(10, 3));
  try {
    quadwalk::run_filter(in, FilterParams{});
    FAIL() << "no exception";
  } catch (const quadwalk::NumericsError& e) {
    EXPECT_EQ(std::string(e.what()), "filter: marker 1 has 10 samples, marker 0 " +
                                         std::to_string(rows) +
                                         ": the markers share one time base");
  }
}

TEST(FilterStage, ForceRecordTooShortIsMissingNotAnError) {
  FilterInput in = fixture_input();
  in.force_N = in.force_N.topRows(8).eval();  // fewer than padlen + 1 = 10 samples
  const FilterOutput out = quadwalk::run_filter(in, FilterParams{});
  EXPECT_TRUE(out.force_N.array().isNaN().all());
  EXPECT_EQ(out.force_gaps[2].dropped, 8);
}

}  // namespace

namespace {

TEST(FilterStage, MovedInputGivesTheSameResult) {
  FilterInput in = fixture_input();
  in.force_N(100, 1) = kNaN;
  in.markers_m[0](50, 2) = kNaN;
  const FilterOutput copied = quadwalk::run_filter(in, FilterParams{});
  const FilterOutput moved = quadwalk::run_filter(std::move(in), FilterParams{});
  EXPECT_TRUE(copied.force_N.cwiseEqual(moved.force_N).all());
  EXPECT_TRUE(copied.markers_m[0].cwiseEqual(moved.markers_m[0]).all());
  EXPECT_EQ(moved.force_gaps[1].filled, 1);
  EXPECT_EQ(moved.marker_gaps[0][2].filled, 1);
}

}  // namespace

namespace {

TEST(FilterStage, ForceOnlyInputNeedsNoMarkerRate) {
  FilterInput in = fixture_input();
  in.markers_m.clear();
  in.marker_rate_hz = 0.0;
  const FilterOutput out = quadwalk::run_filter(in, FilterParams{});
  EXPECT_FALSE(out.marker_design.applied);
  EXPECT_TRUE(out.markers_m.empty());
  EXPECT_TRUE(out.force_design.applied);
}

}  // namespace
