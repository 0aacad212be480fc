#include "stages/model/root_find.hpp"

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "stages/common/errors.hpp"

namespace quadwalk::model {

namespace {

double finite_or_inf(double v) {
  return std::isnan(v) ? std::numeric_limits<double>::infinity() : v;
}

// The residual, counting its evaluations. It keeps its last argument and value: KINSOL starts
// by evaluating the start value that solve_decreasing has just checked, and the answer it
// returns is the argument of its last evaluation, so each would otherwise be computed twice.
struct Counted {
  const std::function<double(double)>* f;
  int n = 0;
  bool has_last = false;
  double last_x = 0.0, last_f = 0.0;
  double operator()(double x) {
    if (has_last && x == last_x) return last_f;
    ++n;
    last_f = finite_or_inf((*f)(x));
    last_x = x;
    has_last = true;
    return last_f;
  }
};

// SUNDIALS 6 prints solver errors to stderr by default; the stage never prints, and the
// failure is reported through the return code (and then the Brent fallback) instead.
void silent_kin(int, const char*, const char*, char*, void*) {}

int kin_residual(N_Vector u, N_Vector fval, void* user) {
  auto* c = static_cast<Counted*>(user);
  const double v = (*c)(NV_Ith_S(u, 0));
  if (!std::isfinite(v)) return 1;  // recoverable: KINSOL's line search backs off
  NV_Ith_S(fval, 0) = v;
  return 0;
}

// RAII over the SUNDIALS objects of one KINSOL solve; every return code is checked.
class Kinsol {
 public:
  Kinsol() {
    if (SUNContext_Create(nullptr, &ctx_) != 0) fail("SUNContext_Create");
    u_ = N_VNew_Serial(1, ctx_);
    scale_ = N_VNew_Serial(1, ctx_);
    if (!u_ || !scale_) fail("N_VNew_Serial");
    N_VConst(1.0, scale_);
    A_ = SUNDenseMatrix(1, 1, ctx_);
    if (!A_) fail("SUNDenseMatrix");
    LS_ = SUNLinSol_Dense(u_, A_, ctx_);
    if (!LS_) fail("SUNLinSol_Dense");
    mem_ = KINCreate(ctx_);
    if (!mem_) fail("KINCreate");
  }
  ~Kinsol() {
    if (mem_) KINFree(&mem_);
    if (LS_) SUNLinSolFree(LS_);
    if (A_) SUNMatDestroy(A_);
    if (scale_) N_VDestroy(scale_);
    if (u_) N_VDestroy(u_);
    if (ctx_) SUNContext_Free(&ctx_);
  }
  Kinsol(const Kinsol&) = delete;
  Kinsol& operator=(const Kinsol&) = delete;

  // Returns KINSol's flag (>= 0 success) and leaves the answer in x.
  int solve(Counted& c, double& x, double ftol) {
    NV_Ith_S(u_, 0) = x;
    check(KINInit(mem_, kin_residual, u_), "KINInit");
    check(KINSetUserData(mem_, &c), "KINSetUserData");
    check(KINSetLinearSolver(mem_, LS_, A_), "KINSetLinearSolver");
    check(KINSetFuncNormTol(mem_, ftol), "KINSetFuncNormTol");
    check(KINSetScaledStepTol(mem_, 1e-15), "KINSetScaledStepTol");
    check(KINSetNumMaxIters(mem_, 60), "KINSetNumMaxIters");
    check(KINSetMaxSetupCalls(mem_, 1), "KINSetMaxSetupCalls");  // fresh Jacobian every step
    check(KINSetPrintLevel(mem_, 0), "KINSetPrintLevel");
    check(KINSetErrHandlerFn(mem_, silent_kin, nullptr), "KINSetErrHandlerFn");
    const int flag = KINSol(mem_, u_, KIN_LINESEARCH, scale_, scale_);
    x = NV_Ith_S(u_, 0);
    return flag;
  }

