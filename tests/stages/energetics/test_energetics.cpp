// Energy recovery (Eq. 8) on cases with known answers, and COM power (Eq. 7).
#include "stages/energetics/energetics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "stages/common/constants.hpp"

using namespace quadwalk;

namespace {

// Ep = A (1 + sin) and Ek = C + s A (1 + sin) over one stride, with s = -1
// (exact interchange) or +1 (in phase). vz = 0 so Ek comes from vx alone.
EnergeticsInput case_with(double s) {
  EnergeticsInput in;
  in.mass_kg = 20.0;
  const int n = 800;
  in.dt_s = 0.8 / n;
  const double A = 3.0, C = 15.0;
  for (int k = 0; k < n; ++k) {
    const double ph = 2 * pi * 2 * k / n;  // two Ep cycles per stride
    const double ep = A * (1 + std::sin(ph));
    in.z_m.push_back(ep / (in.mass_kg * g_mps2));
    const double ek = C + s * ep;
    in.vx_mps.push_back(std::sqrt(2 * ek / in.mass_kg));
    in.vz_mps.push_back(0.0);
  }
  return in;
}

}  // namespace

TEST(Energetics, OutOfPhaseEqualAmplitudeGivesFullRecovery) {
  const auto out = run_energetics(case_with(-1));
  EXPECT_NEAR(out.energy_recovery, 1.0, 1e-3);
  EXPECT_NEAR(out.Ep_amp_J, 6.0, 1e-3);
  EXPECT_NEAR(out.Ek_amp_J, 6.0, 1e-3);
  // Two cycles of 6 J peak-to-peak rise: 12 J of positive increments each.
  EXPECT_NEAR(out.sum_pos_Ep_J, 12.0, 1e-3);
}

TEST(Energetics, InPhaseGivesZeroRecovery) {
  const auto out = run_energetics(case_with(+1));
  EXPECT_NEAR(out.energy_recovery, 0.0, 1e-12);
}

TEST(Energetics, KineticEnergyIncludesVerticalVelocity) {
  EnergeticsInput in;
  in.mass_kg = 10.0;
  in.dt_s = 0.01;
  in.z_m = {0.0, 0.01, 0.0, -0.01};
  in.vx_mps = {1.0, 1.0, 1.0, 1.0};
  in.vz_mps = {0.0, 0.5, 0.0, -0.5};
  const auto out = run_energetics(in);
  EXPECT_DOUBLE_EQ(out.Ek_J[1], 0.5 * 10.0 * (1.0 + 0.25));
  EXPECT_DOUBLE_EQ(out.Ep_J[3], 0.0);  // datum at the stride minimum
  EXPECT_DOUBLE_EQ(out.Ep_J[1], 10.0 * g_mps2 * 0.02);
  // Eq. 7, central difference: (Em[2] - Em[0]) / (2 dt) = 0.
  EXPECT_NEAR(out.P_com_W[1], 0.0, 1e-12);
  // (Em[1] - Em[3]) / (2 dt): Ep rises by m g 0.02, Ek equal.
  EXPECT_NEAR(out.P_com_W[2], -(10.0 * g_mps2 * 0.02) / 0.02, 1e-9);
}

TEST(Energetics, SumOfPositiveIncrementsWraps) {
  EXPECT_DOUBLE_EQ(sum_positive_increments({0.0, 2.0, 1.0, 3.0}), 4.0);
  EXPECT_DOUBLE_EQ(sum_positive_increments({3.0, 2.0, 1.0}), 2.0);  // wrap 1 -> 3
}
