// Geometry of the 4-bar linkage: closure, derivatives, inertia, Eq. 3 bookkeeping.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "stages/common/errors.hpp"
#include "stages/model/linkage.hpp"
#include "test_helpers.hpp"

namespace quadwalk::model {
namespace {

using testing::deg;
using testing::dog3;

TEST(Linkage, ClosesWithLegAndBackLengths) {
  const Morphology m = dog3();
  for (double th = -0.4; th <= 0.4; th += 0.05) {
    const LinkageState s = eval_linkage(m, 0.0, 0.55, th);
    EXPECT_NEAR((s.shoulder_m - s.hip_m).norm(), m.back_m, 1e-12);
    EXPECT_NEAR(s.hip_m.norm(), m.hindlimb_m, 1e-12);
    EXPECT_NEAR((s.shoulder_m - Eigen::Vector2d(0.55, 0.0)).norm(), m.forelimb_m, 1e-12);
    EXPECT_GT(s.shoulder_m.x(), s.hip_m.x());
    EXPECT_GT(s.shoulder_m.y(), 0.0);
    // COM at fraction p from hip to shoulder.
    EXPECT_NEAR((s.com_m - s.hip_m).norm(), m.p * m.back_m, 1e-12);
    EXPECT_NEAR(std::sin(s.phi_rad()), (s.shoulder_m.x() - 0.55) / m.forelimb_m, 1e-12);
  }
}

// The closure turns w / |w| by acos(c) without computing an angle; the angle form it replaced,
// phi = alpha + acos(c) with alpha the direction of w = H - F from the vertical, evaluated here
// with the trigonometric functions, must give the same shoulder and fore leg angle.
TEST(Linkage, FootDirectionMatchesTheAngleForm) {
  const Morphology m = dog3();
  for (const double gap : {0.45, 0.55, 0.62}) {
    for (double th = -0.4; th <= 0.4; th += 0.025) {
      const LinkageState s = eval_linkage(m, 0.0, gap, th);
      const double Hx = m.hindlimb_m * std::sin(th), Hz = m.hindlimb_m * std::cos(th);
      const double wx = Hx - gap, wz = Hz, wn = std::hypot(wx, wz);
      const double c =
          (m.forelimb_m * m.forelimb_m + wn * wn - m.back_m * m.back_m) / (2.0 * m.forelimb_m * wn);
      const double phi = std::atan2(wx, wz) + std::acos(c);
      EXPECT_NEAR(s.phi_rad(), phi, 1e-13) << "theta " << th << ", gap " << gap;
      EXPECT_NEAR(s.shoulder_m.x(), gap + m.forelimb_m * std::sin(phi), 1e-14);
      EXPECT_NEAR(s.shoulder_m.y(), m.forelimb_m * std::cos(phi), 1e-14);
      const Eigen::Vector2d d = s.shoulder_m - s.hip_m;
      EXPECT_NEAR(s.beta_rad(), std::atan2(d.y(), d.x()), 1e-15);
    }
  }
}

TEST(Linkage, AnalyticDerivativesMatchFiniteDifferences) {
  const Morphology m = dog3();
  const double h = 1e-5;
  for (double th : {-0.35, -0.1, 0.0, 0.2, 0.38}) {
    const LinkageState s = eval_linkage(m, 0.0, 0.5, th);
    const LinkageState a = eval_linkage(m, 0.0, 0.5, th - h);
    const LinkageState b = eval_linkage(m, 0.0, 0.5, th + h);
    const Eigen::Vector2d d1 = (b.com_m - a.com_m) / (2 * h);
    const Eigen::Vector2d d2 = (b.com_m - 2 * s.com_m + a.com_m) / (h * h);
    EXPECT_NEAR(s.dcom.x(), d1.x(), 1e-8);
    EXPECT_NEAR(s.dcom.y(), d1.y(), 1e-8);
    EXPECT_NEAR(s.d2com.x(), d2.x(), 1e-4);
    EXPECT_NEAR(s.d2com.y(), d2.y(), 1e-4);
    EXPECT_NEAR(s.dphi, (b.phi_rad() - a.phi_rad()) / (2 * h), 1e-8);
    EXPECT_NEAR(s.dbeta, (b.beta_rad() - a.beta_rad()) / (2 * h), 1e-8);
    EXPECT_NEAR(s.d2beta, (b.beta_rad() - 2 * s.beta_rad() + a.beta_rad()) / (h * h), 1e-4);
  }
}

TEST(Linkage, ThrowsWhenItCannotClose) {
  const Morphology m = dog3();
  EXPECT_THROW(eval_linkage(m, 0.0, 2.0, 0.0), NumericsError);
}

// The scans' form, four angles at a time, must be the one-angle closure bit for bit: the model's
// numbers may not depend on which form computed a state. 11 angles: two groups of four and a
// last group of three, whose fourth lane repeats the last angle.
TEST(Linkage, ManyAnglesAtOnceAreTheOneAngleClosureBitForBit) {
  const Morphology m = dog3();
  std::vector<double> th;
  for (int i = 0; i <= 10; ++i) th.push_back(-0.41 + 0.08 * i);
  std::vector<LinkageState> out = {LinkageState{}};  // cleared first
  eval_linkage(m, 0.0, 0.55, th, out);
  ASSERT_EQ(out.size(), th.size());
  for (std::size_t i = 0; i < th.size(); ++i) {
    const LinkageState s = eval_linkage(m, 0.0, 0.55, th[i]);
    const LinkageState& b = out[i];
    EXPECT_EQ(b.theta_rad, th[i]);
    EXPECT_EQ(b.fore_foot_m, 0.55);
    // EXPECT_EQ on doubles: equal values, not near ones.
    for (int c = 0; c < 2; ++c) {
      EXPECT_EQ(b.hip_m[c], s.hip_m[c]) << i;
      EXPECT_EQ(b.shoulder_m[c], s.shoulder_m[c]) << i;
      EXPECT_EQ(b.com_m[c], s.com_m[c]) << i;
      EXPECT_EQ(b.dcom[c], s.dcom[c]) << i;
      EXPECT_EQ(b.d2com[c], s.d2com[c]) << i;
    }
    EXPECT_EQ(b.dphi, s.dphi) << i;
    EXPECT_EQ(b.dbeta, s.dbeta) << i;
    EXPECT_EQ(b.d2beta, s.d2beta) << i;
  }
  eval_linkage(m, 0.0, 0.55, std::vector<double>{}, out);
  EXPECT_TRUE(out.empty());
}

// One angle of a group that cannot close fails the whole call with the one-angle message.
TEST(Linkage, ManyAnglesFailWithTheOneAngleError) {
  const Morphology m = dog3();
  // The fore foot 1.0 m ahead: reachable with the hind leg forward, not with it back.
  const std::vector<double> th = {0.4, 0.3, -0.4, 0.35, 0.3};
  std::string one, many;
  try {
    for (const double t : th) (void)eval_linkage(m, 0.0, 1.0, t);
  } catch (const NumericsError& e) {
    one = e.what();
  }
  try {
    std::vector<LinkageState> out;
    eval_linkage(m, 0.0, 1.0, th, out);
  } catch (const NumericsError& e) {
    many = e.what();
  }
  EXPECT_NE(one, "");
  EXPECT_EQ(many, one);
}

TEST(Inertia, TwoUniformSegmentsAboutTheCom) {
  Morphology m = dog3();
  // Independent: integrate r^2 dm over the two uniform pieces numerically.
  for (double p : {0.5, 0.6, 0.7}) {
    m.p = p;
    const double B = m.back_m, M = m.mass_kg;
    const double lam_back = (1 - p) * M / (p * B), lam_front = p * M / ((1 - p) * B);
    const int n = 200000;
    double I = 0, first = 0;
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) * B / n;  // from the hip
      const double dm = (x < p * B ? lam_back : lam_front) * B / n;
      I += dm * (x - p * B) * (x - p * B);
      first += dm * (x - p * B);
    }
    EXPECT_NEAR(first, 0.0, 1e-6);  // the COM really is at p B
    EXPECT_NEAR(body_inertia_kgm2(m), I, 1e-6 * I);
  }
  m.p = 0.5;
  EXPECT_NEAR(body_inertia_kgm2(m), m.mass_kg * m.back_m * m.back_m / 12.0, 1e-12);
}

