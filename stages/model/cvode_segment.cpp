#include "stages/model/cvode_segment.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <string>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"

namespace quadwalk::model {

namespace {

struct Problem {
  const Morphology* m;
  const CvodeSegmentSpec* spec;
};

int rhs(sunrealtype, N_Vector y, N_Vector ydot, void* user) {
  const auto& P = *static_cast<Problem*>(user);
  try {
    const LinkageState s =
        eval_linkage(*P.m, P.spec->hind_foot_m, P.spec->fore_foot_m, NV_Ith_S(y, 0));
    const double K = P.spec->E_J - P.m->mass_kg * g_mps2 * s.com_m.y();
    const double M = P.m->mass_kg * s.dcom.squaredNorm() + P.spec->I_kgm2 * s.dbeta * s.dbeta;
    if (!(K > 0.0)) return 1;  // recoverable: CVODE retries with a smaller step
    NV_Ith_S(ydot, 0) = std::sqrt(2.0 * K / M);
    return 0;
  } catch (const NumericsError&) {
    return 1;
  }
}

int root(sunrealtype, N_Vector y, sunrealtype* gout, void* user) {
  const auto& P = *static_cast<Problem*>(user);
  const double th = NV_Ith_S(y, 0);
  if (P.spec->end == SegmentEnd::hind_contact) {
    gout[0] = th - P.spec->end_angle_rad;
    return 0;
  }
  try {
    gout[0] = eval_linkage(*P.m, P.spec->hind_foot_m, P.spec->fore_foot_m, th).phi_rad() -
              P.spec->end_angle_rad;
  } catch (const NumericsError&) {
    return -1;
  }
  return 0;
}

void silent_cv(int, const char*, const char*, char*, void*) {}

void check(int flag, const char* what) {
  if (flag < 0) {
    throw NumericsError("model", std::string("CVODE call failed: ") + what + " (flag " +
                                     std::to_string(flag) + ")");
  }
}

class Cvode {
 public:
  Cvode() {
    if (SUNContext_Create(nullptr, &ctx_) != 0) fail("SUNContext_Create");
    y_ = N_VNew_Serial(1, ctx_);
    if (!y_) fail("N_VNew_Serial");
    A_ = SUNDenseMatrix(1, 1, ctx_);
    if (!A_) fail("SUNDenseMatrix");
    LS_ = SUNLinSol_Dense(y_, A_, ctx_);
    if (!LS_) fail("SUNLinSol_Dense");
    mem_ = CVodeCreate(CV_ADAMS, ctx_);
    if (!mem_) fail("CVodeCreate");
  }
  ~Cvode() {
    if (mem_) CVodeFree(&mem_);
    if (LS_) SUNLinSolFree(LS_);
    if (A_) SUNMatDestroy(A_);
    if (y_) N_VDestroy(y_);
    if (ctx_) SUNContext_Free(&ctx_);
  }
  Cvode(const Cvode&) = delete;
  Cvode& operator=(const Cvode&) = delete;
  void* mem() { return mem_; }
  N_Vector y() { return y_; }
  SUNMatrix A() { return A_; }
  SUNLinearSolver LS() { return LS_; }

 private:
  [[noreturn]] static void fail(const char* what) {
    throw NumericsError("model", std::string("SUNDIALS setup failed: ") + what);
  }
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver LS_ = nullptr;
  void* mem_ = nullptr;
};

}  // namespace

CvodeSegmentResult cvode_segment(const Morphology& m, const CvodeSegmentSpec& spec) {
  CvodeSegmentResult out;
  Problem P{&m, &spec};
  Cvode cv;
  NV_Ith_S(cv.y(), 0) = spec.theta_begin_rad;
  void* mem = cv.mem();
  check(CVodeInit(mem, rhs, 0.0, cv.y()), "CVodeInit");
  check(CVodeSetErrHandlerFn(mem, silent_cv, nullptr), "CVodeSetErrHandlerFn");
  check(CVodeSStolerances(mem, spec.rtol, spec.atol_rad), "CVodeSStolerances");
  check(CVodeSetUserData(mem, &P), "CVodeSetUserData");
  check(CVodeSetLinearSolver(mem, cv.LS(), cv.A()), "CVodeSetLinearSolver");
  check(CVodeSetMaxNumSteps(mem, 200000), "CVodeSetMaxNumSteps");
  check(CVodeRootInit(mem, 1, root), "CVodeRootInit");
  int dir = 1;
  check(CVodeSetRootDirection(mem, &dir), "CVodeSetRootDirection");
  // A stance segment of a walking stride lasts well under a minute; no root by then means the
  // energy barely clears the top of the path.
  const double t_limit = 60.0;
  check(CVodeSetStopTime(mem, t_limit), "CVodeSetStopTime");
  if (spec.record) {
    out.t_s.push_back(0.0);
    out.theta_rad.push_back(spec.theta_begin_rad);
  }
  double t = 0.0;
  for (;;) {
    const int flag = CVode(mem, t_limit, cv.y(), &t, CV_ONE_STEP);
    if (flag == CV_ROOT_RETURN) {
      out.reached = true;
      out.duration_s = t;
      out.theta_end_rad = NV_Ith_S(cv.y(), 0);
      if (spec.record) {
        if (t > out.t_s.back()) {
          out.t_s.push_back(t);
          out.theta_rad.push_back(out.theta_end_rad);
        } else {
          out.theta_rad.back() = out.theta_end_rad;
        }
      }
      break;
    }
    if (flag == CV_TSTOP_RETURN) break;
    check(flag, "CVode");
    if (spec.record) {
      out.t_s.push_back(t);
      out.theta_rad.push_back(NV_Ith_S(cv.y(), 0));
    }
  }
  long nst = 0;
  check(CVodeGetNumSteps(mem, &nst), "CVodeGetNumSteps");
  out.steps = nst;
  return out;
}

}  // namespace quadwalk::model
