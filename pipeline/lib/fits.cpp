#include "pipeline/lib/fits.hpp"

#include <algorithm>
#include <array>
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

namespace {

// The fit with m coefficients (degree m - 1), m a constant so that its small loops unroll.
template <int m>
std::optional<PolyFit> fit_with(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n != y.size() || n < static_cast<std::size_t>(m)) return std::nullopt;
  // Centre and scale x to u = (x - xm) / xs in [-1, 1]. In u the normal equations of a fit of
  // low degree are well conditioned (for points spread over the range, about as well as the
  // design itself is in x), so they are solved directly: a fit is then a few dozen operations,
  // which is what lets Fig. 4's bootstrap refit 1,000 resamples per dog and quantity cheaply.
  const double xm = mean(x);
  double xs = 1e-300;
  for (double v : x) xs = std::max(xs, std::abs(v - xm));
  auto powers = [&](double xi, std::array<double, m>& phi) {
    const double u = (xi - xm) / xs;
    double p = 1.0;
    for (int d = 0; d < m; ++d, p *= u) phi[static_cast<std::size_t>(d)] = p;
  };
  // G b = r with G = sum phi phi^T and r = sum y phi, phi = (1, u, ..., u^degree).
  std::array<std::array<double, m>, m> G{};
  std::array<double, m> r{}, phi{};
  for (std::size_t i = 0; i < n; ++i) {
    powers(x[i], phi);
    for (int j = 0; j < m; ++j) {
      r[j] += y[i] * phi[j];
      for (int k = 0; k <= j; ++k) G[j][k] += phi[j] * phi[k];
    }
  }
  // Cholesky, G = L L^T in G's lower triangle. A pivot not clearly above zero, relative to its
  // diagonal, means fewer distinct x than coefficients: a singular design, no fit.
  for (int j = 0; j < m; ++j) {
    const double diagonal = G[j][j];
    for (int k = 0; k < j; ++k) G[j][j] -= G[j][k] * G[j][k];
    if (!(G[j][j] > kSingularPivot * diagonal)) return std::nullopt;
    G[j][j] = std::sqrt(G[j][j]);
    for (int i = j + 1; i < m; ++i) {
      for (int k = 0; k < j; ++k) G[i][j] -= G[i][k] * G[j][k];
      G[i][j] /= G[j][j];
    }
  }
  std::array<double, m> b{};  // in powers of u: L z = r, then L^T b = z
  for (int j = 0; j < m; ++j) {
    b[j] = r[j];
    for (int k = 0; k < j; ++k) b[j] -= G[j][k] * b[k];
    b[j] /= G[j][j];
  }
  for (int j = m - 1; j >= 0; --j) {
    for (int k = j + 1; k < m; ++k) b[j] -= G[k][j] * b[k];
    b[j] /= G[j][j];
  }
  PolyFit fit;
  fit.n = static_cast<int>(n);
  // Expand sum_d b_d ((x - xm) / xs)^d into powers of x (binomial theorem): the term of b_d in
  // x^k is b_d / xs^d C(d, k) (-xm)^(d - k).
  fit.coeffs.assign(static_cast<std::size_t>(m), 0.0);
  double xs_d = 1.0;  // xs^d
  for (int d = 0; d < m; ++d, xs_d *= xs) {
    double binom = 1.0, xm_power = 1.0;  // C(d, k), (-xm)^(d - k), k from d down to 0
    for (int k = d; k >= 0; --k) {
      fit.coeffs[static_cast<std::size_t>(k)] += b[d] / xs_d * binom * xm_power;
      binom = binom * k / (d - k + 1);
      xm_power *= -xm;
    }
  }
  const double ym = mean(y);
  double ss_res = 0.0, ss_tot = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    powers(x[i], phi);
    double f = 0.0;
    for (int d = 0; d < m; ++d) f += b[d] * phi[d];
    ss_res += (y[i] - f) * (y[i] - f);
    ss_tot += (y[i] - ym) * (y[i] - ym);
  }
  fit.r2 = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : 1.0;
  return fit;
}

}  // namespace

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
