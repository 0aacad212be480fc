#pragma once
// Scalar root finding for the model's energy and phase solves: SUNDIALS KINSOL (Newton with a
// line search) first, a bracketed Brent search when KINSOL fails (docs/stages/model.md).

#include <functional>

namespace quadwalk::model {

struct RootResult {
  double x = 0;
  double f = 0;         // residual at x
  int evaluations = 0;  // residual evaluations, both methods
  bool kinsol = false;  // true when KINSOL's answer was accepted
};

// Solves f(x) = 0 to |f| <= ftol for f decreasing in x. f may return +inf or NaN where it is
// undefined, which must only happen below the root (e.g. energy too low to pass the top).
// Throws NumericsError("model", ...) naming `what` when no root is found.
RootResult solve_decreasing(const std::function<double(double)>& f, double x0, double ftol,
                            const char* what);

// Brent's method on a bracket [a, b] with f(a) and f(b) of opposite signs (non-finite values
// count as +inf). Stops at |f| <= ftol or when the bracket is below xtol.
RootResult brent(const std::function<double(double)>& f, double a, double b, double ftol,
                 double xtol, const char* what);

// Golden-section search for the minimum of f on [a, b].
double golden_min(const std::function<double(double)>& f, double a, double b, double xtol);

}  // namespace quadwalk::model
