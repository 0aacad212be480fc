// `quadwalk run` on a tiny two-dog study made in a temporary folder from the
// bundled sample trials, one of them broken: exit status, the summary
// tables against values computed here independently (process_trial per
// trial, means and s.d. by hand), determinism across -j, and re-runs.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <sstream>

#include "pipeline/lib/subprocess.hpp"
#include "pipeline/lib/trial_runner.hpp"
#include "tests/pipeline/trial_fixture.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using quadwalk::testing::TempDir;

namespace {

struct TinyStudy {
  TempDir tmp;  // holds root; removed with the study
  fs::path root;
  fs::path study_file;
};

// dogA: trial_01, trial_02 (good); dogB: trial_03 (good), trial_09 (broken:
// no markers.csv).
TinyStudy make_tiny_study(const std::string& name) {
  TinyStudy s{TempDir("study_" + name), {}, {}};
  s.root = s.tmp.path();
  const fs::path src = fixture::source_dir() / "sample_trials/dog3";
  fs::create_directories(s.root / "trials/dogA");
  fs::create_directories(s.root / "trials/dogB");
  fs::copy(src / "trial_01", s.root / "trials/dogA/trial_01", fs::copy_options::recursive);
  fs::copy(src / "trial_02", s.root / "trials/dogA/trial_02", fs::copy_options::recursive);
  fs::copy(src / "trial_03", s.root / "trials/dogB/trial_03", fs::copy_options::recursive);
  fs::create_directories(s.root / "trials/dogB/trial_09");
  fs::copy(src / "trial_01/grf.csv", s.root / "trials/dogB/trial_09/grf.csv");
  const std::string morph = "mass_kg: 21.7\nhindlimb_m: 0.46\nback_m: 0.52\nforelimb_m: 0.47\n";
  fixture::write_text(s.root / "dogA.yaml",
                      "id: dogA\nbreed: Collie\nsex: male\n" + morph + "trials: trials/dogA/*\n");
  fixture::write_text(s.root / "dogB.yaml", "id: dogB\nbreed: Whippet\nsex: female\n" + morph +
                                                "trials: trials/dogB/*\n");
  s.study_file = s.root / "study.yaml";
  fixture::write_text(s.study_file,
                      "study: tiny\ndogs: [dogA.yaml, dogB.yaml]\n"
                      "defaults:\n  filter: {cutoff_hz: 25}\n"
                      "fig3_trials: [dogA/trial_01]\n");
  return s;
}

struct Result {
  int status = -1;
  std::string output;
};

// quadwalk with `args` (split at spaces: the tests' paths have none), started without a shell
// (pipeline/lib/subprocess.hpp), after `prefix` (e.g. {"env", "PATH=/nonexistent"}).
Result run_cli(const std::string& args, std::vector<std::string> prefix = {}) {
  prefix.push_back(QUADWALK_BINARY);
  std::istringstream in(args);
  for (std::string a; in >> a;) prefix.push_back(a);
  const ProcessResult r = run_process(prefix);
  return {r.exit_status, r.out + r.err};
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(fixture::read_text(p));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::string cur;
    bool quoted = false;
    for (char c : line) {
      if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted) {
        f.push_back(cur);
        cur.clear();
      } else
        cur += c;
    }
    f.push_back(cur);
    rows.push_back(f);
  }
  return rows;
}

