// ModelParams / Morphology validation and the enum names used by the CLI.

#include <gtest/gtest.h>

#include <stdexcept>

#include "stages/model/linkage.hpp"
#include "stages/model/params.hpp"

namespace quadwalk::model {
namespace {

TEST(ModelParams, DefaultsAreValidAndThePapers) {
  const ModelParams p;
  EXPECT_TRUE(p.validate().empty());
  EXPECT_EQ(p.increments_per_theta, 125);
  EXPECT_EQ(p.integrator, Integrator::increments);
  EXPECT_EQ(p.strategy, Strategy::immediate);
  EXPECT_DOUBLE_EQ(p.speed_rel_tol, 1e-9);
}

TEST(ModelParams, EachProblemIsOneSentence) {
  ModelParams p;
  p.increments_per_theta = 2;
  p.speed_rel_tol = 0.0;
  p.sample_rate_hz = -1.0;
  const auto v = p.validate();
  ASSERT_EQ(v.size(), 3u);
  EXPECT_NE(v[0].find("increments_per_theta"), std::string::npos);
}

TEST(Morphology, Validation) {
  Morphology m;
  EXPECT_TRUE(m.validate().empty());
  m.p = 1.0;
  m.back_m = 0.0;
  EXPECT_EQ(m.validate().size(), 2u);
}

TEST(Enums, RoundTripAndReject) {
  for (Strategy s : {Strategy::immediate, Strategy::after_fore, Strategy::after_hind}) {
    EXPECT_EQ(parse_strategy(to_string(s)), s);
  }
  for (Integrator i : {Integrator::increments, Integrator::cvode}) {
    EXPECT_EQ(parse_integrator(to_string(i)), i);
  }
  EXPECT_EQ(parse_phase_input("timing"), PhaseInput::timing);
  EXPECT_THROW(parse_strategy("later"), std::invalid_argument);
  EXPECT_THROW(parse_integrator("euler"), std::invalid_argument);
}

}  // namespace
}  // namespace quadwalk::model
