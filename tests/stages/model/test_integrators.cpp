// The paper's increments scheme against the continuous CVODE formulation, and the matched run.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <string>

#include "stages/model/model.hpp"
#include "stages/model/step_model.hpp"
#include "test_helpers.hpp"

namespace quadwalk::model {
namespace {

using testing::deg;
using testing::dog3;
using testing::input_at;

double amp(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *hi - *lo;
}

TEST(MatchedRun, MeanSpeedAndPeriodMatchTheInputs) {
  for (Integrator integ : {Integrator::increments, Integrator::cvode}) {
    ModelParams p;
    p.integrator = integ;
    for (Strategy s : {Strategy::immediate, Strategy::after_fore, Strategy::after_hind}) {
      p.strategy = s;
      const ModelInput in = input_at(dog3(), 24.8, 13.0, 0.25);
      const ModelOutput o = run_model(in, p);
      EXPECT_NEAR(o.V_model_mps / in.V_mps - 1.0, 0.0, 2e-9) << to_string(integ);
      EXPECT_NEAR(o.T_model_s / in.T_s - 1.0, 0.0, 2e-9);
      EXPECT_NEAR(o.theta_hind_rad, deg(24.8), 1e-12);  // Eq. 2 inverted by input_at
      EXPECT_TRUE(o.energy_kinsol) << "KINSOL's Newton answer accepted, no Brent fallback";
      std::cout << "[report] energy root find " << to_string(integ) << " " << to_string(s) << ": "
                << o.energy_evaluations << " residual evaluations\n";
    }
  }
}

TEST(MatchedRun, SeriesVelocitiesAreTheDerivativesOfThePositions) {
  // The time table of the increments scheme must make x(t), z(t) move at the speed the energy
  // equation gives; central differences of the sampled positions check it.
  ModelParams p;
  p.sample_rate_hz = 20000;
  const ModelOutput o = run_model(input_at(dog3(), 24.8, 13.0, 0.25), p);
  const auto& s = o.series;
  double worst = 0;
  for (std::size_t i = 1; i + 1 < s.t_s.size(); ++i) {
    const double ts = s.t_s[i];
    bool near_contact = false;
    for (const auto& c : o.contacts) near_contact |= std::abs(ts - c.t_s) < 3e-4;
    if (near_contact || std::abs(ts - o.T_model_s) < 3e-4) continue;
    const double dt = s.t_s[i + 1] - s.t_s[i - 1];
    worst = std::max(worst, std::abs((s.x_m[i + 1] - s.x_m[i - 1]) / dt - s.vx_mps[i]));
    worst = std::max(worst, std::abs((s.z_m[i + 1] - s.z_m[i - 1]) / dt - s.vz_mps[i]));
  }
  EXPECT_LT(worst, 2e-3);  // m/s, against speeds near 1 m/s
  // Energy constant between contacts for immediate recovery.
  for (std::size_t i = 0; i < s.t_s.size(); ++i) {
    EXPECT_NEAR(s.Ep_J[i] + s.Ek_J[i] + s.Erot_J[i], o.E_total_J, 1e-9 * o.E_total_J);
  }
}

TEST(Integrators, IncrementsAndCvodeAgree) {
  for (double fr : {0.1, 0.25, 0.5}) {
    for (double ph : {0.0, 5.0, 13.0, 25.0, 40.0}) {
      ModelParams pi, pc;
      pc.integrator = Integrator::cvode;
      const ModelInput in = input_at(dog3(), 24.8, ph, fr);
      const ModelOutput a = run_model(in, pi);
      const ModelOutput b = run_model(in, pc);
      // Ep amplitude of each integrator's own series (same uniform time base).
      const double ea = amp(a.series.Ep_J), eb = amp(b.series.Ep_J);
      EXPECT_NEAR(ea / eb - 1.0, 0.0, 0.005) << "Fr " << fr << " phase " << ph;
      for (std::size_t k = 0; k < a.contacts.size(); ++k) {
        EXPECT_NEAR(a.contacts[k].t_s, b.contacts[k].t_s, 0.005 * in.T_s);
      }
      EXPECT_NEAR(a.E_total_J / b.E_total_J - 1.0, 0.0, 1e-4);
      EXPECT_NEAR(a.dE_step_J / b.dE_step_J - 1.0, 0.0, 1e-3);
      // CVODE's rootfinding finds the analytic fore-contact angle.
      if (ph > 0) {
        EXPECT_NEAR(b.segments[0].theta_end_rad, b.geometry.theta_contact_rad, 1e-8);
      }
      if (fr == 0.25 && ph == 13.0) {
        std::cout << "[report] increments vs cvode (Fr 0.25, phase 13%): E " << a.E_total_J << " / "
                  << b.E_total_J << " J, fore contact t " << a.contacts[1].t_s << " / "
                  << b.contacts[1].t_s << " s, Ep amp " << ea << " / " << eb << " J\n";
      }
    }
  }
}

TEST(Integrators, IncrementsConvergeAtSecondOrder) {
  const ModelInput in = input_at(dog3(), 24.8, 13.0, 0.25);
  ModelParams pc;
  pc.integrator = Integrator::cvode;
  const double Eref = run_model(in, pc).E_total_J;
  double prev = 0;
  for (int n : {125, 250, 500}) {
    ModelParams p;
    p.increments_per_theta = n;
    const double err = std::abs(run_model(in, p).E_total_J - Eref);
    if (prev > 0) {
      EXPECT_NEAR(prev / err, 4.0, 0.6) << n;  // halving the increment: 1/4 the error
    }
    prev = err;
  }
}

TEST(Strategies, EnergyLevelsFollowTheRecoveryPoint) {
  const Morphology m = dog3();
  const StepModel sm(m, deg(24.8), 13.0, ModelParams{});
  const double E0 = 120.0;
  const StepLevels im = sm.levels(E0, Strategy::immediate);
  const StepLevels af = sm.levels(E0, Strategy::after_fore);
  const StepLevels ah = sm.levels(E0, Strategy::after_hind);
  EXPECT_DOUBLE_EQ(im.E_seg[0], E0);
  EXPECT_DOUBLE_EQ(im.E_seg[1], E0);
  // after_fore: the hind loss is carried until the fore contact.
  EXPECT_DOUBLE_EQ(af.E_seg[1], E0);
  EXPECT_DOUBLE_EQ(af.E_seg[0], E0 - af.dE_hind_J);
  EXPECT_DOUBLE_EQ(af.dE_hind_J, im.dE_hind_J);
  EXPECT_LT(af.dE_fore_J, im.dE_fore_J);
  // after_hind: the fore loss is carried until the next hind contact.
  EXPECT_DOUBLE_EQ(ah.E_seg[0], E0);
  EXPECT_DOUBLE_EQ(ah.E_seg[1], E0 - ah.dE_fore_J);
  EXPECT_LT(ah.dE_hind_J, im.dE_hind_J);
}

TEST(StepModelExtremes, MinimumIsTheExtremesMinimum) {
  const StepModel sm(dog3(), deg(24.8), 13.0, ModelParams{});
  for (int k = 0; k < 2; ++k) {
    auto z = [](const LinkageState& s) { return s.com_m.y(); };
    const auto ex = sm.extremes(k, z);
    const auto mn = sm.minimum(k, z);
    EXPECT_EQ(mn[0], ex[0]);
    EXPECT_EQ(mn[1], ex[1]);
    // The refined minimum is no higher than any scan node's (the scan brackets it).
    for (const LinkageState& s : sm.scan(k)) EXPECT_LE(mn[0], s.com_m.y());
  }
}

// The default scan (64 points per segment) only has to bracket each extremum for the
// golden-section search: it finds the extrema a scan of 4000 points finds, for the COM height,
// a_z and the kinetic energy, over hind angles 10-35 deg, phases 0-40 % and two fore legs.
TEST(StepModelExtremes, TheDefaultScanFindsWhatADenseScanFinds) {
  ModelParams dense;
  dense.scan_points = 4000;
  ASSERT_EQ(ModelParams{}.scan_points, 64);
  for (const double fore_m : {0.47, 0.52}) {
    Morphology m = dog3();
    m.forelimb_m = fore_m;
    for (const double theta_deg : {10.0, 24.8, 35.0}) {
      for (const double phase : {0.0, 5.0, 13.0, 25.0, 40.0}) {
        const StepModel a(m, deg(theta_deg), phase, ModelParams{});
        const StepModel b(m, deg(theta_deg), phase, dense);
        const ModelInput in = input_at(m, theta_deg, phase, 0.25);
        const double E = a.solve_energy(0.5 * in.T_s, Strategy::immediate);
        const std::string where = "fore " + std::to_string(fore_m) + " m, theta " +
                                  std::to_string(theta_deg) + ", phase " + std::to_string(phase);
        for (int k = 0; k < 2; ++k) {
          auto z = [](const LinkageState& s) { return s.com_m.y(); };
          auto az = [&](const LinkageState& s) { return a.az(s, E); };
          auto ek = [&](const LinkageState& s) { return s.dcom.squaredNorm() * a.thetadot2(s, E); };
          const std::array<std::array<double, 4>, 3> got{a.extremes(k, z), a.extremes(k, az),
                                                         a.extremes(k, ek)};
          const std::array<std::array<double, 4>, 3> want{b.extremes(k, z), b.extremes(k, az),
                                                          b.extremes(k, ek)};
          for (std::size_t f = 0; f < got.size(); ++f) {
            for (const std::size_t v : {0u, 2u}) {
              EXPECT_NEAR(got[f][v], want[f][v], 1e-12 * (1.0 + std::abs(want[f][v])))
                  << where << ", segment " << k << ", function " << f;
              EXPECT_NEAR(got[f][v + 1], want[f][v + 1], 1e-6)
                  << where << ", segment " << k << ", function " << f << ": its angle";
            }
          }
        }
      }
    }
  }
}

TEST(PhaseInput, TimingPhaseIsMetByTheModel) {
  ModelParams p;
  p.phase_input = PhaseInput::timing;
  const ModelOutput o = run_model(input_at(dog3(), 24.8, 13.0, 0.25), p);
  EXPECT_NEAR(o.phase_time_pct, 13.0, 1e-6);
  EXPECT_GT(o.phase_geom_pct, 13.0);  // the fore contact comes early in time (see Eq1vsEq3)
}

}  // namespace
}  // namespace quadwalk::model
