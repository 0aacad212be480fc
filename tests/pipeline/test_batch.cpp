// The batch's worker processes (pipeline/lib/batch.cpp): every job gets exactly one result, in
// job order, whatever the number of workers; a worker killed in the middle of a trial costs
// that trial only (reported as the worker's crash), a new worker takes the jobs left, and the
// next run gives the lost trial its result; no worker outlives its batch; trials found up to
// date before any worker is needed cost none.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "pipeline/lib/batch.hpp"
#include "pipeline/lib/summary.hpp"
#include "tests/pipeline/trial_fixture.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using quadwalk::testing::TempDir;

namespace {

// One dog with `n` copies of the bundled sample trials dog3/trial_01..03 (renamed
// trial_01..n), in the test's fresh temporary folder `tmp`.
fs::path make_study(const TempDir& tmp, int n) {
  const fs::path root = tmp.path();
  const fs::path src = fixture::source_dir() / "sample_trials/dog3";
  for (int i = 1; i <= n; ++i) {
    char dir[32];
    std::snprintf(dir, sizeof dir, "trial_%02d", i);
    char from[32];
    std::snprintf(from, sizeof from, "trial_%02d", 1 + (i - 1) % 3);
    fs::create_directories(root / "trials");
    fs::copy(src / from, root / "trials" / dir, fs::copy_options::recursive);
  }
  fixture::write_text(root / "dog.yaml",
                      "id: dogA\nbreed: Collie\nsex: male\nmass_kg: 21.7\nhindlimb_m: 0.46\n"
                      "back_m: 0.52\nforelimb_m: 0.47\ntrials: trials/*\n");
  fixture::write_text(root / "study.yaml", "study: batch\ndogs: [dog.yaml]\n");
  return root;
}

// The processes whose parent is this one (the batch's workers), from /proc.
std::vector<pid_t> child_processes() {
  std::vector<pid_t> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "stat");
    std::string stat;
    std::getline(in, stat);
    // pid (comm) state ppid ...: comm may hold spaces, so read after its closing bracket.
    const std::size_t close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 1));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == ::getpid() && state != 'Z') out.push_back(static_cast<pid_t>(std::stoi(name)));
  }
  return out;
}

// The batch's summary rows, in job order, as text.
std::vector<std::string> rows_of(const BatchResult& r) {
  std::vector<std::string> out;
  for (const auto& run : r.runs) out.push_back(summary_json(run.summary).dump());
  return out;
}

TEST(Batch, EveryJobGetsOneResultInJobOrderForAnyNumberOfWorkers) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path root = make_study(tmp, 7);
  const StudyConfig study = load_run_config(root / "study.yaml");
  const std::vector<BatchJob> jobs = study_jobs(study);
  ASSERT_EQ(jobs.size(), 7u);
  std::vector<std::string> reference;
  for (const int j : {1, 2, 3, 9}) {  // 9: more workers than jobs
    BatchOptions opt;
    opt.out_dir = root / ("out_j" + std::to_string(j));
    opt.jobs = j;
    std::multiset<std::size_t> reported;
    const BatchResult r = run_batch(
        jobs, opt, [&](std::size_t i, std::size_t, const TrialRun&) { reported.insert(i); });
    EXPECT_EQ(r.failed, 0) << "-j " << j;
    ASSERT_EQ(r.runs.size(), jobs.size());
    EXPECT_EQ(reported.size(), jobs.size()) << "-j " << j << ": one progress call per job";
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      EXPECT_EQ(reported.count(i), 1u) << "-j " << j << " job " << i;
      EXPECT_EQ(r.runs[i].summary.trial, trial_name(jobs[i].trial_dir)) << "-j " << j;
      EXPECT_TRUE(fs::exists(r.runs[i].h5_file)) << r.runs[i].h5_file;
      // The trial format's place for it: OUT/<dog>/<trial>.h5.
      EXPECT_EQ(r.runs[i].h5_file,
                opt.out_dir / jobs[i].dog->id / (trial_name(jobs[i].trial_dir) + ".h5"));
    }
    const std::vector<std::string> rows = rows_of(r);
    if (reference.empty()) reference = rows;
    EXPECT_EQ(rows, reference) << "-j " << j << " gave other results than -j 1";
  }
}

// Every worker is reaped before run_batch returns: this process has no child left, not even a
// zombie (waitpid would return one), after batches with fewer, as many and more workers than
// jobs, and after a progress callback that throws.
TEST(Batch, NoWorkerOutlivesItsBatch) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path root = make_study(tmp, 5);
  const StudyConfig study = load_run_config(root / "study.yaml");
  const std::vector<BatchJob> jobs = study_jobs(study);
  ASSERT_EQ(jobs.size(), 5u);
  for (const int j : {2, 5, 8}) {
    BatchOptions opt;
    opt.out_dir = root / "out";
    opt.jobs = j;
    opt.force = true;
    const BatchResult r = run_batch(jobs, opt);
    EXPECT_EQ(r.failed, 0) << "-j " << j;
    errno = 0;
    EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1) << "-j " << j << ": a child is left";
    EXPECT_EQ(errno, ECHILD) << "-j " << j;
  }
  BatchOptions opt;
  opt.out_dir = root / "out";
  opt.jobs = 2;
  opt.force = true;
  EXPECT_THROW(run_batch(jobs, opt,
                         [](std::size_t, std::size_t, const TrialRun&) {
                           throw std::runtime_error("progress callback fails");
                         }),
               std::runtime_error);
  errno = 0;
  EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1) << "after a throwing callback: a child is left";
  EXPECT_EQ(errno, ECHILD);
  fs::remove_all(root);
}

