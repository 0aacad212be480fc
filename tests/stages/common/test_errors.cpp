#include "stages/common/errors.hpp"

#include <gtest/gtest.h>

using quadwalk::ConfigError;
using quadwalk::InputError;

TEST(Errors, InputErrorNamesFileLineColumnField) {
  const InputError e("trial/grf.csv", "expected a number, got 'abc'", 12, 3, "Fz");
  EXPECT_STREQ(e.what(), "trial/grf.csv:12:3: field 'Fz': expected a number, got 'abc'");
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.column(), 3);
}

TEST(Errors, InputErrorWithoutLine) {
  const InputError e("trial/grf.csv", "file not found");
  EXPECT_STREQ(e.what(), "trial/grf.csv: file not found");
}

TEST(Errors, ConfigErrorNamesKey) {
  const ConfigError e("dog3.yaml", "mass_kg", "must be > 0, got -2", 4, 10);
  EXPECT_STREQ(e.what(), "dog3.yaml:4:10: key 'mass_kg': must be > 0, got -2");
}
