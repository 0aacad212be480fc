// Issue 14: the command line's edges: help, unknown commands, -j, -q with -v, warnings shown by
// default, exit statuses, and the hints that name a unit or sign slip (docs/robustness.md,
// "Safety: names, commands and set-up"; the exit statuses: docs/spec/interface.md).

#include <gtest/gtest.h>

#include <cmath>

#include "stages/common/constants.hpp"
#include "stages/model/limit.hpp"
#include "stages/model/model_stage.hpp"
#include "tests/safety/safety_support.hpp"

using namespace quadwalk;
using namespace quadwalk::safety;

TEST(SafetyCli, HelpListsEveryCommand) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  const Result r = run_quadwalk_split({"help"}, tmp / "logs");
  EXPECT_EQ(r.status, 0);
  for (const char* c : {"run", "trial", "summarize", "simulate", "limit", "params", "help"}) {
    EXPECT_NE(r.out.find(std::string("\n  ") + c), std::string::npos) << c << "\n" << r.out;
  }
  const Result run = run_quadwalk_split({"help", "run"}, tmp / "logs");
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("--shard"), std::string::npos) << run.out;
}

TEST(SafetyCli, UnknownCommandSaysWhichWasMeant) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  for (const auto& [word, meant] : std::vector<std::pair<std::string, std::string>>{
           {"rn", "run"}, {"summarise", "summarize"}, {"simualte", "simulate"}}) {
    const Result r = run_quadwalk_split({word, "x"}, tmp / "logs");
    EXPECT_EQ(r.status, 2) << word;
    EXPECT_NE(r.err.find("unknown command '" + word + "'; did you mean '" + meant + "'?"),
              std::string::npos)
        << r.err;
  }
  EXPECT_EQ(run_quadwalk_split({"help", "rnu"}, tmp / "logs").status, 2);
}

TEST(SafetyCli, JobsBelowOneAndQuietWithVerboseAreRefused) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path study = write_small_study(tmp.path());
  const fs::path out = tmp / "out";
  for (const auto& bad : std::vector<std::vector<std::string>>{
           {"-j", "0"}, {"-j", "-3"}, {"-j", "two"}, {"-q", "-v"}}) {
    std::vector<std::string> args = {"run", study.string(), "-o", out.string()};
    args.insert(args.end(), bad.begin(), bad.end());
    const Result r = run_quadwalk_split(args, tmp / "logs");
    EXPECT_EQ(r.status, 2) << bad[0] << " " << bad[1];
    EXPECT_FALSE(fs::exists(out)) << "refused, but something was written";
  }
  EXPECT_NE(run_quadwalk_split({"run", study.string(), "-j", "0"}, tmp / "logs")
                .err.find("at least 1, got '0'"),
            std::string::npos);
  EXPECT_NE(
      run_quadwalk_split({"run", study.string(), "-q", "-v"}, tmp / "logs").err.find("excludes"),
      std::string::npos);
}

// A trial.yaml key the reader does not know is a warning of the reader: shown without -v.
TEST(SafetyCli, ReaderWarningsAreShownByDefault) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  fs::create_directories(tmp / "trials");
  fs::copy(source_dir() / "sample_trials/dog3/trial_01", tmp / "trials/trial_01",
           fs::copy_options::recursive);
  write_text(tmp / "trials/trial_01/trial.yaml",
             read_text(tmp / "trials/trial_01/trial.yaml") + "colour: brown\n");
  write_text(tmp / "dog.yaml", dog3_yaml("dog3", "trials/*"));
  const std::vector<std::string> args = {
      "run", (tmp / "dog.yaml").string(), "-o", (tmp / "out").string(), "-j", "1", "--no-figures"};
  const Result r = run_quadwalk_split(args, tmp / "logs");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("dog3/trial_01: " + (tmp / "trials/trial_01/trial.yaml").string()),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("unknown key 'colour'"), std::string::npos) << r.err;
  std::vector<std::string> quiet = args;
  quiet.push_back("-q");
  quiet.push_back("--force");
  const Result q = run_quadwalk_split(quiet, tmp / "logs");
  EXPECT_EQ(q.status, 0);
  EXPECT_EQ(q.err, "");
}

