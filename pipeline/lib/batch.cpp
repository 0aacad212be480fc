#include "pipeline/lib/batch.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <deque>
#include <optional>
#include <stdexcept>
#include <vector>

#include <H5public.h>

#include "pipeline/lib/interrupt.hpp"
#include "pipeline/lib/output_file.hpp"
#include "pipeline/lib/subprocess.hpp"
#include "pipeline/lib/trial_report.hpp"
#include "stages/common/errors.hpp"

namespace fs = std::filesystem;

namespace quadwalk {
namespace {

// The one way a job becomes a trial run, for the worker processes and the in-process path (-j 1)
// alike: the batch's options reach the trial the same way whatever -j is, which is what keeps
// the summaries' bytes independent of it.
TrialRun run_one(const BatchJob& job, const BatchOptions& options) {
  return process_trial(job.trial_dir, *job.dog, options.out_dir / job.dog->id,
                       TrialOptions{.force = options.force});
}

TrialRun crashed(const BatchJob& job, const std::string& why) {
  TrialRun r;
  r.summary.dog = job.dog->id;
  r.summary.trial = trial_name(job.trial_dir);
  r.summary.status = "failed: " + why;
  return r;
}

// Long-lived worker processes, forked once per batch (a process per trial would pay fork and
// HDF5's start-up on every trial). The parent hands out work: it writes job indices on a
// worker's job pipe, and the worker answers each, in order, on its result pipe with (job
// index, length, report). A worker takes its jobs one after the other, so the first job it has
// not answered is the one it is on: a worker that dies costs that trial only (the parent
// reports it, reaps the worker, gives the worker's other jobs to others and forks a new worker
// while jobs remain). When no job is left a worker's job pipe is closed; the worker reads
// end-of-file, exits, and is reaped with waitpid before run_batch returns.
//
// One job is handed to a worker at a time, when it is idle. (A second one queued ahead in its
// pipe, so that the worker need not wait for the parent between trials, made no measurable
// difference: CHANGELOG.md.)
constexpr std::size_t kJobsAhead = 1;

struct Worker {
  pid_t pid = -1;
  int job_fd = -1;                // parent -> worker: job indices
  int result_fd = -1;             // worker -> parent: reports
  std::deque<std::size_t> queue;  // jobs handed to it and not yet answered, in its order
  std::string buffer;             // report bytes read so far
};

bool write_exact(int fd, const void* p, std::size_t n) {
  const char* c = static_cast<const char*>(p);
  std::size_t done = 0;
  while (done < n) {
    const ssize_t k = ::write(fd, c + done, n - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    done += static_cast<std::size_t>(k);
  }
  return true;
}

// Reads exactly n bytes; false at end-of-file or on an error.
bool read_exact(int fd, void* p, std::size_t n) {
  char* c = static_cast<char*>(p);
  std::size_t done = 0;
  while (done < n) {
    const ssize_t k = ::read(fd, c + done, n - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    done += static_cast<std::size_t>(k);
  }
  return true;
}

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

// Waits for the process to end; its status as waitpid gives it (0 if it cannot be had).
int reap(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return 0;
  }
  return status;
}

std::string death(int status) {
  if (WIFSIGNALED(status)) {
    return "worker crashed (signal " + std::to_string(WTERMSIG(status)) +
           ") while processing this trial";
  }
  return "worker exited (status " + std::to_string(WEXITSTATUS(status)) +
         ") while processing this trial";
}

// The batch's workers. Whatever way run_batch leaves (an exception from a progress callback
// included), every worker's pipes are closed, which ends it, and it is reaped.
struct WorkerPool {
  std::vector<Worker> workers;
  WorkerPool() = default;
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  ~WorkerPool() {
    for (Worker& w : workers) {
      close_fd(w.job_fd);
      close_fd(w.result_fd);
    }
    for (const Worker& w : workers) reap(w.pid);
  }
};

// Stops every worker after SIGINT or SIGTERM: the signal passed on (a `kill` reaches the batch's
// parent only; a Ctrl-C reaches them all), so that each stops at its next stage boundary and
// removes its temporary; SIGKILL for one still running after kWorkerGrace; all reaped. Then the
// temporaries of any killed one are removed.
constexpr auto kWorkerGrace = std::chrono::seconds(5);

void stop_workers(std::vector<Worker>& workers, int sig, const std::vector<fs::path>& out_dirs) {
  for (Worker& w : workers) {
    ::kill(w.pid, sig);
    close_fd(w.job_fd);
  }
  const auto end = std::chrono::steady_clock::now() + kWorkerGrace;
  for (Worker& w : workers) {
    int status = 0;
    while (::waitpid(w.pid, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() >= end) {
        ::kill(w.pid, SIGKILL);
        reap(w.pid);
        break;
      }
      ::usleep(10000);
    }
    close_fd(w.result_fd);
  }
  workers.clear();
  for (const auto& d : out_dirs) remove_stale_temporaries(d);
}

// The worker's side: answer every job index read from job_fd until it reaches end-of-file
// (no job left, or the batch gone).
void worker_loop(const std::vector<BatchJob>& jobs, const BatchOptions& options, int job_fd,
                 int result_fd) {
  std::uint64_t i = 0;
  while (read_exact(job_fd, &i, sizeof i)) {
    if (i >= jobs.size()) break;
    throw_if_interrupted();
    std::string report;
    try {
      report = encode_report(run_one(jobs[i], options));
    } catch (const std::exception& e) {
      report = encode_report(crashed(jobs[i], e.what()));
    } catch (const Interrupted&) {
      throw;
    } catch (...) {
      report = encode_report(crashed(jobs[i], "unknown exception"));
    }
    const std::uint64_t head[2] = {i, report.size()};
    if (!write_exact(result_fd, head, sizeof head) ||
        !write_exact(result_fd, report.data(), report.size())) {
      break;  // the batch is gone
    }
  }
}

}  // namespace

std::vector<BatchJob> study_jobs(const StudyConfig& study) {
  std::vector<BatchJob> jobs;
  for (const DogConfig& dog : study.dogs) {
    for (const fs::path& dir : trial_folders(dog)) jobs.push_back({&dog, dir});
  }
  return jobs;
}

void check_fig3_trials(const StudyConfig& study, const std::vector<BatchJob>& jobs) {
  std::vector<std::string> names;
  for (const BatchJob& j : jobs) names.push_back(j.dog->id + "/" + trial_name(j.trial_dir));
  for (std::size_t i = 0; i < study.fig3_trials.size(); ++i) {
    const std::string& entry = study.fig3_trials[i];
    if (std::find(names.begin(), names.end(), entry) != names.end()) continue;
    throw ConfigError(study.file.string(), "fig3_trials",
                      "'" + printable_name(entry) +
                          "' matches no trial of the study; did you mean '" +
                          closest_key(entry, names) + "'?",
                      i < study.fig3_lines.size() ? study.fig3_lines[i] : 0);
  }
}

std::vector<BatchJob> shard_of(const std::vector<BatchJob>& jobs, int k, int n) {
  std::vector<BatchJob> out;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(n)) == k - 1) out.push_back(jobs[i]);
  }
  return out;
}

