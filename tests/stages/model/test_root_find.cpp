// The scalar solvers behind the energy root find.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "stages/common/errors.hpp"
#include "stages/model/root_find.hpp"

namespace quadwalk::model {
namespace {

TEST(RootFind, KinsolSolvesASmoothDecreasingFunction) {
  auto f = [](double x) { return std::exp(-x) - 0.25; };  // root ln 4
  const RootResult r = solve_decreasing(f, 0.0, 1e-12, "test");
  EXPECT_TRUE(r.kinsol);
  EXPECT_NEAR(r.x, std::log(4.0), 1e-11);
}

// KINSOL begins at the start value solve_decreasing has already checked, and returns the
// argument of its last evaluation, which solve_decreasing checks again: each is evaluated once.
TEST(RootFind, NoArgumentIsEvaluatedTwice) {
  std::vector<double> args;
  auto f = [&](double x) {
    args.push_back(x);
    return std::exp(-x) - 0.25;
  };
  const RootResult r = solve_decreasing(f, 0.0, 1e-12, "test");
  EXPECT_TRUE(r.kinsol);
  EXPECT_EQ(r.evaluations, static_cast<int>(args.size()));
  std::vector<double> sorted = args;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end())
      << args.size() << " evaluations";
}

TEST(RootFind, FallsBackToBrentWhereTheFunctionIsUndefined) {
  // Undefined (NaN) below x = 1, like an energy too low to pass the top of the path; the
  // start sits in the undefined region so KINSOL cannot begin.
  auto f = [](double x) { return x < 1.0 ? std::numeric_limits<double>::quiet_NaN() : 2.0 - x; };
  const RootResult r = solve_decreasing(f, 0.0, 1e-12, "test");
  EXPECT_FALSE(r.kinsol);
  EXPECT_NEAR(r.x, 2.0, 1e-11);
}

TEST(RootFind, BrentNeedsABracket) {
  auto f = [](double x) { return x * x + 1.0; };
  EXPECT_THROW(brent(f, -1.0, 1.0, 1e-12, 1e-14, "test"), NumericsError);
  auto g = [](double x) { return std::cos(x); };
  EXPECT_NEAR(brent(g, 1.0, 2.0, 1e-14, 1e-15, "test").x, M_PI / 2, 1e-12);
}

TEST(RootFind, GoldenSectionMinimum) {
  EXPECT_NEAR(golden_min([](double x) { return (x - 0.3) * (x - 0.3); }, 0.0, 1.0, 1e-10), 0.3,
              1e-9);
}

}  // namespace
}  // namespace quadwalk::model
