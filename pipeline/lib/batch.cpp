#include "pipeline/lib/batch.hpp"

#include <poll.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <map>
#include <vector>

#include <nlohmann/json.hpp>

#include "pipeline/lib/heap.hpp"
#include "stages/common/errors.hpp"

namespace fs = std::filesystem;

namespace quadwalk {
namespace {

// The child's report to the parent, one JSON document on its pipe.
std::string encode(const TrialRun& r) {
  nlohmann::json j;
  j["summary"] = summary_json(r.summary);
  j["h5_file"] = r.h5_file.string();
  j["up_to_date"] = r.up_to_date;
  j["recomputed"] = r.recomputed;
  j["reused"] = r.reused;
  j["log"] = r.log;
  return j.dump();
}

TrialRun decode(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text);
  TrialRun r;
  r.summary = summary_from_json(j.at("summary"));
  r.h5_file = j.at("h5_file").get<std::string>();
  r.up_to_date = j.at("up_to_date").get<bool>();
  r.recomputed = j.at("recomputed").get<std::vector<std::string>>();
  r.reused = j.at("reused").get<std::vector<std::string>>();
  r.log = j.at("log").get<std::vector<std::string>>();
  return r;
}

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

// Long-lived worker processes, forked once per batch. They claim jobs themselves from a counter
// in memory shared with the batch (no round trip to the parent between trials: with jobs handed
// out on a pipe, each worker of the bundled study waited 2-9 ms in all for its next job) and
// answer each with a report on their own pipe. A worker per trial (the first design) paid fork,
// HDF5 start-up and a fresh heap on every trial: -j 2 ran the bundled study 2.4x slower than -j 1.
// A crash still costs only the trial the worker was on: the parent reports it and starts a new
// worker while jobs remain.
constexpr std::uint64_t kIdle = ~std::uint64_t{0};

// The counters shared by the batch and its workers, in an anonymous shared mapping made before
// the first fork: next() is the next job to claim, current(k) the job worker slot k is on (kIdle
// between jobs). Lock-free atomics work across processes.
static_assert(std::atomic<std::uint64_t>::is_always_lock_free,
              "the job board needs lock-free 64-bit atomics to be shared between processes");

class JobBoard {
 public:
  explicit JobBoard(std::size_t slots) : bytes_((slots + 1) * sizeof(std::atomic<std::uint64_t>)) {
    void* p = ::mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) return;
    cells_ = static_cast<std::atomic<std::uint64_t>*>(p);
    new (&cells_[0]) std::atomic<std::uint64_t>(0);
    for (std::size_t k = 1; k <= slots; ++k) new (&cells_[k]) std::atomic<std::uint64_t>(kIdle);
  }
  ~JobBoard() {
    if (cells_ != nullptr) ::munmap(cells_, bytes_);
  }
  JobBoard(const JobBoard&) = delete;
  JobBoard& operator=(const JobBoard&) = delete;
  bool ok() const { return cells_ != nullptr; }
  std::atomic<std::uint64_t>& next() { return cells_[0]; }
  std::atomic<std::uint64_t>& current(std::size_t slot) { return cells_[1 + slot]; }

 private:
  std::size_t bytes_;
  std::atomic<std::uint64_t>* cells_ = nullptr;
};

// Workers of earlier batches in this process that had not finished exiting when their batch
// returned.
std::vector<pid_t>& unreaped_workers() {
  static std::vector<pid_t> pids;
  return pids;
}

void reap_earlier_workers() {
  for (const pid_t pid : unreaped_workers()) {
    while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
  unreaped_workers().clear();
}

struct Worker {
  pid_t pid = -1;
  std::size_t slot = 0;
  int report_fd = -1;  // worker -> parent: reports
  std::string buffer;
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

}  // namespace

std::vector<BatchJob> study_jobs(const StudyConfig& study) {
  std::vector<BatchJob> jobs;
  for (const DogConfig& dog : study.dogs) {
    for (const fs::path& dir : trial_folders(dog)) jobs.push_back({&dog, dir});
  }
  return jobs;
}

std::vector<BatchJob> shard_of(const std::vector<BatchJob>& jobs, int k, int n) {
  std::vector<BatchJob> out;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(n)) == k - 1) out.push_back(jobs[i]);
  }
  return out;
}

