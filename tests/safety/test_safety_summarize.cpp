// Issue 14: `quadwalk summarize` reads the study the runs recorded, skips what is no trial file
// of it, and validates the Fig. 3 list (docs/robustness.md, "Safety: names, commands and
// set-up").

#include <gtest/gtest.h>

#include "tests/safety/safety_support.hpp"

using namespace quadwalk;
using namespace quadwalk::safety;

namespace {

// The small study run whole into `out`, figures not drawn (the tables are what is compared).
void run_whole(const quadwalk::testing::TempDir& tmp, const fs::path& study, const fs::path& out) {
  const Result r = run_quadwalk_split(
      {"run", study.string(), "-o", out.string(), "-j", "2", "-q", "--no-figures"}, tmp / "logs");
  ASSERT_EQ(r.status, 0) << r.err;
}

const std::vector<std::string> kTables = {"trials.csv", "table1.csv", "fig4_fits.csv",
                                          "fig4_data.csv"};

int n_trials_of(const std::string& table1, const std::string& dog) {
  const auto at = table1.find("\n" + dog + ",");
  std::stringstream row(table1.substr(at + 1, table1.find('\n', at + 1) - at - 1));
  std::string field;
  for (int i = 0; i < 8; ++i) std::getline(row, field, ',');  // n_trials is the 8th column
  return std::stoi(field);
}

}  // namespace

// After two shards, summarize alone (no study given) knows the study's name, its Fig. 3 list
// and its trials: the tables are the whole run's, byte for byte.
TEST(SafetySummarize, AfterShardsTheRecordedStudyGivesTheWholeRunsTables) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path study = write_small_study(tmp.path());
  run_whole(tmp, study, tmp / "whole");
  const fs::path out = tmp / "sharded";
  for (const char* k : {"1/2", "2/2"}) {
    const Result r = run_quadwalk_split(
        {"run", study.string(), "-o", out.string(), "--shard", k, "-q"}, tmp / "logs");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const Result r = run_quadwalk_split({"summarize", out.string()}, tmp / "logs");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  for (const auto& t : kTables) {
    EXPECT_EQ(read_text(out / "summary" / t), read_text(tmp / "whole/summary" / t)) << t;
  }
  const std::string report = read_text(out / "summary/report.html");
  EXPECT_NE(report.find("quadwalk study: small-study"), std::string::npos);
  EXPECT_NE(report.find("Fig. 3: dog3/trial_01"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "summary/fig3_dog3_trial_01.gp"));
}

// Garbage named *.h5, a stray copy of a trial file (another name; another dog's folder) and the
// file of a trial the study does not have: each reported, none counted.
TEST(SafetySummarize, GarbageCopiesAndForeignFilesAreReportedNotCounted) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path study = write_small_study(tmp.path());
  const fs::path out = tmp / "out";
  run_whole(tmp, study, out);
  std::map<std::string, std::string> undisturbed;
  for (const auto& t : kTables) undisturbed[t] = read_text(out / "summary" / t);
  const std::string table1 = read_text(out / "summary/table1.csv");
  ASSERT_EQ(n_trials_of(table1, "dog3"), 3);

  write_text(out / "dog3/garbage.h5", "not HDF5 at all\n");
  write_text(out / "dog3/empty.h5", "");
  fs::copy_file(out / "dog3/trial_01.h5", out / "dog3/trial_01 (copy).h5");
  fs::copy_file(out / "dog3/trial_02.h5", out / "dog1/trial_08.h5");
  fs::copy_file(out / "dog3/trial_03.h5", out / "dog3/trial_09.h5");  // renamed, no such trial
  const Result r = run_quadwalk_split({"summarize", out.string(), "--force"}, tmp / "logs");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const std::string f : {"garbage.h5", "empty.h5", "trial_01 (copy).h5"}) {
    EXPECT_NE(r.err.find("warning: skipped " + (out / "dog3" / f).string() + ": "),
              std::string::npos)
        << f << "\n"
        << r.err;
  }
  EXPECT_NE(r.err.find("garbage.h5: not a readable HDF5 trial file"), std::string::npos);
  EXPECT_NE(r.err.find("skipped " + (out / "dog1/trial_08.h5").string() +
                       ": it holds the trial dog3/trial_02, whose file is " +
                       (out / "dog3/trial_02.h5").string()),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("6 trials (0 failed)"), std::string::npos) << r.err;
  for (const auto& t : kTables) EXPECT_EQ(read_text(out / "summary" / t), undisturbed.at(t)) << t;
  EXPECT_EQ(n_trials_of(read_text(out / "summary/table1.csv"), "dog3"), 3);

  // A trial file of the dog at its own place that the study does not list (an older study's).
  fs::remove(out / "dog3/trial_09.h5");
  const fs::path more = tmp / "more";
  fs::create_directories(more);
  fs::copy(source_dir() / "sample_trials/dog3/trial_04", more / "trial_04",
           fs::copy_options::recursive);
  write_text(tmp / "dog3_extra.yaml",
             "id: dog3\nbreed: Australian shepherd\nsex: female\n"
             "mass_kg: 21.7\nhindlimb_m: 0.46\nback_m: 0.52\nforelimb_m: 0.47\n"
             "trials: more/*\n");
  ASSERT_EQ(run_quadwalk_split({"trial", (more / "trial_04").string(), "--dog",
                                (tmp / "dog3_extra.yaml").string(), "-o", (out / "dog3").string()},
                               tmp / "logs")
                .status,
            0);
  const Result foreign = run_quadwalk_split({"summarize", out.string()}, tmp / "logs");
  ASSERT_EQ(foreign.status, 0) << foreign.err;
  EXPECT_NE(foreign.err.find("skipped " + (out / "dog3/trial_04.h5").string() +
                             ": it belongs to no trial of the study 'small-study'"),
            std::string::npos)
      << foreign.err;
  EXPECT_EQ(read_text(out / "summary/trials.csv"), undisturbed.at("trials.csv"));
}

