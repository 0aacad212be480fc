// Checks against the paper's numbers and statements (Results; Model construction; Collision
// discussion). Values are printed with [report] for docs/stages/model.md.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

#include "stages/common/constants.hpp"
#include "stages/model/limit.hpp"
#include "stages/model/model.hpp"
#include "stages/model/sweep.hpp"
#include "test_helpers.hpp"

namespace quadwalk::model {
namespace {

using testing::deg;
using testing::dog3;
using testing::input_at;

// ---- walking limit ------------------------------------------------------------------------

TEST(PaperWalkingLimit, Dog3MediumTrialAndPhases) {
  // Results: theta_hind 24.8 deg, phase 13.0%: Fr 0.84; phase 0% or 50%: 0.76; 25%: 0.84.
  const std::map<double, double> paper{{13.0, 0.84}, {0.0, 0.76}, {50.0, 0.76}, {25.0, 0.84}};
  for (const auto& [ph, fr] : paper) {
    const WalkingLimit w = walking_limit(dog3(), deg(24.8), ph, ModelParams{});
    std::cout << "[report] walking limit phase " << ph << "%: Fr " << w.froude_limit << " (paper "
              << fr << "), V " << w.V_mps << " m/s, at theta " << w.theta_hind_at_rad * 180 / pi
              << " deg, segment " << w.segment << (w.at_contact ? " (at a contact)" : "") << "\n";
    EXPECT_NEAR(w.froude_limit, fr, 0.02) << "phase " << ph;
  }
}

TEST(PaperWalkingLimit, CvodeGivesTheSameLimit) {
  ModelParams p;
  p.integrator = Integrator::cvode;
  EXPECT_NEAR(froude_limit(dog3(), deg(24.8), 13.0, p), froude_limit(dog3(), deg(24.8), 13.0),
              1e-4);
}

TEST(PaperWalkingLimit, MatchedRunsEitherSideOfTheLimit) {
  const WalkingLimit w = walking_limit(dog3(), deg(24.8), 13.0, ModelParams{});
  const ModelOutput below = run_model(input_at(dog3(), 24.8, 13.0, 0.99 * w.froude_limit), {});
  const ModelOutput above = run_model(input_at(dog3(), 24.8, 13.0, 1.01 * w.froude_limit), {});
  EXPECT_GT(below.az_min_mps2, -g_mps2);
  EXPECT_LT(above.az_min_mps2, -g_mps2);
}

TEST(PaperWalkingLimit, InPhaseEqualLegsIsThePointMassPendulum) {
  // Equal legs at phase 0: the COM rides an arc of radius L, a_z = -v^2 cos(th)/L - g sin^2(th),
  // lowest at the ends, reaching -g when v_end^2 = g L cos(theta_hind). With
  // v^2 = v_end^2 - 2 g L (cos th - cos theta_hind), Fr = (2 sin theta_hind / int dth/v)^2 g L.
  // The quadrature here is independent of the model code.
  Morphology m = dog3();
  m.forelimb_m = m.hindlimb_m;
  const double th = deg(24.8);
  const int n = 200000;
  double integral = 0;
  for (int i = 0; i < n; ++i) {
    const double a = -th + (i + 0.5) * 2 * th / n;
    integral += (2 * th / n) / std::sqrt(3 * std::cos(th) - 2 * std::cos(a));  // v / sqrt(g L)
  }
  const double fr = std::pow(2 * std::sin(th) / integral, 2);
  EXPECT_NEAR(froude_limit(m, th, 0.0), fr, 1e-5);
  std::cout << "[report] point-mass pendulum limit (equal legs, phase 0): Fr " << fr << "\n";
}

// ---- rotational kinetic energy ----------------------------------------------------------

TEST(PaperRotation, RotationalKeAmplitudeIsASmallFractionOfEp) {
  // Model construction: the Erot amplitude is 'typically 18 times less' than Ep's. Typical dog
  // inputs: Dog 3's slow walk (V 0.8 m/s, T 0.9 s, phase 12%: Fr 0.14, theta_hind 23.0 deg).
  ModelInput in;
  in.morph = dog3();
  in.V_mps = 0.8;
  in.T_s = 0.9;
  in.phase_pct = 12.0;
  const ModelOutput o = run_model(in, ModelParams{});
  const double ratio = o.Erot_amp_J / o.Ep_amp_mod_J;
  std::cout << "[report] Erot/Ep amplitude (V 0.8, T 0.9, phase 12%): 1/" << 1 / ratio << "\n";
  EXPECT_GT(ratio, 1.0 / 30);
  EXPECT_LT(ratio, 1.0 / 10);
  // The ratio grows with speed (Erot ~ V^2, Ep amplitude geometric); printed for the docs.
  for (double fr : {0.1, 0.25, 0.4}) {
    const ModelOutput q = run_model(input_at(dog3(), 24.8, 13.0, fr), ModelParams{});
    std::cout << "[report] Erot/Ep amplitude theta 24.8, phase 13%, Fr " << fr << ": 1/"
              << q.Ep_amp_mod_J / q.Erot_amp_J << "\n";
  }
}

// ---- sweep --------------------------------------------------------------------------------

struct Curve {
  std::vector<double> ph, hind, fore, step;
};

std::map<Strategy, Curve> sweep(char panel) {
  const auto rows = collision_sweep(fig5_panel(panel), deg(kSweepDefaultThetaHindDeg),
                                    kSweepDefaultFroude, sweep_phases(1.0), ModelParams{});
  std::map<Strategy, Curve> out;
  for (const auto& r : rows) {
    auto& c = out[r.strategy];
    c.ph.push_back(r.phase_pct);
    c.hind.push_back(r.dE_hind_J);
    c.fore.push_back(r.dE_fore_J);
    c.step.push_back(r.dE_step_J);
  }
  return out;
}

TEST(PaperSweep, RepeatsEveryFiftyPercentOfPhase) {
  for (char panel : {'A', 'B', 'C', 'D'}) {
    const auto cs = sweep(panel);
    for (const auto& [st, c] : cs) {
      ASSERT_EQ(c.ph.size(), 101u);
      for (std::size_t i = 50; i < 101; ++i) {  // phi in [0, 50] against phi - 50
        EXPECT_NEAR(c.hind[i], c.hind[i - 50], 1e-9 * c.hind[i]) << panel << " " << c.ph[i];
        EXPECT_NEAR(c.fore[i], c.fore[i - 50], 1e-9 * c.fore[i]) << panel << " " << c.ph[i];
      }
    }
  }
}

TEST(PaperSweep, SymmetricDogImmediateRecoveryMinimumNearQuarterPhase) {
  const Curve c = sweep('A').at(Strategy::immediate);
  // Only phases 0..50 (the other half repeats them).
  std::size_t imin = 50;
  for (std::size_t i = 50; i < 101; ++i) {
    if (c.step[i] < c.step[imin]) imin = i;
  }
  const double at25 = c.step[75];
  std::cout << "[report] panel A immediate: minimum " << c.step[imin] << " J at " << c.ph[imin]
            << "%, at 25%: " << at25 << " J (+" << 100 * (at25 / c.step[imin] - 1) << "%)\n";
  EXPECT_GE(c.ph[imin], 20.0);
  EXPECT_LE(c.ph[imin], 30.0);
  EXPECT_LT(at25 / c.step[imin] - 1.0, 0.01);
}

TEST(PaperSweep, ForeOnlyRecoveryBeatsImmediateBelowQuarterPhase) {
  const auto cs = sweep('D');
  const Curve& im = cs.at(Strategy::immediate);
  const Curve& af = cs.at(Strategy::after_fore);
  double cross = -1;
  for (std::size_t i = 50; i < 101; ++i) {
    if (im.ph[i] <= 25.0) {
      EXPECT_LT(af.step[i], im.step[i]) << "phase " << im.ph[i];
    }
    if (cross < 0 && af.step[i] >= im.step[i]) cross = im.ph[i];
  }
  std::cout << "[report] panel D: after_fore below immediate from 0% up to " << cross - 1
            << "% (equal or above from " << cross << "%)\n";
}

// ---- Eq. 1 against Eq. 3 ------------------------------------------------------------------

TEST(PaperPhase, TimingPhaseAgainstGeometricPhase) {
  // The paper: Eq. 1 and Eq. 3 differ by under 1%. The model's own stride gives the timing
  // phase; the fore contact comes early in time for phi_geom in (0, 25%) and late in (25, 50%)
  // because the body is fastest just after each hind collision (low on its path) and
  // slowest near the top, so the fore leg's remaining sweep takes less time than its share of
  // angle. The gap shrinks as speed grows (kinetic energy fluctuates less, relatively).
  for (double fr : {0.1, 0.25, 0.5}) {
    double worst = 0;
    for (double ph : {5.0, 10.0, 13.0, 17.0, 25.0, 35.0, 45.0}) {
      const ModelOutput o = run_model(input_at(dog3(), 24.8, ph, fr), ModelParams{});
      const double d = o.phase_time_pct - o.phase_geom_pct;
      std::cout << "[report] Fr " << fr << " phase_geom " << ph << "%: phase_time "
                << o.phase_time_pct << "% (" << d << " points)\n";
      if (ph < 25.0) {
        EXPECT_LT(d, 0.0);
      }
      if (ph > 25.0) {
        EXPECT_GT(d, 0.0);
      }
      if (ph == 25.0) {
        EXPECT_LT(std::abs(d), 0.3);
      }
      worst = std::max(worst, std::abs(d));
    }
    EXPECT_LT(worst, 3.0);
  }
  const double slow = run_model(input_at(dog3(), 24.8, 13.0, 0.1), {}).phase_time_pct;
  const double fast = run_model(input_at(dog3(), 24.8, 13.0, 0.5), {}).phase_time_pct;
  EXPECT_LT(std::abs(fast - 13.0), std::abs(slow - 13.0));
}

}  // namespace
}  // namespace quadwalk::model
