// Eqs 9 and 10.

#include <gtest/gtest.h>

#include <cmath>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"
#include "stages/model/model.hpp"
#include "test_helpers.hpp"

namespace quadwalk::model {
namespace {

TEST(CompressionRatio, Eq9) {
  EXPECT_DOUBLE_EQ(compression_ratio(3.0, 6.0), 0.5);
  EXPECT_DOUBLE_EQ(compression_ratio(0.0, 6.0), 0.0);
  EXPECT_THROW(compression_ratio(1.0, 0.0), NumericsError);
  EXPECT_THROW(compression_ratio(-1.0, 2.0), NumericsError);
}

TEST(CompressionRatio, Eq10) {
  // 20 kg, 0.5 m, 30 deg: m g L (1 - cos) = 20 * 9.81 * 0.5 * (1 - sqrt(3)/2).
  const double den = 20 * 9.81 * 0.5 * (1 - std::sqrt(3.0) / 2);
  EXPECT_NEAR(compression_ratio_biped(2.0, 20, 0.5, pi / 6), 2.0 / den, 1e-12);
  EXPECT_THROW(compression_ratio_biped(2.0, 20, 0.5, 0.0), NumericsError);
}

TEST(CompressionRatio, QuadrupedInPhaseWithEqualLegsIsTheBiped) {
  // Equal legs at phase 0 move the back as one inverted pendulum: Eq. 9 with the model's
  // amplitude reduces to Eq. 10.
  Morphology m = testing::dog3();
  m.forelimb_m = m.hindlimb_m;
  const ModelOutput o = run_model(testing::input_at(m, 24.8, 0.0, 0.2), ModelParams{});
  EXPECT_NEAR(compression_ratio(2.0, o.Ep_amp_mod_J),
              compression_ratio_biped(2.0, m.mass_kg, m.hindlimb_m, o.theta_hind_rad), 1e-9);
}

}  // namespace
}  // namespace quadwalk::model
