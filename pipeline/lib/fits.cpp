#include "pipeline/lib/fits.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace quadwalk {

double PolyFit::operator()(double x) const {
  double y = 0.0, p = 1.0;
  for (double c : coeffs) {
    y += c * p;
    p *= x;
  }
  return y;
}

std::optional<PolyFit> fit_polynomial(const std::vector<double>& x, const std::vector<double>& y,
                                      int degree) {
  const auto n = static_cast<Eigen::Index>(x.size());
  if (n != static_cast<Eigen::Index>(y.size()) || n < degree + 1) return std::nullopt;
  // Centre and scale x so the normal equations stay well conditioned, then
  // expand the coefficients back to powers of x.
  Eigen::VectorXd xv = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
  Eigen::VectorXd yv = Eigen::Map<const Eigen::VectorXd>(y.data(), n);
  const double xm = xv.mean();
  const double xs = std::max((xv.array() - xm).abs().maxCoeff(), 1e-300);
  Eigen::MatrixXd A(n, degree + 1);
  for (Eigen::Index i = 0; i < n; ++i) {
    double p = 1.0;
    const double u = (xv(i) - xm) / xs;
    for (int d = 0; d <= degree; ++d) {
      A(i, d) = p;
      p *= u;
    }
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  if (qr.rank() < degree + 1) return std::nullopt;
  const Eigen::VectorXd b = qr.solve(yv);  // in powers of u = (x - xm) / xs
  // Expand sum_d b_d ((x - xm)/xs)^d into powers of x (binomial theorem).
  std::vector<double> c(static_cast<std::size_t>(degree + 1), 0.0);
  for (int d = 0; d <= degree; ++d) {
    double binom = 1.0;
    for (int k = 0; k <= d; ++k) {
      // term: b_d / xs^d * C(d, k) x^k (-xm)^(d-k)
      c[static_cast<std::size_t>(k)] += b(d) / std::pow(xs, d) * binom * std::pow(-xm, d - k);
      binom = binom * (d - k) / (k + 1);
    }
  }
  PolyFit fit;
  fit.coeffs = c;
  fit.n = static_cast<int>(n);
  const Eigen::VectorXd res = yv - A * b;
  const double ss_tot = (yv.array() - yv.mean()).square().sum();
  fit.r2 = ss_tot > 0.0 ? 1.0 - res.squaredNorm() / ss_tot : 1.0;
  return fit;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? std::nan("") : s / static_cast<double>(v.size());
}

double sample_sd(const std::vector<double>& v) {
  if (v.size() < 2) return v.empty() ? std::nan("") : 0.0;
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace quadwalk