// The leading up-to-date trials are reported by the batch's own process: a study with nothing
// to compute starts no worker; one whose last file is gone starts one, for that trial; one
// whose first file is gone hands every trial to workers (those after it still up to date).
// Every row is the same as the first run's.
TEST(Batch, LeadingUpToDateTrialsNeedNoWorker) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path root = make_study(tmp, 5);
  const StudyConfig study = load_run_config(root / "study.yaml");
  const std::vector<BatchJob> jobs = study_jobs(study);
  ASSERT_EQ(jobs.size(), 5u);
  BatchOptions opt;
  opt.out_dir = root / "out";
  opt.jobs = 2;
  const BatchResult first = run_batch(jobs, opt);
  ASSERT_EQ(first.failed, 0);
  EXPECT_EQ(first.workers_started, 2);

  const BatchResult current = run_batch(jobs, opt);
  EXPECT_EQ(current.workers_started, 0);
  for (const auto& run : current.runs) EXPECT_TRUE(run.up_to_date) << run.summary.trial;
  EXPECT_EQ(rows_of(current), rows_of(first));

  fs::remove(first.runs[4].h5_file);
  const BatchResult last_gone = run_batch(jobs, opt);
  EXPECT_EQ(last_gone.workers_started, 1);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_TRUE(last_gone.runs[i].up_to_date) << i;
  EXPECT_FALSE(last_gone.runs[4].up_to_date);
  EXPECT_TRUE(fs::exists(first.runs[4].h5_file));
  EXPECT_EQ(rows_of(last_gone), rows_of(first));

  fs::remove(first.runs[0].h5_file);
  const BatchResult first_gone = run_batch(jobs, opt);
  EXPECT_EQ(first_gone.workers_started, 2);
  EXPECT_FALSE(first_gone.runs[0].up_to_date);
  for (std::size_t i = 1; i < 5; ++i) EXPECT_TRUE(first_gone.runs[i].up_to_date) << i;
  EXPECT_EQ(rows_of(first_gone), rows_of(first));

  opt.force = true;
  const BatchResult forced = run_batch(jobs, opt);
  EXPECT_EQ(forced.workers_started, 2);
  for (const auto& run : forced.runs) EXPECT_FALSE(run.up_to_date) << run.summary.trial;
  EXPECT_EQ(rows_of(forced), rows_of(first));
}

TEST(Batch, AWorkerKilledMidTrialCostsThatTrialOnlyAndTheNextRunRecomputesIt) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path root = make_study(tmp, 12);
  const StudyConfig study = load_run_config(root / "study.yaml");
  const std::vector<BatchJob> jobs = study_jobs(study);
  BatchOptions opt;
  opt.out_dir = root / "out";
  opt.jobs = 2;
  opt.force = true;
  // A worker is between trials only for microseconds, so a kill almost always lands inside
  // one; a kill that landed between trials (no trial lost) is retried.
  BatchResult r;
  int lost = 0;
  for (int attempt = 0; attempt < 5 && lost == 0; ++attempt) {
    bool killed = false;
    r = run_batch(jobs, opt, [&](std::size_t, std::size_t done, const TrialRun&) {
      if (killed || done != 2) return;
      const std::vector<pid_t> workers = child_processes();
      ASSERT_FALSE(workers.empty());
      ::kill(workers.front(), SIGKILL);
      killed = true;
    });
    ASSERT_TRUE(killed);
    ASSERT_EQ(r.runs.size(), jobs.size());
    lost = r.failed;
  }
  ASSERT_EQ(lost, 1) << "one SIGKILLed worker: exactly its trial is lost";
  std::size_t lost_job = jobs.size();
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const TrialSummary& s = r.runs[i].summary;
    EXPECT_EQ(s.trial, trial_name(jobs[i].trial_dir));
    if (s.ok()) {
      EXPECT_TRUE(fs::exists(r.runs[i].h5_file)) << s.trial;
      continue;
    }
    lost_job = i;
    EXPECT_TRUE(s.status == "failed: worker crashed (signal 9) while processing this trial" ||
                s.status == "failed: worker stopped while processing this trial")
        << s.status;
    EXPECT_TRUE(s.numbers.empty()) << "a failed trial's row carries no numbers";
  }
  ASSERT_LT(lost_job, jobs.size());
  errno = 0;
  EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1) << "the killed worker or another is unreaped";
  EXPECT_EQ(errno, ECHILD);
  // The trials after the kill were done by the replacement worker and the survivor: all ok
  // (checked above). The next run (no --force) finds every other trial up to date and gives
  // the lost one its result (recomputed, or up to date when the kill came after its file was
  // complete but before its report).
  opt.force = false;
  const BatchResult again = run_batch(jobs, opt);
  EXPECT_EQ(again.failed, 0);
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (i != lost_job) {
      EXPECT_TRUE(again.runs[i].up_to_date) << "job " << i;
    }
  }
}

}  // namespace
