#include "pipeline/lib/fits.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace quadwalk {

double polynomial_value(std::span<const double> coeffs, double x) {
  double y = 0.0, p = 1.0;
  for (double c : coeffs) {
    y += c * p;
    p *= x;
  }
  return y;
}

double PolyFit::operator()(double x) const {
  return polynomial_value(coeffs, x);
}

namespace {

// The least-squares fit with m coefficients (degree m - 1), m a constant so that its small
// loops unroll, in the centred and scaled abscissa u = (x - xm) / xs: b in powers of u.
template <int m>
struct FitInU {
  std::array<double, m> b{};
  double xm = 0.0, xs = 1.0;
  std::array<double, m> phi(double x) const {  // (1, u, ..., u^(m - 1))
    std::array<double, m> p{};
    const double u = (x - xm) / xs;
    double power = 1.0;
    for (int d = 0; d < m; ++d, power *= u) p[static_cast<std::size_t>(d)] = power;
    return p;
  }
};

// Solves G b = r for symmetric positive definite G (its lower triangle used, and overwritten)
// by Cholesky, G = L L^T. A pivot not clearly above zero, relative to its diagonal element,
// means fewer distinct x than coefficients: a singular design, false.
template <int m>
bool cholesky_solve(std::array<std::array<double, m>, m>& G, const std::array<double, m>& r,
                    std::array<double, m>& b) {
  for (int j = 0; j < m; ++j) {
    const double diagonal = G[j][j];
    for (int k = 0; k < j; ++k) G[j][j] -= G[j][k] * G[j][k];
    if (!(G[j][j] > kSingularPivot * diagonal)) return false;
    G[j][j] = std::sqrt(G[j][j]);
    for (int i = j + 1; i < m; ++i) {
      for (int k = 0; k < j; ++k) G[i][j] -= G[i][k] * G[j][k];
      G[i][j] /= G[j][j];
    }
  }
  for (int j = 0; j < m; ++j) {  // L z = r, then L^T b = z
    b[j] = r[j];
    for (int k = 0; k < j; ++k) b[j] -= G[j][k] * b[k];
    b[j] /= G[j][j];
  }
  for (int j = m - 1; j >= 0; --j) {
    for (int k = j + 1; k < m; ++k) b[j] -= G[k][j] * b[k];
    b[j] /= G[j][j];
  }
  return true;
}

// False for fewer points than coefficients or a singular design.
template <int m>
bool solve_in_u(std::span<const double> x, std::span<const double> y, FitInU<m>& f) {
  const std::size_t n = x.size();
  if (n != y.size() || n < static_cast<std::size_t>(m)) return false;
  // In u in [-1, 1] the normal equations of a fit of low degree are well conditioned (for
  // points spread over the range, about as well as the design itself is in x), so they are
  // solved directly: a fit is a few dozen operations.
  f.xm = mean(x);
  f.xs = 1e-300;
  for (double v : x) f.xs = std::max(f.xs, std::abs(v - f.xm));
  // G b = r with G = sum phi phi^T and r = sum y phi.
  std::array<std::array<double, m>, m> G{};
  std::array<double, m> r{};
  for (std::size_t i = 0; i < n; ++i) {
    const std::array<double, m> phi = f.phi(x[i]);
    for (int j = 0; j < m; ++j) {
      r[j] += y[i] * phi[j];
      for (int k = 0; k <= j; ++k) G[j][k] += phi[j] * phi[k];
    }
  }
  return cholesky_solve<m>(G, r, f.b);
}

// sum_d b_d ((x - xm) / xs)^d in powers of x (binomial theorem): the term of b_d in x^k is
// b_d / xs^d C(d, k) (-xm)^(d - k).
template <int m>
void coefficients_in_x(const FitInU<m>& f, std::span<double> coeffs) {
  std::fill(coeffs.begin(), coeffs.end(), 0.0);
  double xs_d = 1.0;  // xs^d
  for (int d = 0; d < m; ++d, xs_d *= f.xs) {
    double binom = 1.0, xm_power = 1.0;  // C(d, k), (-xm)^(d - k), k from d down to 0
    for (int k = d; k >= 0; --k) {
      coeffs[static_cast<std::size_t>(k)] += f.b[d] / xs_d * binom * xm_power;
      binom = binom * k / (d - k + 1);
      xm_power *= -f.xm;
    }
  }
}

template <int m>
std::optional<PolyFit> fit_with(const std::vector<double>& x, const std::vector<double>& y) {
  FitInU<m> f;
  if (!solve_in_u<m>(x, y, f)) return std::nullopt;
  PolyFit fit;
  fit.n = static_cast<int>(x.size());
  fit.coeffs.resize(static_cast<std::size_t>(m));
  coefficients_in_x<m>(f, fit.coeffs);
  const double ym = mean(y);
  double ss_res = 0.0, ss_tot = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::array<double, m> phi = f.phi(x[i]);
    double v = 0.0;
    for (int d = 0; d < m; ++d) v += f.b[d] * phi[d];
    ss_res += (y[i] - v) * (y[i] - v);
    ss_tot += (y[i] - ym) * (y[i] - ym);
  }
  fit.r2 = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : 1.0;
  return fit;
}

}  // namespace

QuadraticResampler::QuadraticResampler(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size())
    throw std::invalid_argument("QuadraticResampler: x and y differ in size");
  xm_ = mean(x);
  for (double v : x) xs_ = std::max(xs_, std::abs(v - xm_));
  terms_.reserve(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double u = (x[i] - xm_) / xs_, u2 = u * u;
    terms_.push_back({1.0, u, u2, u2 * u, u2 * u2, y[i], y[i] * u, y[i] * u2});
  }
}

bool QuadraticResampler::fit(std::array<double, 3>& coeffs) const {
  // The normal equations of (1, u, u^2): G[j][k] = sum u^(j + k), r[j] = sum y u^j.
  std::array<std::array<double, 3>, 3> G{};
  for (int j = 0; j < 3; ++j) {
    for (int k = 0; k <= j; ++k) G[j][k] = sum_[static_cast<std::size_t>(j + k)];
  }
  const std::array<double, 3> r = {sum_[5], sum_[6], sum_[7]};
  FitInU<3> f;
  f.xm = xm_;
  f.xs = xs_;
  if (!cholesky_solve<3>(G, r, f.b)) return false;
  coefficients_in_x<3>(f, coeffs);
  return true;
}

std::optional<PolyFit> fit_polynomial(const std::vector<double>& x, const std::vector<double>& y,
                                      int degree) {
  static_assert(kMaxFitDegree == 3, "one case per degree below");
  switch (degree) {
    case 0:
      return fit_with<1>(x, y);
    case 1:
      return fit_with<2>(x, y);
    case 2:
      return fit_with<3>(x, y);
    case 3:
      return fit_with<4>(x, y);
    default:
      return std::nullopt;
  }
}

double mean(std::span<const double> v) {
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
