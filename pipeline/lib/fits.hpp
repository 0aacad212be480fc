#pragma once
// Least-squares polynomial fits for the summaries (Fig. 4's quadratics).

#include <optional>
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

// Sample mean and standard deviation (n - 1 in the denominator; 0 for n = 1).
double mean(const std::vector<double>& v);
double sample_sd(const std::vector<double>& v);

}  // namespace quadwalk
