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

// Fit of degree `degree`; nullopt with fewer than degree + 1 points or a
// singular design (all x equal).
std::optional<PolyFit> fit_polynomial(const std::vector<double>& x, const std::vector<double>& y,
                                      int degree);

// Sample mean and standard deviation (n - 1 in the denominator; 0 for n = 1).
double mean(const std::vector<double>& v);
double sample_sd(const std::vector<double>& v);

}  // namespace quadwalk
