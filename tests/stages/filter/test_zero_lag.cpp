// Zero-lag application against scipy.signal.filtfilt (fixtures from
// scripts/make_filter_fixtures.py), over the whole record and separately over its first and last
// 100 samples, plus properties that need no fixture.

#include "stages/filter/zero_lag.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "stages/common/errors.hpp"
#include "stages/filter/filter.hpp"
#include "tests/stages/filter/fixture_csv.hpp"

namespace {

using quadwalk::FilterReading;
using quadwalk::ZeroLagFilter;
using quadwalk::test::Csv;
using quadwalk::test::filter_fixture_path;
using quadwalk::test::read_csv;

struct Case {
  std::string name;
  double rate_hz;
  double cutoff_hz;
  double wn_second_order_twice;
  double wn_fourth_order_design;
};

std::vector<Case> fixture_cases() {
  const Csv csv = read_csv(filter_fixture_path("cases.csv"));
  std::vector<Case> cases;
  for (const auto& r : csv.rows) {
    cases.push_back({r[csv.index("case")], std::stod(r[csv.index("rate_hz")]),
                     std::stod(r[csv.index("cutoff_hz")]),
                     std::stod(r[csv.index("wn_second_order_twice")]),
                     std::stod(r[csv.index("wn_fourth_order_design")])});
  }
  return cases;
}

// Max |a - b| over [begin, begin + len), relative to the signal's range.
double max_rel_diff(const Eigen::VectorXd& a, const Eigen::VectorXd& b, Eigen::Index begin,
                    Eigen::Index len, double range) {
  return (a.segment(begin, len) - b.segment(begin, len)).cwiseAbs().maxCoeff() / range;
}

void expect_matches(const Eigen::VectorXd& y, const Eigen::VectorXd& ref, const Eigen::VectorXd& x,
                    const std::string& what) {
  ASSERT_EQ(y.size(), ref.size());
  const double range = x.maxCoeff() - x.minCoeff();
  const Eigen::Index n = y.size();
  const double all = max_rel_diff(y, ref, 0, n, range);
  const double head = max_rel_diff(y, ref, 0, 100, range);
  const double tail = max_rel_diff(y, ref, n - 100, 100, range);
  EXPECT_LT(all, 1e-9) << what;
  EXPECT_LT(head, 1e-9) << what << " (first 100 samples)";
  EXPECT_LT(tail, 1e-9) << what << " (last 100 samples)";
  std::cout << "[ scipy    ] " << what << ": max |diff| / range = " << all
            << " (first 100: " << head << ", last 100: " << tail << ")\n";
}

TEST(FilterFixtures, BothReadingsMatchScipyFiltfiltIncludingEdges) {
  const std::vector<Case> cases = fixture_cases();
  ASSERT_EQ(cases.size(), 6u);
  for (const Case& c : cases) {
    const Csv csv = read_csv(filter_fixture_path(c.name + ".csv"));
    const Eigen::VectorXd x = csv.column("x");
    for (FilterReading reading :
         {FilterReading::second_order_twice, FilterReading::fourth_order_design}) {
      const quadwalk::FilterDesign d = quadwalk::design_filter(reading, c.cutoff_hz, c.rate_hz);
      // The design cutoff is the one the script computed independently.
      const double wn = reading == FilterReading::second_order_twice ? c.wn_second_order_twice
                                                                     : c.wn_fourth_order_design;
      EXPECT_NEAR(d.wn, wn, 1e-15) << c.name;
      const Eigen::VectorXd y = ZeroLagFilter(d.sos, d.padlen).apply(x);
      expect_matches(y, csv.column(std::string(quadwalk::to_string(reading))), x,
                     c.name + " " + std::string(quadwalk::to_string(reading)));
    }
    // A longer pad (scipy padlen = 30 = 10 x 3) through the pad factor.
    const quadwalk::FilterDesign d10 =
        quadwalk::design_filter(FilterReading::second_order_twice, c.cutoff_hz, c.rate_hz, 10);
    EXPECT_EQ(d10.padlen, 30);
    expect_matches(ZeroLagFilter(d10.sos, d10.padlen).apply(x),
                   csv.column("second_order_twice_pad10"), x, c.name + " padlen 30");
  }
}

TEST(FilterZeroLag, DefaultPadlenIsScipys) {
  // scipy: 3 * max(len(a), len(b)) = 3 * (order + 1).
  EXPECT_EQ(quadwalk::default_padlen(2), 9);
  EXPECT_EQ(quadwalk::default_padlen(4), 15);
  EXPECT_EQ(quadwalk::default_padlen(4, 5), 25);
}

TEST(FilterZeroLag, ConstantPassesUnchangedIncludingEdges) {
  // Steady-state initial conditions: no start-up transient, not even at the ends.
  for (int order : {1, 2, 3, 4}) {
    const ZeroLagFilter f(quadwalk::butter_lowpass_sos(order, 0.05),
                          quadwalk::default_padlen(order));
    const Eigen::VectorXd x = Eigen::VectorXd::Constant(500, 1.0e4);
    const Eigen::VectorXd y = f.apply(x);
    EXPECT_LT((y - x).cwiseAbs().maxCoeff(), 1e-12 * 1.0e4) << "order " << order;
  }
}

TEST(FilterZeroLag, SymmetricPulseStaysSymmetricAndInPlace) {
  // Zero lag: the forward and backward phase shifts cancel, so a symmetric pulse far from the ends
  // comes out symmetric about the same sample.
  const Eigen::Index n = 2001;
  const Eigen::Index mid = 1000;
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = static_cast<double>(i - mid) / 20.0;
    x[i] = std::exp(-t * t);
  }
  const quadwalk::FilterDesign d =
      quadwalk::design_filter(FilterReading::second_order_twice, 25.0, 1000.0);
  const Eigen::VectorXd y = ZeroLagFilter(d.sos, d.padlen).apply(x);
  Eigen::Index peak = 0;
  y.maxCoeff(&peak);
  EXPECT_EQ(peak, mid);
  for (Eigen::Index k = 1; k < 500; ++k) EXPECT_NEAR(y[mid + k], y[mid - k], 1e-12);
}