TEST(StepGeometry, ForeSweepMatchesHindStep) {
  const Morphology m = dog3();
  const StepGeometry g = step_geometry(m, deg(24.8), 13.0);
  EXPECT_NEAR(g.step_m, 2 * 0.46 * std::sin(deg(24.8)), 1e-14);
  EXPECT_NEAR(2 * m.forelimb_m * std::sin(g.theta_fore_rad), g.step_m, 1e-14);
  // The fore leg is at theta_fore* at hind contact and reaches +theta_fore at theta_contact.
  const LinkageState s0 = eval_linkage(m, 0.0, g.foot_gap_m, -g.theta_hind_rad);
  EXPECT_NEAR(s0.phi_rad(), g.theta_fore_star_rad, 1e-12);
  const LinkageState sc = eval_linkage(m, 0.0, g.foot_gap_m, g.theta_contact_rad);
  EXPECT_NEAR(sc.phi_rad(), g.theta_fore_rad, 1e-12);
  // ... where the next fore foot, a step ahead, takes over at -theta_fore at the same shoulder.
  const LinkageState sn = eval_linkage(m, 0.0, g.foot_gap_m + g.step_m, g.theta_contact_rad);
  EXPECT_NEAR(sn.phi_rad(), -g.theta_fore_rad, 1e-12);
  EXPECT_NEAR((sn.com_m - sc.com_m).norm(), 0.0, 1e-12);
  // The step closes: at +theta_hind the configuration is the start shifted by one step.
  const LinkageState se = eval_linkage(m, 0.0, g.foot_gap_m + g.step_m, g.theta_hind_rad);
  EXPECT_NEAR(se.phi_rad(), g.theta_fore_star_rad, 1e-12);
  EXPECT_NEAR(se.com_m.x() - s0.com_m.x(), g.step_m, 1e-12);
  EXPECT_NEAR(se.com_m.y(), s0.com_m.y(), 1e-12);
}

