// Collision calculations (Eqs 4-6) at each foot contact.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "stages/common/constants.hpp"
#include "stages/model/model.hpp"
#include "stages/model/step_model.hpp"
#include "test_helpers.hpp"

namespace quadwalk::model {
namespace {

using testing::deg;
using testing::dog3;
using testing::input_at;

// Independent of the analytic tangents: finite-difference path directions on either side.
double fd_deflection(const Morphology& m, double fore_before, double fore_after, double th_before,
                     double th_after) {
  const double h = 1e-6;
  const Eigen::Vector2d a = eval_linkage(m, 0.0, fore_before, th_before).com_m -
                            eval_linkage(m, 0.0, fore_before, th_before - h).com_m;
  const Eigen::Vector2d b = eval_linkage(m, 0.0, fore_after, th_after + h).com_m -
                            eval_linkage(m, 0.0, fore_after, th_after).com_m;
  return std::acos(a.dot(b) / (a.norm() * b.norm()));
}

TEST(Collisions, DeflectionAnglesFromTheTangentsEitherSide) {
  const Morphology m = dog3();
  const ModelOutput o = run_model(input_at(m, 24.8, 13.0, 0.25), ModelParams{});
  const StepGeometry& g = o.geometry;
  const double D = g.foot_gap_m, S = g.step_m;
  EXPECT_NEAR(o.gamma_fore_rad,
              fd_deflection(m, D, D + S, g.theta_contact_rad, g.theta_contact_rad), 1e-5);
  EXPECT_NEAR(o.gamma_hind_rad, fd_deflection(m, D + S, D, g.theta_hind_rad, -g.theta_hind_rad),
              1e-5);
}

TEST(Collisions, Eq6FromTheSpeedJustBeforeContact) {
  const Morphology m = dog3();
  const ModelOutput o = run_model(input_at(m, 24.8, 13.0, 0.25), ModelParams{});
  // Speed before the fore contact, independently: the series just before the contact time.
  const double tF = o.contacts[1].t_s;
  const StrideSeries s = sample_stride(o, {tF - 1e-7});
  const double v = std::hypot(s.vx_mps[0], s.vz_mps[0]);
  EXPECT_NEAR(o.v_fore_mps, v, 1e-4);
  EXPECT_NEAR(o.dE_fore_J, 0.5 * m.mass_kg * v * v * (1 - std::pow(std::cos(o.gamma_fore_rad), 2)),
              1e-3);
  // Eq. 4: speed right after the collision.
  EXPECT_NEAR(o.contacts[1].v_after_mps, v * std::cos(o.gamma_fore_rad), 1e-4);
  EXPECT_NEAR(o.dE_step_J, o.dE_hind_J + o.dE_fore_J, 1e-12);
}

TEST(Collisions, SymmetricLegsInPhaseSplitTheDeflectionOfTheArc) {
  // Equal legs at phase 0: hips and shoulders ride the same arc of radius L, so the COM path
  // turns through 2 theta_hind at each hind+fore contact pair, shared by the two collisions.
  Morphology m = dog3();
  m.forelimb_m = m.hindlimb_m;
  const ModelOutput o = run_model(input_at(m, 24.8, 0.0, 0.25), ModelParams{});
  EXPECT_NEAR(o.gamma_hind_rad + o.gamma_fore_rad, 2 * deg(24.8), 1e-9);
  EXPECT_NEAR(o.Ep_amp_mod_J, m.mass_kg * g_mps2 * m.hindlimb_m * (1 - std::cos(deg(24.8))), 1e-9);
}

TEST(Collisions, LossesInsensitiveToIncrementSize) {
  // Collision losses within 2% across 125, 250 and 500 increments per theta_hind.
  for (double ph : {5.0, 13.0, 25.0, 40.0}) {
    for (Strategy st : {Strategy::immediate, Strategy::after_fore, Strategy::after_hind}) {
      double ref_h = 0, ref_f = 0;
      for (int n : {125, 250, 500}) {
        ModelParams p;
        p.increments_per_theta = n;
        p.strategy = st;
        const ModelOutput o = run_model(input_at(dog3(), 24.8, ph, 0.25), p);
        if (n == 125) {
          ref_h = o.dE_hind_J;
          ref_f = o.dE_fore_J;
          continue;
        }
        const double rh = o.dE_hind_J / ref_h - 1, rf = o.dE_fore_J / ref_f - 1;
        EXPECT_LT(std::abs(rh), 0.02);
        EXPECT_LT(std::abs(rf), 0.02);
        if (ph == 13.0 && st == Strategy::immediate) {
          std::cout << "[report] dE change 125 -> " << n << " increments: hind " << rh << ", fore "
                    << rf << " (relative)\n";
        }
      }
    }
  }
}

TEST(Collisions, StrategiesKeepTheSameMeanSpeed) {
  const ModelInput in = input_at(dog3(), 24.8, 13.0, 0.25);
  for (Strategy st : {Strategy::immediate, Strategy::after_fore, Strategy::after_hind}) {
    ModelParams p;
    p.strategy = st;
    const ModelOutput o = run_model(in, p);
    EXPECT_NEAR(o.V_model_mps, in.V_mps, 1e-8);
    const auto& c = o.contacts;
    // The energy drops by the collision loss where it is not put back.
    if (st == Strategy::after_fore) {
      EXPECT_NEAR(c[0].E_after_J, c[0].E_before_J - c[0].dE_coll_J, 1e-9);
      EXPECT_NEAR(c[1].E_after_J, o.E_total_J, 1e-9);
    }
    if (st == Strategy::after_hind) {
      EXPECT_NEAR(c[1].E_after_J, c[1].E_before_J - c[1].dE_coll_J, 1e-9);
      EXPECT_NEAR(c[0].E_after_J, o.E_total_J, 1e-9);
    }
  }
}

}  // namespace
}  // namespace quadwalk::model