TEST(FilterZeroLag, ChannelGroupingDoesNotChangeResults) {
  const quadwalk::FilterDesign d =
      quadwalk::design_filter(FilterReading::fourth_order_design, 25.0, 1000.0);
  const ZeroLagFilter f(d.sos, d.padlen);
  Eigen::MatrixXd x(3000, 6);
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      const double t = static_cast<double>(i) / 1000.0;
      x(i, c) = std::sin(2.0 * 3.0 * t * static_cast<double>(c + 1)) + 0.1 * std::cos(400.0 * t) +
                static_cast<double>(c);
    }
  }
  // Bit for bit with the project's flags (no FMA contraction); a build that contracts a * b + c
  // differently in different code paths may differ by rounding.
  constexpr double kRounding = 1e-13;
  const Eigen::MatrixXd together = f.apply_columns(x);  // lanes of 4 + 2
  Eigen::MatrixXd in_place = x.leftCols(3);             // 3 lanes: one pair and one single
  f.apply_columns_inplace(in_place);
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    const Eigen::VectorXd alone = f.apply(x.col(c));
    EXPECT_LE((together.col(c) - alone).cwiseAbs().maxCoeff(), kRounding) << "column " << c;
    if (c < 3) {
      EXPECT_LE((in_place.col(c) - alone).cwiseAbs().maxCoeff(), kRounding) << "column " << c;
    }
  }
}

TEST(FilterZeroLag, ShortestSignalIsPadlenPlusOne) {
  const ZeroLagFilter f(quadwalk::butter_lowpass_sos(2, 0.1), 9);
  EXPECT_EQ(f.min_length(), 10);
  EXPECT_NO_THROW(f.apply(Eigen::VectorXd::LinSpaced(10, 0.0, 1.0)));
  try {
    f.apply(Eigen::VectorXd::LinSpaced(9, 0.0, 1.0));
    FAIL() << "no exception";
  } catch (const quadwalk::NumericsError& e) {
    EXPECT_EQ(e.stage(), "filter");
    EXPECT_NE(std::string(e.what()).find("9 samples is too short"), std::string::npos) << e.what();
  }
  // No padding at all is allowed at this level (scipy's padlen=0).
  const ZeroLagFilter unpadded(quadwalk::butter_lowpass_sos(2, 0.1), 0);
  EXPECT_NO_THROW(unpadded.apply(Eigen::VectorXd::Ones(1)));
  EXPECT_THROW(ZeroLagFilter(quadwalk::butter_lowpass_sos(2, 0.1), -1), quadwalk::NumericsError);
}

TEST(FilterZeroLag, NoSectionsIsTheIdentity) {
  const ZeroLagFilter f({}, 3);
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(20, -1.0, 4.0);
  EXPECT_EQ((f.apply(x) - x).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