BatchResult run_batch(const std::vector<BatchJob>& jobs, const BatchOptions& options,
                      const BatchProgress& progress) {
  reap_earlier_workers();
  BatchResult result;
  result.runs.resize(jobs.size());
  std::size_t done = 0;
  auto finish = [&](std::size_t i, TrialRun run) {
    if (!run.summary.ok()) ++result.failed;
    result.runs[i] = std::move(run);
    ++done;
    if (progress) progress(i, done, result.runs[i]);
  };

  if (options.jobs <= 1) {
    // In-process: no fork needed for one worker.
    populate_heap();
    for (std::size_t i = 0; i < jobs.size(); ++i) finish(i, run_one(jobs[i], options));
    return result;
  }

  const std::size_t n_workers =
      std::min(jobs.size(), static_cast<std::size_t>(std::max(1, options.jobs)));
  JobBoard board(n_workers);
  if (!board.ok()) {
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      finish(i, crashed(jobs[i], std::string("cannot share the job counter with worker "
                                             "processes: ") +
                                     std::strerror(errno)));
    }
    return result;
  }

  // A report for a batch that is gone makes the write fail with EPIPE instead of killing the
  // worker (the disposition is inherited by the workers).
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);

  const pid_t batch_pid = ::getpid();
  std::vector<bool> finished(jobs.size(), false);
  auto finish_once = [&](std::size_t i, TrialRun run) {
    if (i >= jobs.size() || finished[i]) return;
    finished[i] = true;
    finish(i, std::move(run));
  };
  std::map<int, Worker> workers;  // by report fd
  int spawn_errno = 0;            // why the last worker could not be started
  auto spawn = [&](std::size_t slot) -> bool {
    int report_pipe[2];
    if (::pipe(report_pipe) != 0) {
      spawn_errno = errno;
      return false;
    }
    const pid_t pid = ::fork();
    if (pid < 0) {
      spawn_errno = errno;
      ::close(report_pipe[0]);
      ::close(report_pipe[1]);
      return false;
    }
    if (pid == 0) {
      populate_heap();
      ::close(report_pipe[0]);
      for (const auto& [fd, w] : workers) ::close(w.report_fd);  // the other workers' pipes
      std::atomic<std::uint64_t>& current = board.current(slot);
      // Stop when every job is claimed, or when the batch is gone (re-parented: nobody would
      // read the reports).
      while (::getppid() == batch_pid) {
        const std::uint64_t i = board.next().fetch_add(1);
        if (i >= jobs.size()) break;
        current.store(i);
        std::string report;
        try {
          report = encode(run_one(jobs[i], options));
        } catch (const std::exception& e) {
          report = encode(crashed(jobs[i], e.what()));
        }
        const std::uint64_t head[2] = {i, report.size()};
        if (!write_exact(report_pipe[1], head, sizeof head) ||
            !write_exact(report_pipe[1], report.data(), report.size())) {
          break;
        }
        current.store(kIdle);
      }
      // Close the report pipe first: the parent sees the end of this worker now rather than
      // after the kernel has torn down its address space (~8 ms in this VM), which would
      // otherwise sit on the batch's critical path.
      ::close(report_pipe[1]);
      ::_exit(0);  // the child must not run the parent's atexit handlers
    }
    ::close(report_pipe[1]);
    workers[report_pipe[0]] = Worker{pid, slot, report_pipe[0], {}};
    return true;
  };

  for (std::size_t k = 0; k < n_workers; ++k) {
    if (!spawn(k)) break;
  }
  if (workers.empty()) {
    // Not even one worker: say why for every trial.
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      finish_once(i, crashed(jobs[i], std::string("cannot start a worker process: ") +
                                          std::strerror(spawn_errno)));
    }
    ::sigaction(SIGPIPE, &previous, nullptr);
    return result;
  }

  while (!workers.empty()) {
    std::vector<pollfd> pfds;
    for (const auto& [fd, w] : workers) pfds.push_back({fd, POLLIN, 0});
    if (::poll(pfds.data(), pfds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("poll failed: ") + std::strerror(errno));
    }
    for (const pollfd& p : pfds) {
      if (!(p.revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Worker& w = workers[p.fd];
      char buf[65536];
      const ssize_t n = ::read(p.fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n > 0) {
        w.buffer.append(buf, static_cast<std::size_t>(n));
        // Every complete report in the buffer: (job index, length, the report).
        std::uint64_t head[2];
        while (w.buffer.size() >= sizeof head) {
          std::memcpy(head, w.buffer.data(), sizeof head);
          if (w.buffer.size() - sizeof head < head[1]) break;
          const std::size_t job = head[0];
          if (job < jobs.size()) {
            TrialRun run;
            try {
              run = decode(w.buffer.substr(sizeof head, head[1]));
            } catch (const std::exception& e) {
              run = crashed(jobs[job], std::string("worker report unreadable: ") + e.what());
            }
            finish_once(job, std::move(run));
          }
          w.buffer.erase(0, sizeof head + head[1]);
        }
        continue;
      }
      // EOF: the worker has stopped (every job claimed, or the batch gone) or died. Everything
      // it reported has been read by now.
      ::close(p.fd);
      const std::uint64_t job = board.current(w.slot).load();
      const bool all_claimed = board.next().load() >= jobs.size();
      int status = 0;
      if (job == kIdle && all_claimed) {
        // Stopped as it should: do not wait for its exit to finish (see the end of this
        // function).
        if (::waitpid(w.pid, &status, WNOHANG) == 0) unreaped_workers().push_back(w.pid);
        workers.erase(p.fd);
        continue;
      }
      while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
      }
      const std::size_t slot = w.slot;
      workers.erase(p.fd);
      if (job < jobs.size()) {  // kIdle is not; finish_once skips a trial that has a result
        finish_once(job,
                    crashed(jobs[job],
                            WIFSIGNALED(status)
                                ? "worker crashed (signal " + std::to_string(WTERMSIG(status)) +
                                      ") while processing this trial"
                                : "worker exited (status " + std::to_string(WEXITSTATUS(status)) +
                                      ") while processing this trial"));
      }
      board.current(slot).store(kIdle);
      // Replace a lost worker while jobs remain unclaimed.
      if (board.next().load() < jobs.size()) spawn(slot);
    }
  }
  ::sigaction(SIGPIPE, &previous, nullptr);
  // A job claimed by a worker that died before it could say which (between its claim and
  // marking its slot) has no result: report it rather than drop it. Jobs never claimed (no
  // worker could be started again) likewise.
  const std::uint64_t claimed = std::min<std::uint64_t>(board.next().load(), jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (finished[i]) continue;
    finish_once(i, crashed(jobs[i], i < claimed ? "worker stopped while processing this trial"
                                                : std::string("cannot start a worker process: ") +
                                                      std::strerror(spawn_errno)));
  }
  // Workers still finishing their exit (unreaped_workers) are reaped at the start of the next
  // batch in this process (or by init when the process ends), not waited for here: their
  // address spaces' tear-down (~8 ms in this VM) would sit on the critical path. No thread is
  // started for it: a thread alive at the next batch's fork could hold a lock (the allocator's,
  // under AddressSanitizer) that the forked worker then waits for forever.
  return result;
}

}  // namespace quadwalk