// Without a record (an output folder of an older quadwalk): garbage is still skipped with a
// warning instead of aborting (it was an uncaught H5::FileIException, exit 134).
TEST(SafetySummarize, WithoutARecordGarbageIsSkippedNotFatal) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path out = tmp / "out";
  run_whole(tmp, write_small_study(tmp.path()), out);
  const std::string rows = read_text(out / "summary/trials.csv");
  fs::remove_all(out / ".quadwalk");
  write_text(out / "dog3/garbage.h5", "\x89HDF\r\n garbage");
  const Result r =
      run_quadwalk_split({"summarize", out.string(), "--study", "small-study"}, tmp / "logs");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("skipped " + (out / "dog3/garbage.h5").string()), std::string::npos);
  EXPECT_EQ(read_text(out / "summary/trials.csv"), rows);
  EXPECT_NE(read_text(out / "summary/report.html").find("quadwalk study: small-study"),
            std::string::npos);
}

TEST(SafetySummarize, AStudyFileGivenWithStudyStandsInForTheRecord) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path study = write_small_study(tmp.path());
  const fs::path out = tmp / "out";
  run_whole(tmp, study, out);
  const std::string rows = read_text(out / "summary/trials.csv");
  fs::remove_all(out / ".quadwalk");
  fs::copy_file(out / "dog3/trial_01.h5", out / "dog3/trial_01.h5.h5");
  const Result r =
      run_quadwalk_split({"summarize", out.string(), "--study", study.string()}, tmp / "logs");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("skipped " + (out / "dog3/trial_01.h5.h5").string()), std::string::npos);
  EXPECT_EQ(read_text(out / "summary/trials.csv"), rows);
}

TEST(SafetySummarize, AFig3TypoIsAnErrorNamingTheEntry) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  // In the study file: exit 2 at run, naming the file, the entry's line and the nearest trial.
  const fs::path typo = write_small_study(tmp.path(), "\n  - dog3/trial_01\n  - dog3/trial_1");
  const Result r =
      run_quadwalk_split({"run", typo.string(), "-o", (tmp / "out").string()}, tmp / "logs");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(typo.string() + ":5: key 'fig3_trials': 'dog3/trial_1' matches no trial "
                                       "of the study; did you mean 'dog3/trial_01'?"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(tmp / "out"));
  const fs::path nodog = write_small_study(tmp.path(), "[dog33/trial_01]");
  const Result r2 =
      run_quadwalk_split({"run", nodog.string(), "-o", (tmp / "out").string()}, tmp / "logs");
  EXPECT_EQ(r2.status, 2);
  EXPECT_NE(r2.err.find("no dog 'dog33' in the study; did you mean 'dog3'?"), std::string::npos)
      << r2.err;

  // On summarize's command line.
  const fs::path out = tmp / "out2";
  run_whole(tmp, write_small_study(tmp.path()), out);
  const auto before = snapshot(out);
  const Result r3 =
      run_quadwalk_split({"summarize", out.string(), "--fig3", "dog3/trail_02"}, tmp / "logs");
  EXPECT_EQ(r3.status, 2);
  EXPECT_NE(r3.err.find("key '--fig3': 'dog3/trail_02' matches no trial in " + out.string() +
                        "; did you mean 'dog3/trial_02'?"),
            std::string::npos)
      << r3.err;
  EXPECT_EQ(snapshot(out), before);
}
