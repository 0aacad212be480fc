#pragma once
// Least-squares polynomial fits for the summaries (Fig. 4's quadratics).

#include <array>
#include <optional>
#include <span>
#include <vector>

namespace quadwalk {

struct PolyFit {
  std::vector<double> coeffs;  // c0 + c1 x + c2 x^2 + ...
  double r2 = 0.0;             // 1 - SS_res / SS_tot
  int n = 0;
  double operator()(double x) const;
};

// The highest degree fit_polynomial fits (Fig. 4 fits quadratics).
constexpr int kMaxFitDegree = 3;
// A Cholesky pivot of the normal equations at most this fraction of its diagonal element
// counts as zero: the design is singular.
constexpr double kSingularPivot = 1e-12;

// Least-squares fit of degree `degree` (0 to kMaxFitDegree); nullopt with fewer than
// degree + 1 points or a singular design (fewer than degree + 1 distinct x).
std::optional<PolyFit> fit_polynomial(const std::vector<double>& x, const std::vector<double>& y,
                                      int degree);
// Least-squares quadratics of many resamples of one set of points (the bootstraps, which refit
// thousands). Each point's terms of the normal equations are computed once, in one centring and
// scaling u = (x - xm) / xs of the whole set (xm its mean, xs its largest |x - xm|), so that a
// resample's fit is the sum of its points' terms and a 3 x 3 Cholesky solve: the least-squares
// fit fit_polynomial(x, y, 2) gives for the resampled points, up to rounding.
class QuadraticResampler {
 public:
  QuadraticResampler(std::span<const double> x, std::span<const double> y);
  void clear() { sum_.fill(0.0); }  // start a resample
  // Point i of the set drawn (once per time it is drawn).
  void add(std::size_t i) {
    const std::array<double, 8>& t = terms_[i];
    for (std::size_t j = 0; j < 8; ++j) sum_[j] += t[j];
  }
  // c0 + c1 x + c2 x^2 of the points added since clear(); false for a singular design (fewer
  // than three distinct x: a pivot at most kSingularPivot of its diagonal element).
  bool fit(std::array<double, 3>& coeffs) const;

 private:
  double xm_ = 0.0, xs_ = 1e-300;
  // Per point: 1, u, u^2, u^3, u^4, y, y u, y u^2.
  std::vector<std::array<double, 8>> terms_;
  std::array<double, 8> sum_{};
};
// c0 + c1 x + c2 x^2 + ... (what PolyFit's operator() evaluates).
double polynomial_value(std::span<const double> coeffs, double x);

// Sample mean and standard deviation (n - 1 in the denominator; 0 for n = 1).
double mean(std::span<const double> v);
double sample_sd(const std::vector<double>& v);

}  // namespace quadwalk
