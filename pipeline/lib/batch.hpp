#pragma once
// The study batch: every trial of every dog through every stage, in
// parallel worker processes (HDF5 is not thread-safe in Debian's build, and
// a process per trial also means one crashing trial cannot take the batch
// down). Results come back in the jobs' order whatever the number of
// workers, so the summaries are byte-identical for any -j.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "pipeline/lib/config.hpp"
#include "pipeline/lib/trial_runner.hpp"

namespace quadwalk {

struct BatchJob {
  const DogConfig* dog = nullptr;
  std::filesystem::path trial_dir;
};

struct BatchOptions {
  std::filesystem::path out_dir = "out";  // trial files go to out_dir/<dog>/<trial>.h5
  int jobs = 1;                           // worker processes at once
  bool force = false;                     // recompute every stage
};

struct BatchResult {
  std::vector<TrialRun> runs;  // one per job, in job order
  int failed = 0;
  int workers_started = 0;  // worker processes forked (none for -j 1 or nothing to compute)
};

// Every trial of the study, dogs in the study's order, trials sorted by
// folder name. Throws ConfigError for a dog whose glob matches nothing.
std::vector<BatchJob> study_jobs(const StudyConfig& study);

// Every fig3_trials entry of the study names one of `jobs` (all the study's trials, before any
// --shard): else a ConfigError naming the study file, the entry's line and the nearest trial.
void check_fig3_trials(const StudyConfig& study, const std::vector<BatchJob>& jobs);

// The K-th (1-based) of N deterministic slices of `jobs`: job i belongs to
// shard (i mod N) + 1.
std::vector<BatchJob> shard_of(const std::vector<BatchJob>& jobs, int k, int n);

// The study's trials that have no trial file in out_dir (OUT/<dog>/<trial>.h5, the file
// process_trial leaves complete or not at all), in job order: those of a shard that was
// cancelled, timed out or never ran. A failed trial has a file (its row says why).
std::vector<BatchJob> jobs_without_result(const std::vector<BatchJob>& jobs,
                                          const std::filesystem::path& out_dir);

// Called in the parent after each trial finishes (for progress and logs):
// (index of the job, number done so far, the run).
using BatchProgress = std::function<void(std::size_t, std::size_t, const TrialRun&)>;

BatchResult run_batch(const std::vector<BatchJob>& jobs, const BatchOptions& options,
                      const BatchProgress& progress = {});

}  // namespace quadwalk
