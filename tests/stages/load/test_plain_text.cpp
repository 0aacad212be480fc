#include "stages/load/formats/plain_text/plain_text.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "stages/common/errors.hpp"
#include "stages/load/trial_folder.hpp"
#include "stages/load/trial_yaml.hpp"

using namespace quadwalk;

TEST(GrfCsv, ColumnsInAnyOrderExtraIgnored) {
  const auto r = parse_grf_csv("Fz,extra,time,Fy,Fx\n200,9,0.000,2,1\n201,9,0.001,,3\n", "grf.csv");
  EXPECT_DOUBLE_EQ(r.rate_hz, 1000.0);
  EXPECT_DOUBLE_EQ(r.t0_s, 0.0);
  ASSERT_EQ(r.force_N.rows(), 2);
  EXPECT_DOUBLE_EQ(r.force_N(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(r.force_N(0, 2), 200.0);
  EXPECT_TRUE(std::isnan(r.force_N(1, 1)));
  EXPECT_DOUBLE_EQ(r.force_N(1, 0), 3.0);
}

TEST(GrfCsv, MissingFzNamed) {
  try {
    parse_grf_csv("time,Fx,Fy\n0,1,2\n0.001,1,2\n", "t/grf.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "t/grf.csv");
    EXPECT_NE(std::string(e.what()).find("missing required column 'Fz'"), std::string::npos);
  }
}

TEST(MarkersCsv, GroupsAxesByName) {
  const auto r = parse_markers_csv(
      "time,trunk_x,trunk_y,trunk_z,LH_x,LH_y,LH_z\n"
      "0,1,2,3,4,5,6\n"
      "0.01,1.5,2,3,,5,6\n",
      "markers.csv");
  EXPECT_DOUBLE_EQ(r.rate_hz, 100.0);
  ASSERT_EQ(r.names.size(), 2u);
  EXPECT_EQ(r.names[0], "trunk");
  EXPECT_EQ(r.names[1], "LH");
  EXPECT_DOUBLE_EQ(r.positions_m[0](1, 0), 1.5);
  EXPECT_DOUBLE_EQ(r.positions_m[1](0, 2), 6.0);
  // One missing coordinate makes the whole sample missing.
  EXPECT_TRUE(std::isnan(r.positions_m[1](1, 0)));
  EXPECT_TRUE(std::isnan(r.positions_m[1](1, 2)));
}

TEST(MarkersCsv, IncompleteMarkerIsAnError) {
  try {
    parse_markers_csv("time,LH_x,LH_y\n0,1,2\n1,1,2\n", "markers.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "markers.csv:1: marker 'LH' has no column 'LH_z': a marker needs all three of "
                 "_x,_y,_z");
  }
}

TEST(TrialYaml, ReadsMetaIgnoresTruthWarnsUnknown) {
  std::vector<std::string> warnings;
  const auto m = parse_trial_yaml(
      "dog: dog3\nspeed_label: slow\ntruth: {V_mps: 1.0}\ncolour: red\n", "trial.yaml", warnings);
  EXPECT_EQ(m.dog, "dog3");
  EXPECT_EQ(m.speed_label, "slow");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("trial.yaml:4: unknown key 'colour'"), std::string::npos);
}

TEST(TrialYaml, BadYamlNamesLine) {
  std::vector<std::string> warnings;
  try {
    parse_trial_yaml("dog: [a,\n", "trial.yaml", warnings);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "trial.yaml");
    EXPECT_GT(e.line(), 0);
  }
}

// Numbers that parse but cannot be a dog on a plate are reported where they are, with the
// likely cause (stages/load/plausible.hpp).
TEST(PlainTextPlausibility, ForceRateInMicrosecondsNamed) {
  try {
    parse_grf_csv("time,Fx,Fy,Fz\n0,0,0,100\n0.0000001,0,0,101\n0.0000002,0,0,102\n", "grf.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 1);
    EXPECT_EQ(e.field(), "time");
    EXPECT_NE(e.message().find("1e+07 Hz"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("seconds"), std::string::npos) << e.message();
  }
}

TEST(PlainTextPlausibility, MarkerRateLimitsAreInclusive) {
  // 5 Hz (0.2 s) is the lowest marker rate accepted, 4 Hz is refused.
  EXPECT_NO_THROW(parse_markers_csv("time,a_x,a_y,a_z\n0,0,0,0.5\n0.2,0,0,0.5\n", "m.csv"));
  EXPECT_THROW(parse_markers_csv("time,a_x,a_y,a_z\n0,0,0,0.5\n0.25,0,0,0.5\n", "m.csv"),
               InputError);
}

TEST(PlainTextPlausibility, MarkersInMillimetresNamed) {
  try {
    parse_markers_csv("time,trunk_x,trunk_y,trunk_z\n0,0.5,0.1,0.6\n0.01,512.5,100,600\n",
                      "markers.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 2);
    EXPECT_EQ(e.field(), "trunk_x");
    EXPECT_NE(e.message().find("512.5"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("millimetres"), std::string::npos) << e.message();
  }
}

// The truth block is parsed like the rest of the file and ignored: a YAML fault inside it is
// reported where it is.
TEST(TrialYaml, SyntaxErrorInsideTheTruthBlockIsReported) {
  const std::string text =
      "dog: dog1\n"
      "truth:  # generator values\n"
      "  V_mps: 0.72\n"
      "  contacts:\n"
      "    LH: [[0.1, 0.2], [0.3, 0.4]\n"
      "speed_label: slow\n";
  std::vector<std::string> warnings;
  try {
    parse_trial_yaml(text, "trial.yaml", warnings);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "trial.yaml");
    EXPECT_GE(e.line(), 5) << e.what();
    EXPECT_NE(std::string(e.what()).find("not valid YAML"), std::string::npos) << e.what();
  }
}

TEST(TrialYaml, TruthBlockIgnoredLinesAsInTheFile) {
  const std::string truth = "truth:\n  V_mps: 0.72\n  contacts:\n    LH: [[0.1, 0.2]]\n";
  std::vector<std::string> warnings;
  const auto m = parse_trial_yaml("dog: dog3\n" + truth + "speed_label: slow\ncolour: red\n",
                                  "trial.yaml", warnings);
  EXPECT_EQ(m.dog, "dog3");
  EXPECT_EQ(m.speed_label, "slow");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("trial.yaml:7: unknown key 'colour'"), std::string::npos)
      << warnings[0];
  // A fault after the block is found on its own line.
  try {
    parse_trial_yaml("dog: dog3\n" + truth + "notes: [unclosed\n", "trial.yaml", warnings);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 7) << e.what();
  }
  try {
    parse_trial_yaml("dog: dog3\n" + truth + "speed_label: [a, b]\n", "trial.yaml", warnings);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 6) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected a text value"), std::string::npos);
  }
  // An alias into an anchored truth value resolves (a mapping: not a text value).
  EXPECT_THROW(parse_trial_yaml("truth: &t\n  a: 1\nnotes: *t\n", "trial.yaml", warnings),
               InputError);
}

// The YAML corners the event parser resolves itself (stages/load/trial_yaml.cpp): aliases,
// nulls, complex keys, empty files, further documents.
TEST(TrialYaml, AliasesNullsKeysAndDocuments) {
  std::vector<std::string> w;
  // An alias to an anchored scalar is that scalar's text, inside the truth block or not.
  EXPECT_EQ(parse_trial_yaml("truth: {label: &s slow}\nspeed_label: *s\n", "t.yaml", w).speed_label,
            "slow");
  EXPECT_EQ(parse_trial_yaml("dog: &d dog2\nnotes: *d\n", "t.yaml", w).notes, "dog2");
  auto error_at = [&](const std::string& text) -> std::pair<long, std::string> {
    try {
      parse_trial_yaml(text, "t.yaml", w);
    } catch (const InputError& e) {
      return {e.line(), e.message()};
    }
    return {-1, "no error"};
  };
  const auto unknown = error_at("dog: dog1\nnotes: *nowhere\n");
  EXPECT_EQ(unknown.first, 2);
  EXPECT_NE(unknown.second.find("unknown anchor 'nowhere'"), std::string::npos) << unknown.second;
  // YAML's nulls are no text; a quoted "null" is.
  EXPECT_EQ(error_at("dog: ~\n").second, "expected a text value");
  EXPECT_EQ(error_at("dog:\nnotes: x\n").first, 1);
  EXPECT_EQ(parse_trial_yaml("dog: \"null\"\n", "t.yaml", w).dog, "null");
  EXPECT_NE(error_at("? [a, b]\n: x\n").second.find("plain text key"), std::string::npos);
  EXPECT_NE(error_at("- dog1\n").second.find("expected a mapping"), std::string::npos);
  // Empty or comment-only files have no metadata; only the first document is read.
  EXPECT_EQ(parse_trial_yaml("", "t.yaml", w).dog, "");
  EXPECT_EQ(parse_trial_yaml("# nothing\n", "t.yaml", w).dog, "");
  EXPECT_EQ(parse_trial_yaml("dog: a\n---\ndog: b\n", "t.yaml", w).dog, "a");
}

TEST(TrialYaml, BundledSampleParsesToTheSameMeta) {
  const std::string path =
      std::string(QUADWALK_SOURCE_DIR) + "/sample_trials/dog1/trial_01/trial.yaml";
  const std::string text = quadwalk::read_file_bytes(path);
  std::vector<std::string> w1;
  const auto m = parse_trial_yaml(text, path, w1);
  EXPECT_EQ(m.dog, "dog1");
  EXPECT_EQ(m.speed_label, "very slow");
  EXPECT_NE(m.notes.find("synthetic trial"), std::string::npos);
  EXPECT_TRUE(w1.empty());
}