TEST(StepGeometry, Eq3InThePapersSignConvention) {
  const Morphology m = dog3();
  for (double ph : {0.0, 5.0, 13.0, 25.0, 40.0, 49.0}) {
    const StepGeometry g = step_geometry(m, deg(24.8), ph);
    const double star_paper = -g.theta_fore_star_rad;
    EXPECT_NEAR(100 * (g.theta_fore_rad + star_paper) / (4 * g.theta_fore_rad), ph, 1e-12);
  }
  // Negative phases and phases past 50% are the same footfall pattern.
  const StepGeometry a = step_geometry(m, deg(24.8), 13.0);
  const StepGeometry b = step_geometry(m, deg(24.8), -37.0);
  EXPECT_NEAR(a.foot_gap_m, b.foot_gap_m, 1e-12);
  EXPECT_NEAR(a.theta_contact_rad, b.theta_contact_rad, 1e-12);
  // Phase 0: the fore foot lands with the hind foot; at 25% the contacts are evenly spread.
  EXPECT_DOUBLE_EQ(step_geometry(m, deg(24.8), 0.0).theta_contact_rad, -deg(24.8));
  Morphology sym = m;
  sym.forelimb_m = sym.hindlimb_m;
  EXPECT_NEAR(step_geometry(sym, deg(24.8), 25.0).theta_contact_rad, 0.0, 1e-12);
}

}  // namespace
}  // namespace quadwalk::model