double sd(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m += x / static_cast<double>(v.size());
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace

TEST(StudyRun, TablesMatchIndependentValuesAndBrokenTrialFails) {
  const TinyStudy s = make_tiny_study("tables");
  const fs::path out = s.root / "out";
  const Result r = run_cli("run " + s.study_file.string() + " -o " + out.string() + " -j 2");
  EXPECT_EQ(r.status, 1) << r.output;  // one trial failed
  EXPECT_NE(r.output.find("dogB/trial_09 failed:"), std::string::npos) << r.output;

  // Independent values: each trial through process_trial in-process.
  const DogConfig dogA = load_dog_file(s.root / "dogA.yaml");
  std::vector<double> theta, phase;
  for (const char* t : {"trial_01", "trial_02"}) {
    const TrialRun run = process_trial(s.root / "trials/dogA" / t, dogA, s.root / "independent");
    ASSERT_EQ(run.summary.status, "ok");
    theta.push_back(*run.summary.number("theta_hind_deg"));
    phase.push_back(*run.summary.number("phase_pct"));
  }

  const auto trials = read_csv(out / "summary/trials.csv");
  ASSERT_EQ(trials.size(), 5u);  // header + 4 trials, in study order
  EXPECT_EQ(trials[1][0] + "/" + trials[1][1], "dogA/trial_01");
  EXPECT_EQ(trials[4][0] + "/" + trials[4][1], "dogB/trial_09");
  EXPECT_EQ(trials[1][2], "ok");
  EXPECT_EQ(trials[4][2].rfind("failed: ", 0), 0u);
  EXPECT_EQ(trials[4][4], "");  // no numbers for a failed trial
  EXPECT_NEAR(std::stod(trials[1][7]), theta[0], 1e-4);

  const auto t1 = read_csv(out / "summary/table1.csv");
  ASSERT_EQ(t1.size(), 3u);
  EXPECT_EQ(t1[0][0], "dog");
  EXPECT_EQ(t1[1][0], "dogA");
  EXPECT_EQ(t1[1][1], "Collie");
  EXPECT_EQ(t1[1][3], "21.7");
  EXPECT_EQ(t1[1][7], "2");
  EXPECT_NEAR(std::stod(t1[1][8]), (theta[0] + theta[1]) / 2, 1e-4);
  EXPECT_NEAR(std::stod(t1[1][9]), sd(theta), 1e-4);
  EXPECT_NEAR(std::stod(t1[1][10]), (phase[0] + phase[1]) / 2, 1e-4);
  EXPECT_NEAR(std::stod(t1[1][11]), sd(phase), 1e-4);
  // The bootstrap intervals of the means belong to the uncertainty analysis (off here): the
  // columns are there, empty.
  EXPECT_EQ(t1[0][12], "theta_hind_lo95_deg");
  EXPECT_EQ(t1[0][15], "phase_hi95_pct");
  for (std::size_t c = 12; c <= 15; ++c) EXPECT_EQ(t1[1][c], "") << c;
  EXPECT_EQ(t1[2][7], "1");  // dogB: only the good trial counts

  for (const char* f : {"fig4_fits.csv", "fig4_data.csv", "fig4_caption.txt", "report.html",
                        "fig4.gp", "fig3_dogA_trial_01.gp"}) {
    EXPECT_TRUE(fs::exists(out / "summary" / f)) << f;
  }
  const std::string report = fixture::read_text(out / "summary/report.html");
  EXPECT_NE(report.find("dogB/trial_09"), std::string::npos);
}

TEST(StudyRun, SummariesAreByteIdenticalForAnyJobs) {
  const TinyStudy s = make_tiny_study("jobs");
  run_cli("run " + s.study_file.string() + " -o " + (s.root / "out1").string() + " -j 1");
  run_cli("run " + s.study_file.string() + " -o " + (s.root / "out2").string() + " -j 2");
  for (const char* f : {"trials.csv", "table1.csv", "fig4_fits.csv", "fig4_data.csv"}) {
    EXPECT_EQ(fixture::read_text(s.root / "out1/summary" / f),
              fixture::read_text(s.root / "out2/summary" / f))
        << f;
  }
}

TEST(StudyRun, RerunRecomputesNothingAndCutoffChangeRecomputesFromFilter) {
  const TinyStudy s = make_tiny_study("rerun");
  const fs::path out = s.root / "out";
  const std::string run = "run " + s.study_file.string() + " -o " + out.string() + " -j 2 -v";
  run_cli(run);
  const auto mtime = fs::last_write_time(out / "dogA/trial_01.h5");
  const Result again = run_cli(run);
  for (const char* t : {"dogA/trial_01", "dogA/trial_02", "dogB/trial_03"}) {
    EXPECT_NE(again.output.find(std::string(t) + " ok (up to date)"), std::string::npos)
        << again.output;
  }
  EXPECT_EQ(fs::last_write_time(out / "dogA/trial_01.h5"), mtime);

  fixture::write_text(s.study_file,
                      "study: tiny\ndogs: [dogA.yaml, dogB.yaml]\n"
                      "defaults:\n  filter: {cutoff_hz: 20}\n");
  const Result changed = run_cli(run);
  EXPECT_NE(changed.output.find("dogA/trial_01 ok; recomputed filter,events,com,energetics,model; "
                                "reused raw"),
            std::string::npos)
      << changed.output;
}

TEST(StudyRun, ConfigurationErrorsExitTwoBeforeAnyWork) {
  const TinyStudy s = make_tiny_study("config");
  fixture::write_text(s.study_file, "study: tiny\ndogs: [dogA.yaml]\ndefault:\n  filter: {}\n");
  Result r = run_cli("run " + s.study_file.string() + " -o " + (s.root / "out").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("study.yaml:3:1: key 'default': unknown key; did you mean 'defaults'?"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(s.root / "out/dogA"));

  fixture::write_text(s.root / "dogA.yaml", fixture::read_text(s.root / "dogA.yaml") + "\n");
  fixture::write_text(s.study_file, "dogs: [dogA.yaml]\n");
  fixture::write_text(s.root / "dogA.yaml",
                      "id: dogA\nmass_kg: 21.7\nhindlimb_m: 0.46\nback_m: 0.52\n"
                      "forelimb_m: 0.47\ntrials: nowhere/*\n");
  r = run_cli("run " + s.study_file.string() + " -o " + (s.root / "out").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(
      r.output.find("dogA.yaml:6: key 'trials': the glob 'nowhere/*' matches no trial folder"),
      std::string::npos)
      << r.output;

  r = run_cli("run " + s.study_file.string() + " --shard 3/2");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--shard"), std::string::npos) << r.output;
}

TEST(StudyRun, ShardsThenSummarizeEqualOneRun) {
  const TinyStudy s = make_tiny_study("shards");
  run_cli("run " + s.study_file.string() + " -o " + (s.root / "whole").string() + " -j 1");
  const std::string base = "run " + s.study_file.string() + " -o " + (s.root / "sharded").string();
  run_cli(base + " --shard 1/2");
  run_cli(base + " --shard 2/2");
  EXPECT_FALSE(fs::exists(s.root / "sharded/summary/trials.csv"));
  const Result r = run_cli("summarize " + (s.root / "sharded").string());
  EXPECT_EQ(r.status, 0) << r.output;
  for (const char* f : {"trials.csv", "table1.csv", "fig4_fits.csv"}) {
    EXPECT_EQ(fixture::read_text(s.root / "whole/summary" / f),
              fixture::read_text(s.root / "sharded/summary" / f))
        << f;
  }
}

TEST(StudyRun, WithoutGnuplotTablesDataAndScriptsAreStillWritten) {
  const TinyStudy s = make_tiny_study("nognuplot");
  const fs::path out = s.root / "out";
  // No gnuplot on this PATH.
  const Result r = run_cli("run " + s.study_file.string() + " -o " + out.string() + " -j 1");
  ASSERT_TRUE(fs::exists(out / "summary/fig4.png"));  // with gnuplot, as installed here
  fs::remove_all(out);
  const Result nognuplot = run_cli("run " + s.study_file.string() + " -o " + out.string() + " -j 1",
                                   {"env", "PATH=/nonexistent"});
  EXPECT_EQ(nognuplot.status, 1);  // the broken trial; everything else went on
  const std::string& log = nognuplot.output;
  EXPECT_NE(log.find("gnuplot not found: figure data and scripts written"), std::string::npos)
      << log;
  for (const char* f : {"trials.csv", "table1.csv", "fig4_fits.csv", "fig4_data.csv", "fig4.gp",
                        "fig3_dogA_trial_01.gp", "report.html"}) {
    EXPECT_TRUE(fs::exists(out / "summary" / f)) << f;
  }
  EXPECT_FALSE(fs::exists(out / "summary/fig4.png"));
  (void)r;
}
