#include "pipeline/lib/fits.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(Fits, TooFewOrDegeneratePoints) {
  EXPECT_FALSE(fit_polynomial({0.1, 0.2}, {1, 2}, 2));
  EXPECT_FALSE(fit_polynomial({0.2, 0.2, 0.2}, {1, 2, 3}, 2));
}

TEST(Fits, MeanAndSampleSd) {
  EXPECT_DOUBLE_EQ(mean({1, 2, 3, 6}), 3.0);
  EXPECT_NEAR(sample_sd({1, 2, 3, 6}), std::sqrt(14.0 / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(sample_sd({4}), 0.0);
}
