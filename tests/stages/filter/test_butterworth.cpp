// Butterworth design against scipy.signal.butter (fixtures from scripts/make_filter_fixtures.py)
// and against the closed-form Butterworth magnitude response.

#include "stages/filter/butterworth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"
#include "tests/stages/filter/fixture_csv.hpp"

namespace {

using quadwalk::Biquad;
using quadwalk::pi;
using quadwalk::test::Csv;
using quadwalk::test::filter_fixture_path;
using quadwalk::test::read_csv;

// Rows of a fixture grouped by (order, wn as written).
using Key = std::pair<int, std::string>;
std::map<Key, std::vector<const std::vector<std::string>*>> group(const Csv& csv) {
  std::map<Key, std::vector<const std::vector<std::string>*>> g;
  const std::size_t io = csv.index("order");
  const std::size_t iw = csv.index("wn");
  for (const auto& row : csv.rows) g[{std::stoi(row[io]), row[iw]}].push_back(&row);
  return g;
}

void expect_close(double actual, double expected, double scale, const std::string& what) {
  EXPECT_NEAR(actual, expected, 1e-12 * scale) << what;
}

// |H|^2 of a digital Butterworth of order n designed at wn, at w rad/sample (bilinear transform
// of 1 / (1 + (W/Wc)^(2n)) with W = tan(w/2)).
double butter_power(int n, double wn, double w) {
  return 1.0 / (1.0 + std::pow(std::tan(w / 2.0) / std::tan(pi * wn / 2.0), 2.0 * n));
}

TEST(FilterButterworth, SectionsMatchScipy) {
  const Csv csv = read_csv(filter_fixture_path("butter_sos.csv"));
  const auto groups = group(csv);
  ASSERT_GE(groups.size(), 30u);
  for (const auto& [key, rows] : groups) {
    const int order = key.first;
    const double wn = std::stod(key.second);
    const std::string what = "order " + std::to_string(order) + " wn " + key.second;
    const std::vector<Biquad> sos = quadwalk::butter_lowpass_sos(order, wn);
    ASSERT_EQ(sos.size(), rows.size()) << what;
    std::vector<Biquad> scipy;
    for (std::size_t s = 0; s < rows.size(); ++s) {
      const auto& r = *rows[s];
      const Biquad ref{std::stod(r[csv.index("b0")]), std::stod(r[csv.index("b1")]),
                       std::stod(r[csv.index("b2")]), std::stod(r[csv.index("a1")]),
                       std::stod(r[csv.index("a2")])};
      ASSERT_EQ(std::stod(r[csv.index("a0")]), 1.0);
      scipy.push_back(ref);
      // Same poles in the same order.
      expect_close(sos[s].a1, ref.a1, 1.0, what + " a1 of section " + std::to_string(s));
      expect_close(sos[s].a2, ref.a2, 1.0, what + " a2 of section " + std::to_string(s));
      if (order % 2 == 0) {
        // Even orders: the numerators agree too, gain in the first section.
        const double scale = std::max({std::abs(ref.b0), std::abs(ref.b1), std::abs(ref.b2)});
        expect_close(sos[s].b0, ref.b0, scale, what + " b0");
        expect_close(sos[s].b1, ref.b1, scale, what + " b1");
        expect_close(sos[s].b2, ref.b2, scale, what + " b2");
      }
    }
    // Odd orders: scipy distributes the zeros differently; the products must agree.
    const quadwalk::TransferFunction mine = quadwalk::sos_to_tf(sos);
    const quadwalk::TransferFunction theirs = quadwalk::sos_to_tf(scipy);
    ASSERT_EQ(mine.b.size(), static_cast<std::size_t>(order + 1)) << what;
    ASSERT_EQ(theirs.b.size(), mine.b.size()) << what;
    const double bscale = *std::max_element(theirs.b.begin(), theirs.b.end());
    for (std::size_t i = 0; i < mine.b.size(); ++i) {
      expect_close(mine.b[i], theirs.b[i], bscale, what + " product b");
      expect_close(mine.a[i], theirs.a[i], 1.0 + std::abs(theirs.a[i]), what + " product a");
    }
  }
}

TEST(FilterButterworth, TransferFunctionMatchesScipy) {
  const Csv csv = read_csv(filter_fixture_path("butter_tf.csv"));
  const auto groups = group(csv);
  ASSERT_GE(groups.size(), 30u);
  for (const auto& [key, rows] : groups) {
    const int order = key.first;
    const double wn = std::stod(key.second);
    const std::string what = "order " + std::to_string(order) + " wn " + key.second;
    const quadwalk::TransferFunction tf = quadwalk::butter_lowpass_tf(order, wn);
    std::vector<double> b;
    std::vector<double> a;
    for (const auto* r : rows) {
      ((*r)[csv.index("poly")] == "b" ? b : a).push_back(std::stod((*r)[csv.index("value")]));
    }
    ASSERT_EQ(tf.b.size(), b.size()) << what;
    ASSERT_EQ(tf.a.size(), a.size()) << what;
    double bmax = 0.0;
    double amax = 0.0;
    for (double v : b) bmax = std::max(bmax, std::abs(v));
    for (double v : a) amax = std::max(amax, std::abs(v));
    for (std::size_t i = 0; i < b.size(); ++i) expect_close(tf.b[i], b[i], bmax, what + " b");
    for (std::size_t i = 0; i < a.size(); ++i) expect_close(tf.a[i], a[i], amax, what + " a");
  }
}

TEST(FilterButterworth, MagnitudeIsTheClosedFormButterworthResponse) {
  for (int order = 1; order <= 8; ++order) {
    for (double wn : {0.03, 0.0622545, 0.25, 0.6, 0.95}) {
      const std::vector<Biquad> sos = quadwalk::butter_lowpass_sos(order, wn);
      for (double f : {0.001, 0.01, 0.05, 0.1, 0.3, 0.5, 0.8, 0.99}) {
        const double w = pi * f;
        const double h2 = std::norm(quadwalk::frequency_response(sos, w));
        EXPECT_NEAR(h2, butter_power(order, wn, w), 1e-12)
            << "order " << order << " wn " << wn << " f " << f;
      }
      // -3 dB (half power) exactly at wn, unit gain at DC.
      EXPECT_NEAR(std::norm(quadwalk::frequency_response(sos, pi * wn)), 0.5, 1e-12);
      EXPECT_NEAR(quadwalk::dc_gain(sos), 1.0, 1e-12);
      EXPECT_NEAR(std::abs(quadwalk::frequency_response(sos, 0.0)), 1.0, 1e-12);
    }
  }
}

TEST(FilterButterworth, OddOrderHasOneFirstOrderSection) {
  const std::vector<Biquad> sos = quadwalk::butter_lowpass_sos(5, 0.1);
  ASSERT_EQ(sos.size(), 3u);
  EXPECT_EQ(sos[0].a2, 0.0);
  EXPECT_EQ(sos[0].b2, 0.0);
  EXPECT_EQ(sos[0].b0, sos[0].b1);
  EXPECT_NE(sos[1].a2, 0.0);
  EXPECT_NE(sos[2].a2, 0.0);
  // First order: one real pole, 1 - p z^-1 with |p| < 1.
  EXPECT_LT(std::abs(sos[0].a1), 1.0);
}

TEST(FilterButterworth, WintersCorrectionFactor) {
  // Winter: C = (2^(1/2) - 1)^(1/4) = 0.802 for two passes of a 2nd-order filter.
  EXPECT_NEAR(quadwalk::cascade_correction(2, 2), 0.802, 5e-4);
  EXPECT_NEAR(quadwalk::cascade_correction(2, 2), std::pow(std::sqrt(2.0) - 1.0, 0.25), 1e-15);
  // One pass needs no correction.
  EXPECT_DOUBLE_EQ(quadwalk::cascade_correction(4, 1), 1.0);
}

TEST(FilterButterworth, SecondOrderTwiceIsMinus3dBAtTheRequestedCutoff) {
  const std::vector<std::pair<double, double>> cases = {
      {1000.0, 25.0}, {240.0, 10.0}, {1000.0, 200.0}, {100.0, 45.0}};
  for (const auto& [fs, fc] : cases) {
    const double wn = quadwalk::cascade_design_wn(fc, fs, 2, 2);
    EXPECT_GT(wn, fc / (fs / 2.0));  // each pass is designed above the requested cutoff
    const std::vector<Biquad> sos = quadwalk::butter_lowpass_sos(2, wn);
    const double w = 2.0 * pi * fc / fs;
    // Forward-backward: amplitude |H|^2, power |H|^4 of one pass.
    const double pass_power = std::norm(quadwalk::frequency_response(sos, w));
    EXPECT_NEAR(pass_power * pass_power, 0.5, 1e-12) << fs << " Hz, cutoff " << fc;
    // Closed form of the two passes.
    const double closed = butter_power(2, wn, w);
    EXPECT_NEAR(closed * closed, 0.5, 1e-13);
    EXPECT_NEAR(quadwalk::cascade_minus3db_hz(wn, fs, 2, 2), fc, 1e-10 * fc);
    EXPECT_NEAR(quadwalk::dc_gain(sos), 1.0, 1e-13);
  }
}

TEST(FilterButterworth, FourthOrderDesignIsMinus3dBPerPassAtTheCutoff) {
  const double fs = 1000.0;
  const double fc = 25.0;
  const std::vector<Biquad> sos = quadwalk::butter_lowpass_sos(4, fc / (fs / 2.0));
  const double pass_power = std::norm(quadwalk::frequency_response(sos, 2.0 * pi * fc / fs));
  EXPECT_NEAR(pass_power, 0.5, 1e-12);  // so the zero-lag pair is -6 dB at fc
  // The pair is -3 dB lower down, at 22.4 Hz.
  const double f3 = quadwalk::cascade_minus3db_hz(fc / (fs / 2.0), fs, 4, 2);
  EXPECT_NEAR(f3, 22.40, 0.01);
  const double p3 = std::norm(quadwalk::frequency_response(sos, 2.0 * pi * f3 / fs));
  EXPECT_NEAR(p3 * p3, 0.5, 1e-12);
}

TEST(FilterButterworth, RejectsBadDesigns) {
  EXPECT_THROW(quadwalk::butter_lowpass_sos(0, 0.1), quadwalk::NumericsError);
  EXPECT_THROW(quadwalk::butter_lowpass_sos(2, 0.0), quadwalk::NumericsError);
  EXPECT_THROW(quadwalk::butter_lowpass_sos(2, 1.0), quadwalk::NumericsError);
  EXPECT_THROW(quadwalk::butter_lowpass_tf(2, std::nan("")), quadwalk::NumericsError);
  EXPECT_THROW(quadwalk::cascade_design_wn(600.0, 1000.0, 2, 2), quadwalk::NumericsError);
  try {
    quadwalk::butter_lowpass_sos(-1, 0.1);
    FAIL() << "no exception";
  } catch (const quadwalk::NumericsError& e) {
    EXPECT_EQ(e.stage(), "filter");
    EXPECT_NE(std::string(e.what()).find("order must be at least 1, got -1"), std::string::npos)
        << e.what();
  }
}

}  // namespace