std::vector<BatchJob> jobs_without_result(const std::vector<BatchJob>& jobs,
                                          const fs::path& out_dir) {
  std::vector<BatchJob> out;
  for (const BatchJob& job : jobs) {
    std::error_code ec;
    const fs::path file = study_trial_file(out_dir, job.dog->id, trial_name(job.trial_dir));
    if (!fs::is_regular_file(file, ec)) out.push_back(job);
  }
  return out;
}

BatchResult run_batch(const std::vector<BatchJob>& jobs, const BatchOptions& options,
                      const BatchProgress& progress) {
  BatchResult result;
  result.runs.resize(jobs.size());
  std::vector<bool> finished(jobs.size(), false);
  std::size_t done = 0;
  auto finish = [&](std::size_t i, TrialRun run) {
    if (i >= jobs.size() || finished[i]) return;
    finished[i] = true;
    if (!run.summary.ok()) ++result.failed;
    result.runs[i] = std::move(run);
    ++done;
    if (progress) progress(i, done, result.runs[i]);
  };

  if (options.jobs <= 1) {
    // In-process: no fork needed for one worker. process_trial itself stops at a stage
    // boundary after a signal.
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      throw_if_interrupted();
      finish(i, run_one(jobs[i], options));
    }
    return result;
  }

  // The leading trials whose files are up to date are reported from here, one after the other
  // as -j 1 would: the check is a hash of the inputs and a read of one attribute, and a study
  // with nothing to compute then starts no worker at all (a worker's start-up, the fork and its
  // first use of memory, costs more than the check). Workers take over from the first trial
  // that needs work, to the end, up to date or not: a resumed study is current up to where it
  // stopped, a changed setting makes the first trial stale already.
  std::size_t next = 0;  // the next job never handed out
  while (!options.force && next < jobs.size()) {
    throw_if_interrupted();
    std::optional<TrialRun> current =
        up_to_date_run(jobs[next].trial_dir, *jobs[next].dog, options.out_dir / jobs[next].dog->id);
    if (!current) break;
    finish(next, std::move(*current));
    ++next;
  }
  if (next == jobs.size()) return result;

  const std::size_t n_workers =
      std::min(jobs.size() - next, static_cast<std::size_t>(std::max(1, options.jobs)));

  const ScopedIgnoreSigpipe ignore_sigpipe;
  std::vector<fs::path> out_dirs;
  for (const BatchJob& j : jobs) {
    const fs::path d = options.out_dir / j.dog->id;
    if (std::find(out_dirs.begin(), out_dirs.end(), d) == out_dirs.end()) out_dirs.push_back(d);
  }

  std::vector<std::size_t> requeued;  // jobs given back: their worker never started them
  auto jobs_left = [&] { return !requeued.empty() || next < jobs.size(); };
  auto take_job = [&]() -> std::size_t {
    if (!requeued.empty()) {
      const std::size_t i = requeued.back();
      requeued.pop_back();
      return i;
    }
    return next++;
  };

  WorkerPool pool;
  std::vector<Worker>& workers = pool.workers;
  // Each job costs at most one worker when it is lost, at most one more when its index could
  // not be written (the worker was gone) or its worker died on an earlier job: a cap
  // that no healthy batch reaches, so that workers dying before they read anything cannot
  // make the batch fork for ever.
  std::size_t spawns_left = n_workers + 2 * jobs.size();
  std::string spawn_failure;  // why the last worker could not be started
  auto spawn = [&]() -> bool {
    if (spawns_left == 0) {
      spawn_failure = "too many worker processes died";
      return false;
    }
    --spawns_left;
    int job_pipe[2], result_pipe[2];
    if (::pipe2(job_pipe, O_CLOEXEC) != 0) {
      spawn_failure = std::string("cannot start a worker process: ") + std::strerror(errno);
      return false;
    }
    if (::pipe2(result_pipe, O_CLOEXEC) != 0) {
      spawn_failure = std::string("cannot start a worker process: ") + std::strerror(errno);
      ::close(job_pipe[0]);
      ::close(job_pipe[1]);
      return false;
    }
    const pid_t pid = ::fork();
    if (pid < 0) {
      spawn_failure = std::string("cannot start a worker process: ") + std::strerror(errno);
      for (const int fd : {job_pipe[0], job_pipe[1], result_pipe[0], result_pipe[1]}) {
        ::close(fd);
      }
      return false;
    }
    if (pid == 0) {
      // The other workers' pipe ends: a worker holding another's job pipe open would keep it
      // from ever seeing end-of-file.
      for (Worker& w : workers) {
        close_fd(w.job_fd);
        close_fd(w.result_fd);
      }
      ::close(job_pipe[1]);
      ::close(result_pipe[0]);
      int code = 0;
      try {
        worker_loop(jobs, options, job_pipe[0], result_pipe[1]);
      } catch (const Interrupted& stop) {
        code = interrupted_exit_status(stop.signal);  // its temporaries are gone by now
      } catch (...) {
        code = 1;  // the job it was on is reported as lost with this status
      }
      // _exit, not exit: the parent's atexit handlers and static objects (HDF5's library state
      // among them) belong to the parent; the worker's files are all closed by now.
      ::_exit(code);
    }
    ::close(job_pipe[0]);
    ::close(result_pipe[1]);
    workers.push_back(Worker{pid, job_pipe[1], result_pipe[0], {}, {}});
    ++result.workers_started;
    return true;
  };

  // Tops the worker's queue up to kJobsAhead jobs; closes its job pipe once no job is left (it
  // still reads the indices in the pipe, then exits).
  auto hand_out = [&](Worker& w) {
    while (w.job_fd >= 0 && w.queue.size() < kJobsAhead && jobs_left()) {
      const std::size_t i = take_job();
      const std::uint64_t index = i;
      if (write_exact(w.job_fd, &index, sizeof index)) {
        w.queue.push_back(i);
      } else {
        // The worker is gone (its end-of-file on the result pipe follows); it never saw i.
        requeued.push_back(i);
        close_fd(w.job_fd);
      }
    }
    if (!jobs_left()) close_fd(w.job_fd);
  };

  for (std::size_t k = 0; k < n_workers; ++k) {
    if (!spawn()) break;
  }
  for (Worker& w : workers) hand_out(w);

  while (!workers.empty()) {
    std::vector<pollfd> pfds;
    for (const Worker& w : workers) pfds.push_back({w.result_fd, POLLIN, 0});
    const int polled = ::poll(pfds.data(), pfds.size(), -1);
    if (const int sig = interrupt_signal()) {
      stop_workers(workers, sig, out_dirs);
      throw Interrupted{sig};
    }
    if (polled < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waiting for the batch's workers: poll failed: ") +
                               std::strerror(errno));
    }
    std::vector<std::size_t> ended;  // workers whose result pipe reached end-of-file
    for (std::size_t k = 0; k < pfds.size(); ++k) {
      if (!(pfds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Worker& w = workers[k];
      char buf[65536];
      const ssize_t n = ::read(w.result_fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        ended.push_back(k);
        continue;
      }
      w.buffer.append(buf, static_cast<std::size_t>(n));
      // Every complete report in the buffer: (job index, length, the report).
      std::uint64_t head[2];
      while (w.buffer.size() >= sizeof head) {
        std::memcpy(head, w.buffer.data(), sizeof head);
        if (w.buffer.size() - sizeof head < head[1]) break;
        const std::size_t job = head[0];
        TrialRun run;
        bool known = job < jobs.size();
        if (known) {
          try {
            run = decode_report(std::string_view(w.buffer).substr(sizeof head, head[1]));
          } catch (const std::exception& e) {
            run = crashed(jobs[job], std::string("worker report unreadable: ") + e.what());
          }
        }
        w.buffer.erase(0, sizeof head + head[1]);
        const auto it = std::find(w.queue.begin(), w.queue.end(), job);
        if (it != w.queue.end()) w.queue.erase(it);
        // The worker first, so that it works while the parent records the result.
        hand_out(w);
        if (known) finish(job, std::move(run));
      }
    }
    // Highest index first, so that the indices still to erase stay valid.
    for (auto it = ended.rbegin(); it != ended.rend(); ++it) {
      Worker w = std::move(workers[*it]);
      workers.erase(workers.begin() + static_cast<std::ptrdiff_t>(*it));
      close_fd(w.job_fd);
      close_fd(w.result_fd);
      const int status = reap(w.pid);
      // The job it was on is lost; the ones behind it in its queue go to other workers.
      if (!w.queue.empty()) {
        finish(w.queue.front(), crashed(jobs[w.queue.front()], death(status)));
        requeued.insert(requeued.end(), w.queue.begin() + 1, w.queue.end());
      }
      // Replace a lost worker while jobs remain.
      if (jobs_left() && spawn()) hand_out(workers.back());
    }
  }
  throw_if_interrupted();  // a signal after the last report: the batch did not finish as asked
  // Jobs never handed out: no worker could be started (again).
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (!finished[i]) finish(i, crashed(jobs[i], spawn_failure));
  }
  return result;
}

}  // namespace quadwalk