// A trial that fails is exit 1, the configuration's fault exit 2 (docs/spec/interface.md).
TEST(SafetyCli, ExitStatusesOneForATrialTwoForTheConfiguration) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  fs::create_directories(tmp / "trials");
  fs::copy(source_dir() / "sample_trials/dog3/trial_01", tmp / "trials/trial_01",
           fs::copy_options::recursive);
  write_text(tmp / "trials/trial_01/grf.csv", "time,Fx,Fy,Fz\n0,1,2,x\n");
  write_text(tmp / "dog.yaml", dog3_yaml("dog3", "trials/*"));
  const Result failed = run_quadwalk_split(
      {"run", (tmp / "dog.yaml").string(), "-o", (tmp / "out").string(), "-j", "1", "--no-figures"},
      tmp / "logs");
  EXPECT_EQ(failed.status, 1) << failed.err;
  EXPECT_NE(failed.err.find("grf.csv:2:4: field 'Fz'"), std::string::npos) << failed.err;
  const Result trial =
      run_quadwalk_split({"trial", (tmp / "trials/trial_01").string(), "--dog",
                          (tmp / "dog.yaml").string(), "-o", (tmp / "out1").string()},
                         tmp / "logs");
  EXPECT_EQ(trial.status, 1);
  const Result no_file = run_quadwalk_split({"run", (tmp / "missing.yaml").string()}, tmp / "logs");
  EXPECT_EQ(no_file.status, 2);
  EXPECT_NE(no_file.err.find("missing.yaml: cannot open the file"), std::string::npos)
      << no_file.err;
}

// hindlimb_m: 46 is centimetres: a range check at the file's line and column, with the hint.
TEST(SafetyCli, ImplausibleMorphologyNamesTheUnitSlip) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path dog = tmp / "dog.yaml";
  const std::string good = dog3_yaml("dog3", "trials/*");
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"hindlimb_m: 0.46", "hindlimb_m: 46",
       ":5:13: key 'hindlimb_m': 46 m is not plausible: "
       "expected 0.05-1.5 m for a dog; is it in "
       "centimetres? 0.46 m"},
      {"back_m: 0.52", "back_m: 520",
       ":6:9: key 'back_m': 520 m is not plausible: expected "
       "0.05-1.5 m for a dog; is it in millimetres? 0.52 m"},
      {"mass_kg: 21.7", "mass_kg: 21700",
       ":4:10: key 'mass_kg': 21700 kg is not plausible: "
       "expected 0.5-150 kg for a dog; is it in grams? 21.7 kg"},
      {"forelimb_m: 0.47", "forelimb_m: 0.001",
       ":7:13: key 'forelimb_m': 0.001 m is not "
       "plausible: expected 0.05-1.5 m for a dog"}};
  for (const auto& [from, to, message] : cases) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    write_text(dog, text);
    const Result r =
        run_quadwalk_split({"run", dog.string(), "-o", (tmp / "out").string()}, tmp / "logs");
    EXPECT_EQ(r.status, 2) << to;
    EXPECT_NE(r.err.find(dog.string() + message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(tmp / "out"));
  }
}

// Past the walking limit: the warning carries the limit's Froude number, the one `quadwalk
// limit` gives for the trial's morphology, theta_hind and phase.
TEST(SafetyCli, ModelPastTheWalkingLimitWarnsWithTheLimitsFroudeNumber) {
  model::Morphology m;
  m.mass_kg = 21.7;
  m.p = 0.6;
  const double theta = 25.0 * pi / 180.0, phase = 15.0;
  MatchedModel run;
  run.theta_hind_rad = theta;
  run.phase_geom_pct = phase;
  run.az_min_mps2 = -10.5;
  EXPECT_EQ(walking_limit_warning(run), "") << "no limit found: within it";
  run.froude_limit = model::froude_limit(m, theta, phase);
  ASSERT_TRUE(std::isfinite(run.froude_limit) && run.froude_limit > 0.0);
  char limit[32];
  std::snprintf(limit, sizeof limit, "%.3g", run.froude_limit);
  const std::string w = walking_limit_warning(run);
  EXPECT_NE(w.find("past the walking limit"), std::string::npos) << w;
  EXPECT_NE(w.find("-10.5 m/s^2"), std::string::npos) << w;
  EXPECT_NE(w.find("theta_hind 25.0 deg and phase 15.0 %"), std::string::npos) << w;
  EXPECT_NE(w.find("above Froude number " + std::string(limit)), std::string::npos) << w;
}
