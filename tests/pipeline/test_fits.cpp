#include "pipeline/lib/fits.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

using namespace quadwalk;

TEST(Fits, QuadraticThroughExactPointsRecoversCoefficients) {
  // y = 0.9 - 1.5 x + 2 x^2 sampled at Froude-like x.
  std::vector<double> x = {0.1, 0.15, 0.22, 0.3, 0.41}, y;
  for (double v : x) y.push_back(0.9 - 1.5 * v + 2.0 * v * v);
  const auto fit = fit_polynomial(x, y, 2);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->coeffs[0], 0.9, 1e-10);
  EXPECT_NEAR(fit->coeffs[1], -1.5, 1e-9);
  EXPECT_NEAR(fit->coeffs[2], 2.0, 1e-9);
  EXPECT_NEAR(fit->r2, 1.0, 1e-12);
  EXPECT_NEAR((*fit)(0.2), 0.9 - 0.3 + 0.08, 1e-10);
}

TEST(Fits, LeastSquaresLineByHand) {
  // Points (0,0), (1,1), (2,1): slope 0.5, intercept 1/6, R^2 = 0.75.
  const auto fit = fit_polynomial({0, 1, 2}, {0, 1, 1}, 1);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->coeffs[0], 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(fit->coeffs[1], 0.5, 1e-12);
  EXPECT_NEAR(fit->r2, 0.75, 1e-12);
}

// Scattered ER-like points against numpy's least squares, computed by
//   x = [0.12, 0.18, 0.21, 0.27, 0.33, 0.35, 0.41, 0.48]
//   y = [0.41, 0.52, 0.58, 0.61, 0.63, 0.60, 0.57, 0.49]
//   numpy.polyfit(x, y, d)[::-1]   (numpy 1.24, d = 2 and 3), R^2 from numpy.polyval
TEST(Fits, LeastSquaresAgreeWithNumpyPolyfit) {
  const std::vector<double> x = {0.12, 0.18, 0.21, 0.27, 0.33, 0.35, 0.41, 0.48};
  const std::vector<double> y = {0.41, 0.52, 0.58, 0.61, 0.63, 0.60, 0.57, 0.49};
  const auto quadratic = fit_polynomial(x, y, 2);
  ASSERT_TRUE(quadratic);
  const std::vector<double> q = {0.0912360542570494, 3.34859646897959, -5.27792634012654};
  for (std::size_t k = 0; k < q.size(); ++k) {
    EXPECT_NEAR(quadratic->coeffs[k], q[k], 1e-11 * std::abs(q[k])) << k;
  }
  EXPECT_NEAR(quadratic->r2, 0.977575902792014, 1e-12);
  const auto cubic = fit_polynomial(x, y, 3);
  ASSERT_TRUE(cubic);
  const std::vector<double> c = {-0.0215916626416906, 4.74241097226411, -10.3446588583138,
                                 5.59179474256792};
  for (std::size_t k = 0; k < c.size(); ++k) {
    EXPECT_NEAR(cubic->coeffs[k], c[k], 1e-10 * std::abs(c[k])) << k;
  }
  EXPECT_NEAR(cubic->r2, 0.987242486681978, 1e-12);
}

TEST(Fits, TooFewOrDegeneratePoints) {
  EXPECT_FALSE(fit_polynomial({0.1, 0.2}, {1, 2}, 2));
  EXPECT_FALSE(fit_polynomial({0.2, 0.2, 0.2}, {1, 2, 3}, 2));
  // Two distinct Froude numbers, repeated: a line fits, a quadratic does not.
  const std::vector<double> x = {0.2, 0.3, 0.2, 0.3, 0.3}, y = {1, 2, 1.1, 2.1, 1.9};
  EXPECT_TRUE(fit_polynomial(x, y, 1));
  EXPECT_FALSE(fit_polynomial(x, y, 2));
  // Past the highest degree there is no fit, however many points.
  EXPECT_FALSE(fit_polynomial({0, 1, 2, 3, 4, 5}, {0, 1, 4, 9, 16, 25}, kMaxFitDegree + 1));
}

TEST(Fits, MeanAndSampleSd) {
  EXPECT_DOUBLE_EQ(mean(std::vector<double>{1, 2, 3, 6}), 3.0);
  EXPECT_NEAR(sample_sd({1, 2, 3, 6}), std::sqrt(14.0 / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(sample_sd({4}), 0.0);
}

TEST(Fits, ResampledQuadraticsAreTheFitsOfTheResampledPoints) {
  // The resampler sums each point's precomputed terms in one centring of the whole set; its fit
  // of a resample (points drawn with repeats) is fit_polynomial's of the same points, to
  // rounding.
  const std::vector<double> x = {0.12, 0.18, 0.21, 0.27, 0.33, 0.35, 0.41, 0.48};
  const std::vector<double> y = {0.41, 0.52, 0.58, 0.61, 0.63, 0.60, 0.57, 0.49};
  QuadraticResampler r(x, y);
  const std::vector<std::vector<std::size_t>> resamples = {
      {0, 1, 2, 3, 4, 5, 6, 7}, {0, 0, 3, 3, 7, 7, 7, 1}, {2, 4, 4, 6}, {5, 6, 7, 7, 7}};
  for (const auto& pick : resamples) {
    r.clear();
    std::vector<double> px, py;
    for (const std::size_t i : pick) {
      r.add(i);
      px.push_back(x[i]);
      py.push_back(y[i]);
    }
    std::array<double, 3> c{};
    ASSERT_TRUE(r.fit(c));
    const auto direct = fit_polynomial(px, py, 2);
    ASSERT_TRUE(direct);
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_NEAR(c[k], direct->coeffs[k], 1e-9 * std::max(1.0, std::abs(direct->coeffs[k]))) << k;
    }
  }
  // All the points: numpy.polyfit's coefficients (LeastSquaresAgreeWithNumpyPolyfit).
  r.clear();
  for (std::size_t i = 0; i < x.size(); ++i) r.add(i);
  std::array<double, 3> c{};
  ASSERT_TRUE(r.fit(c));
  EXPECT_NEAR(c[2], -5.27792634012654, 1e-10);
  // Two distinct x, however often drawn: singular.
  r.clear();
  for (const std::size_t i : {1, 4, 1, 4, 4}) r.add(i);
  EXPECT_FALSE(r.fit(c));
  const std::vector<double> two = {0.1, 0.2}, one = {1.0};
  EXPECT_THROW(QuadraticResampler(two, one), std::invalid_argument);
}

TEST(Fits, PolynomialValueSumsTheTerms) {
  EXPECT_DOUBLE_EQ(polynomial_value(std::vector<double>{0.9, -1.5, 2.0}, 0.2), 0.9 - 0.3 + 0.08);
  EXPECT_DOUBLE_EQ(polynomial_value(std::vector<double>{}, 3.0), 0.0);
}
