// Closed-form check of the single-step integration: a GRF made from a known
// periodic COM trajectory must integrate back to that trajectory.
//   z(t)  = Az sin(w t + phi)            vz = Az w cos(w t + phi)
//   vx(t) = V + Av cos(w t)              ax = -Av w sin(w t)
//   Fz = m (az + g),  Fx = m ax,  w = 2 pi / step
#include <gtest/gtest.h>

#include <cmath>

#include "stages/com/com.hpp"
#include "stages/common/constants.hpp"

using namespace quadwalk;

namespace {

struct Truth {
  double m = 21.7, V = 1.1, Az = 0.012, Av = 0.06, phi = 0.7, step = 0.42;
  double w() const { return 2 * pi / step; }
  double z(double t) const { return Az * std::sin(w() * t + phi); }
  double vz(double t) const { return Az * w() * std::cos(w() * t + phi); }
  double az(double t) const { return -Az * w() * w() * std::sin(w() * t + phi); }
  double vx(double t) const { return V + Av * std::cos(w() * t); }
  double ax(double t) const { return -Av * w() * std::sin(w() * t); }
};

ComInput make_input(const Truth& tr, int direction, double fx_bias_N = 0.0) {
  ComInput in;
  in.force_rate_hz = 1000.0;
  in.force_t0_s = 0.0;
  const int n = 1500;
  in.force_N.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    const double t = i / in.force_rate_hz;
    in.force_N(i, 0) = direction * (tr.m * tr.ax(t) + fx_bias_N);
    in.force_N(i, 1) = 0.0;
    in.force_N(i, 2) = tr.m * (tr.az(t) + g_mps2);
  }
  in.direction = direction;
  in.H1_s = 0.3537;  // deliberately between force samples
  in.H2_s = in.H1_s + tr.step;
  in.V_mps = tr.V;
  in.mass_kg = tr.m;
  return in;
}

void expect_trajectory(const Truth& tr, const ComInput& in, const ComOutput& out) {
  ASSERT_EQ(out.t_s.size(), 2u * static_cast<std::size_t>(out.step_samples));
  double ex = 0, ez = 0, evz = 0;
  for (std::size_t k = 0; k < out.t_s.size(); ++k) {
    const double t = in.H1_s + out.t_s[k];
    ex = std::max(ex, std::abs(out.vx_mps[k] - tr.vx(t)));
    evz = std::max(evz, std::abs(out.vz_mps[k] - tr.vz(t)));
    ez = std::max(ez, std::abs(out.z_m[k] - tr.z(t)));  // true z has zero mean
  }
  EXPECT_LT(ex, 1e-3 * tr.Av);
  EXPECT_LT(evz, 1e-3 * tr.Az * tr.w());
  EXPECT_LT(ez, 1e-3 * tr.Az);
}

}  // namespace

TEST(ComClosedForm, RecoversHeightAndVelocities) {
  const Truth tr;
  const ComInput in = make_input(tr, +1);
  const ComOutput out = run_com(in, ComParams{});
  expect_trajectory(tr, in, out);
  EXPECT_NEAR(out.plate_mass_kg, tr.m, 1e-6 * tr.m);
  EXPECT_NEAR(out.dvx_resid_mps, 0.0, 1e-6);
  EXPECT_NEAR(out.dvz_resid_mps, 0.0, 1e-6);
  EXPECT_FALSE(out.drift_flag);
  EXPECT_NEAR(out.t_s.back() + out.dt_s, 2 * tr.step, 1e-12);
}

TEST(ComClosedForm, WalkingTowardsMinusX) {
  const Truth tr;
  const ComInput in = make_input(tr, -1);
  expect_trajectory(tr, in, run_com(in, ComParams{}));
}

TEST(ComClosedForm, NetImpulseIsRemovedAndReported) {
  // A constant 6 N forward bias: dv = F/m * step = 0.116 m/s, above the
  // default 0.1 m/s limit.
  const Truth tr;
  const ComInput in = make_input(tr, +1, 6.0);
  const ComOutput out = run_com(in, ComParams{});
  EXPECT_NEAR(out.dvx_resid_mps, 6.0 / tr.m * tr.step, 1e-6);
  EXPECT_TRUE(out.drift_flag);
  ComParams loose;
  loose.drift_limit_mps = 0.2;
  EXPECT_FALSE(run_com(in, loose).drift_flag);
  expect_trajectory(tr, in, out);
}
