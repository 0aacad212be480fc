#include <gtest/gtest.h>

#include "stages/com/com.hpp"
#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"

using namespace quadwalk;

namespace {

ComInput standing(double mass_on_plate_kg, double record_s) {
  ComInput in;
  in.force_rate_hz = 1000.0;
  const int n = static_cast<int>(record_s * 1000) + 1;
  in.force_N = Eigen::MatrixXd::Zero(n, 3);
  in.force_N.col(2).setConstant(mass_on_plate_kg * g_mps2);
  in.H1_s = 0.2;
  in.H2_s = 0.6;
  in.V_mps = 1.0;
  in.mass_kg = 20.0;
  return in;
}

std::string error_of(const ComInput& in) {
  try {
    run_com(in, ComParams{});
  } catch (const NumericsError& e) {
    return e.what();
  }
  return "<no error>";
}

}  // namespace

TEST(ComChecks, MassMismatchFailsWithBothMasses) {
  EXPECT_EQ(error_of(standing(23.0, 1.0)),
            "com: plate-derived mass mean(Fz)/g = 23.000000 kg differs from the configured mass "
            "20.000000 kg by more than 10.000000%");
  EXPECT_EQ(error_of(standing(21.0, 1.0)), "<no error>");
}

// The hints of issue 14: the plate's own force (Fz negative) and a force in kN. standing(m)
// is a plate loaded with m * g, so these are the files that sign and unit slips produce.
TEST(ComChecks, MassMismatchNamesTheSignOrTheUnitOfTheForce) {
  const std::string negative = error_of(standing(-20.0, 1.0));
  EXPECT_NE(negative.find("mean(Fz)/g = -20.000000 kg"), std::string::npos) << negative;
  EXPECT_NE(negative.find("force on the plate"), std::string::npos) << negative;
  EXPECT_NE(negative.find("flip its sign"), std::string::npos) << negative;
  const std::string kilonewton = error_of(standing(0.02, 1.0));  // 20 kg * g in kN
  EXPECT_NE(kilonewton.find("in kN?"), std::string::npos) << kilonewton;
  EXPECT_EQ(kilonewton.find("flip"), std::string::npos) << kilonewton;
  // A plain mismatch (twice the mass) names neither cause.
  const std::string twice = error_of(standing(40.0, 1.0));
  EXPECT_EQ(twice.find("kN"), std::string::npos) << twice;
  EXPECT_EQ(twice.find("flip"), std::string::npos) << twice;
}

TEST(ComChecks, ForceRecordShorterThanStep) {
  EXPECT_EQ(error_of(standing(20.0, 0.5)),
            "com: the force record (0.000000 to 0.500000 s) does not cover the step 0.200000 to "
            "0.600000 s");
}

TEST(ComChecks, NaNInsideStepFails) {
  ComInput in = standing(20.0, 1.0);
  in.force_N(400, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of(in).find("force sample missing (NaN) inside the step"), std::string::npos);
}

TEST(ComChecks, ParamsValidate) {
  ComParams p;
  EXPECT_TRUE(p.validate().empty());
  p.mass_tolerance = 0.0;
  p.drift_limit_mps = -1;
  const auto problems = p.validate();
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[1], "com.drift_limit_mps must be > 0, got -1.000000");
}