 private:
  [[noreturn]] static void fail(const char* what) {
    throw NumericsError("model", std::string("SUNDIALS setup failed: ") + what);
  }
  static void check(int flag, const char* what) {
    if (flag < 0) {
      throw NumericsError("model", std::string("KINSOL call failed: ") + what + " (flag " +
                                       std::to_string(flag) + ")");
    }
  }
  SUNContext ctx_ = nullptr;
  N_Vector u_ = nullptr;
  N_Vector scale_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver LS_ = nullptr;
  void* mem_ = nullptr;
};

}  // namespace

RootResult brent(const std::function<double(double)>& f, double a, double b, double ftol,
                 double xtol, const char* what) {
  Counted cf{&f};
  double fa = cf(a), fb = cf(b);
  RootResult r;
  if ((fa > 0) == (fb > 0)) {
    throw NumericsError("model", std::string(what) + ": root not bracketed");
  }
  if (std::abs(fa) < std::abs(fb)) {
    std::swap(a, b);
    std::swap(fa, fb);
  }
  double c = a, fc = fa, d = b - a;
  bool bisected = true;
  for (int it = 0; it < 200; ++it) {
    if (std::abs(fb) <= ftol || std::abs(b - a) <= xtol) {
      r.x = b;
      r.f = fb;
      r.evaluations = cf.n;
      return r;
    }
    double s;
    if (std::isfinite(fa) && std::isfinite(fc) && fa != fc && fb != fc) {
      s = a * fb * fc / ((fa - fb) * (fa - fc)) + b * fa * fc / ((fb - fa) * (fb - fc)) +
          c * fa * fb / ((fc - fa) * (fc - fb));
    } else if (std::isfinite(fa)) {
      s = b - fb * (b - a) / (fb - fa);
    } else {
      s = 0.5 * (a + b);
    }
    const double lo = std::min((3 * a + b) / 4, b), hi = std::max((3 * a + b) / 4, b);
    const bool bad = !(s > lo && s < hi) || !std::isfinite(s) ||
                     (bisected && std::abs(s - b) >= std::abs(b - c) / 2) ||
                     (!bisected && std::abs(s - b) >= std::abs(c - d) / 2);
    if (bad) {
      s = 0.5 * (a + b);
      bisected = true;
    } else {
      bisected = false;
    }
    const double fs = cf(s);
    d = c;
    c = b;
    fc = fb;
    if ((fa > 0) != (fs > 0)) {
      b = s;
      fb = fs;
    } else {
      a = s;
      fa = fs;
    }
    if (std::abs(fa) < std::abs(fb)) {
      std::swap(a, b);
      std::swap(fa, fb);
    }
  }
  throw NumericsError("model", std::string(what) + ": Brent search did not converge");
}

RootResult solve_decreasing(const std::function<double(double)>& f, double x0, double ftol,
                            const char* what) {
  Counted cf{&f};
  {
    const double f0 = cf(x0);
    if (std::isfinite(f0)) {
      Kinsol k;
      double x = x0;
      const int flag = k.solve(cf, x, ftol);
      if (flag >= 0) {
        const double fx = cf(x);
        if (std::isfinite(fx) && std::abs(fx) <= ftol) {
          RootResult r;
          r.x = x;
          r.f = fx;
          r.evaluations = cf.n;
          r.kinsol = true;
          return r;
        }
      }
    }
  }
  // Fallback: expand a bracket from x0 (f decreasing; non-finite counts as +inf), then Brent.
  double lo = x0, hi = x0, step = 1.0;
  double flo = cf(lo);
  double fhi = flo;
  for (int i = 0; i < 60 && !(flo > 0); ++i) {
    hi = lo;
    fhi = flo;
    lo -= step;
    step *= 2;
    flo = cf(lo);
  }
  step = 1.0;
  for (int i = 0; i < 60 && !(fhi < 0); ++i) {
    lo = hi;
    flo = fhi;
    hi += step;
    step *= 2;
    fhi = cf(hi);
  }
  if (!(flo > 0) || !(fhi < 0)) {
    throw NumericsError("model", std::string(what) + ": no bracket found");
  }
  RootResult r = brent(f, lo, hi, ftol, 1e-15 * (1.0 + std::abs(hi)), what);
  r.evaluations += cf.n;
  return r;
}

double golden_min(const std::function<double(double)>& f, double a, double b, double xtol) {
  const double gr = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - gr * (b - a), d = a + gr * (b - a);
  double fc = f(c), fd = f(d);
  while (std::abs(b - a) > xtol) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - gr * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + gr * (b - a);
      fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

}  // namespace quadwalk::model
