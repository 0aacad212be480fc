#include "pipeline/lib/config.hpp"

#include <gtest/gtest.h>

#include "stages/com/params.hpp"
#include "stages/common/errors.hpp"
#include "stages/filter/params.hpp"
#include "tests/pipeline/trial_fixture.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using quadwalk::testing::TempDir;

namespace {

const char* kGood =
    "id: dog3\n"
    "breed: Australian shepherd\n"
    "sex: female\n"
    "mass_kg: 21.7\n"
    "hindlimb_m: 0.46\n"
    "back_m: 0.52\n"
    "forelimb_m: 0.47\n";

// The dog file `name`.yaml in the test's temporary folder.
fs::path yaml_in(const TempDir& dir, const std::string& name) {
  return dir / (name + ".yaml");
}

fs::path dog_file(const TempDir& dir, const std::string& name, const std::string& text) {
  const fs::path p = yaml_in(dir, name);
  fixture::write_text(p, text);
  return p;
}

std::string error_of(const TempDir& dir, const std::string& name, const std::string& text) {
  try {
    load_dog_file(dog_file(dir, name, text));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no error>";
}

}  // namespace

TEST(DogConfig, ReadsTheBundledDog) {
  const DogConfig d = load_dog_file(fixture::source_dir() / "config/dogs/dog3.yaml");
  EXPECT_EQ(d.id, "dog3");
  EXPECT_EQ(d.breed, "Australian shepherd");
  EXPECT_DOUBLE_EQ(d.mass_kg, 21.7);
  EXPECT_DOUBLE_EQ(d.hindlimb_m, 0.46);
  EXPECT_DOUBLE_EQ(d.back_m, 0.52);
  EXPECT_DOUBLE_EQ(d.forelimb_m, 0.47);
  EXPECT_EQ(d.markers.at("LF"), "LF");
  EXPECT_FALSE(d.exclude_from_fig4);
  EXPECT_DOUBLE_EQ(d.params.get<FilterParams>("filter").force_cutoff_hz, 25.0);
}

TEST(DogConfig, StageSectionsOverride) {
  const TempDir dir = TempDir::for_current_test();
  const DogConfig d = load_dog_file(
      dog_file(dir, "sections",
               std::string(kGood) + "filter: {cutoff_hz: 20, reading: fourth_order_design}\n"
                                    "com: {mass_tolerance: 0.05}\n"
                                    "markers: {trunk: T10}\n"));
  EXPECT_DOUBLE_EQ(d.params.get<FilterParams>("filter").force_cutoff_hz, 20.0);
  EXPECT_EQ(d.params.get<FilterParams>("filter").reading, FilterReading::fourth_order_design);
  EXPECT_DOUBLE_EQ(d.params.get<ComParams>("com").mass_tolerance, 0.05);
  EXPECT_EQ(d.markers.at("trunk"), "T10");
  EXPECT_EQ(d.markers.at("LH"), "LH");
}

TEST(DogConfig, UnknownKeySuggests) {
  const TempDir dir = TempDir::for_current_test();
  EXPECT_EQ(error_of(dir, "unknown", std::string(kGood) + "mass_kgs: 3\n"),
            yaml_in(dir, "unknown").string() +
                ":8:1: key 'mass_kgs': unknown key; did you mean 'mass_kg'?");
  EXPECT_EQ(error_of(dir, "unknown_section", std::string(kGood) + "filter:\n  cutof_hz: 20\n"),
            yaml_in(dir, "unknown_section").string() +
                ":9:3: key 'filter.cutof_hz': unknown key; did you mean 'filter.cutoff_hz'?");
}

TEST(DogConfig, WrongTypeNamesLine) {
  const TempDir dir = TempDir::for_current_test();
  EXPECT_EQ(error_of(dir, "type",
                     "id: d\nmass_kg: heavy\nhindlimb_m: 0.4\nback_m: 0.5\nforelimb_m: 0.4\n"),
            yaml_in(dir, "type").string() + ":2:10: key 'mass_kg': expected a number, got 'heavy'");
  EXPECT_EQ(error_of(dir, "type_bool", std::string(kGood) + "exclude_from_fig4: maybe\n"),
            yaml_in(dir, "type_bool").string() +
                ":8:20: key 'exclude_from_fig4': expected true or false, got 'maybe'");
}

TEST(DogConfig, MissingRequiredKey) {
  const TempDir dir = TempDir::for_current_test();
  EXPECT_EQ(error_of(dir, "missing", "id: d\nmass_kg: 3\nhindlimb_m: 0.4\nback_m: 0.5\n"),
            yaml_in(dir, "missing").string() + ":1:1: key 'forelimb_m': missing required key");
}

TEST(DogConfig, NonPositiveLengthOrMass) {
  const TempDir dir = TempDir::for_current_test();
  EXPECT_EQ(error_of(dir, "negative",
                     "id: d\nmass_kg: -3\nhindlimb_m: 0.4\nback_m: 0.5\nforelimb_m: 0.4\n"),
            yaml_in(dir, "negative").string() +
                ":2:10: key 'mass_kg': must be a positive number, got -3");
  EXPECT_EQ(
      error_of(dir, "zero", "id: d\nmass_kg: 3\nhindlimb_m: 0\nback_m: 0.5\nforelimb_m: 0.4\n"),
      yaml_in(dir, "zero").string() + ":3:13: key 'hindlimb_m': must be a positive number, got 0");
}

TEST(DogConfig, UnknownMarkerRole) {
  const TempDir dir = TempDir::for_current_test();
  EXPECT_EQ(error_of(dir, "role", std::string(kGood) + "markers: {LHF: foot}\n"),
            yaml_in(dir, "role").string() +
                ":8:11: key 'markers.LHF': unknown marker role; did you mean 'LH'? (roles: trunk, "
                "LH, RH, LF, RF)");
}

TEST(DogConfig, MissingFile) {
  try {
    load_dog_file("/nonexistent/dog.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/dog.yaml: cannot open the file");
  }
}
