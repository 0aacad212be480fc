#include "pipeline/lib/batch.hpp"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <map>
#include <thread>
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

void write_all(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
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

// One long-lived worker process: it takes job indices on one pipe and answers each with a
// length-prefixed report on another, until it reads kNoMoreJobs. A worker per trial (the first
// design) paid fork, HDF5 start-up, dynamic symbol binding and a fresh heap (page faults) on
// every trial: -j 2 ran the bundled study 2.4x slower than -j 1. A crash still costs only the
// trial the worker was on: the parent reports it and starts a new worker.
constexpr std::uint64_t kNoMoreJobs = ~std::uint64_t{0};

struct Worker {
  pid_t pid = -1;
  int job_fd = -1;     // parent -> worker: job indices
  int report_fd = -1;  // worker -> parent: reports
  bool busy = false;
  std::size_t job = 0;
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

  // A worker that died makes writes to its job pipe fail with EPIPE instead of killing us.
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);

  std::map<int, Worker> workers;  // by report fd
  std::vector<pid_t> exiting;     // stopped workers whose exit the kernel is still finishing
  std::size_t next = 0;
  auto spawn = [&]() -> bool {
    int jobs_pipe[2], report_pipe[2];
    if (::pipe(jobs_pipe) != 0) return false;
    if (::pipe(report_pipe) != 0) {
      ::close(jobs_pipe[0]);
      ::close(jobs_pipe[1]);
      return false;
    }
    const pid_t pid = ::fork();
    if (pid < 0) {
      for (int fd : {jobs_pipe[0], jobs_pipe[1], report_pipe[0], report_pipe[1]}) ::close(fd);
      return false;
    }
    if (pid == 0) {
      populate_heap();
      ::close(jobs_pipe[1]);
      ::close(report_pipe[0]);
      for (const auto& [fd, w] : workers) {  // the other workers' pipes are not ours
        ::close(w.job_fd);
        ::close(w.report_fd);
      }
      std::uint64_t i = 0;
      while (read_exact(jobs_pipe[0], &i, sizeof i) && i != kNoMoreJobs && i < jobs.size()) {
        std::string report;
        try {
          report = encode(run_one(jobs[i], options));
        } catch (const std::exception& e) {
          report = encode(crashed(jobs[i], e.what()));
        }
        const std::uint64_t n = report.size();
        if (!write_exact(report_pipe[1], &n, sizeof n)) break;
        write_all(report_pipe[1], report);
      }
      // Close the report pipe first: the parent sees the end of this worker now rather than
      // after the kernel has torn down its address space (~8 ms in this VM), which would
      // otherwise sit on the batch's critical path.
      ::close(report_pipe[1]);
      ::_exit(0);  // the child must not run the parent's atexit handlers
    }
    ::close(jobs_pipe[0]);
    ::close(report_pipe[1]);
    workers[report_pipe[0]] = Worker{pid, jobs_pipe[1], report_pipe[0], false, 0, {}};
    return true;
  };
  // Gives the worker the next job, or tells it to stop when none is left.
  auto feed = [&](Worker& w) {
    while (next < jobs.size()) {
      const std::uint64_t i = next++;
      if (write_exact(w.job_fd, &i, sizeof i)) {
        w.busy = true;
        w.job = i;
        return;
      }
      // The worker is gone; its exit is seen on the report pipe. Put the job back.
      --next;
      break;
    }
    const std::uint64_t stop = kNoMoreJobs;
    (void)write_exact(w.job_fd, &stop, sizeof stop);
    w.busy = false;
  };

  const std::size_t n_workers =
      std::min(jobs.size(), static_cast<std::size_t>(std::max(1, options.jobs)));
  for (std::size_t k = 0; k < n_workers; ++k) {
    if (!spawn()) {
      if (workers.empty()) {
        // Not even one worker: say why for every trial.
        for (std::size_t i = 0; i < jobs.size(); ++i) {
          finish(i, crashed(jobs[i],
                            std::string("cannot start a worker process: ") + std::strerror(errno)));
        }
        ::sigaction(SIGPIPE, &previous, nullptr);
        return result;
      }
      break;
    }
  }
  for (auto& [fd, w] : workers) feed(w);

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
        // Every complete report in the buffer: finish its trial, hand out the next job.
        while (w.busy && w.buffer.size() >= sizeof(std::uint64_t)) {
          std::uint64_t len = 0;
          std::memcpy(&len, w.buffer.data(), sizeof len);
          if (w.buffer.size() < sizeof len + len) break;
          TrialRun run;
          try {
            run = decode(w.buffer.substr(sizeof len, len));
          } catch (const std::exception& e) {
            run = crashed(jobs[w.job], std::string("worker report unreadable: ") + e.what());
          }
          w.buffer.erase(0, sizeof len + len);
          w.busy = false;
          finish(w.job, std::move(run));
          feed(w);
        }
        continue;
      }
      // EOF: the worker has stopped (told to) or died.
      ::close(p.fd);
      ::close(w.job_fd);
      int status = 0;
      if (!w.busy && next >= jobs.size()) {
        // Stopped when told to, nothing left to hand out: do not wait for its exit to
        // finish; it is reaped once the batch is done.
        if (::waitpid(w.pid, &status, WNOHANG) == 0) exiting.push_back(w.pid);
        workers.erase(p.fd);
        continue;
      }
      while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
      }
      const bool was_busy = w.busy;
      const std::size_t job = w.job;
      workers.erase(p.fd);
      if (was_busy) {
        TrialRun run;
        if (WIFSIGNALED(status)) {
          run = crashed(jobs[job], "worker crashed (signal " + std::to_string(WTERMSIG(status)) +
                                       ") while processing this trial");
        } else {
          run = crashed(jobs[job], "worker exited (status " + std::to_string(WEXITSTATUS(status)) +
                                       ") while processing this trial");
        }
        finish(job, std::move(run));
      }
      // Replace a lost worker while trials remain.
      if (next < jobs.size() && workers.size() < n_workers && spawn()) {
        for (auto& [fd, nw] : workers) {
          if (!nw.busy && next < jobs.size()) feed(nw);
        }
      }
      if (workers.empty() && next < jobs.size()) {
        for (; next < jobs.size(); ++next) {
          finish(next, crashed(jobs[next], std::string("cannot start a worker process: ") +
                                               std::strerror(errno)));
        }
      }
    }
  }
  ::sigaction(SIGPIPE, &previous, nullptr);
  if (!exiting.empty()) {
    // Reap them off the critical path: a thread that only waits for these pids (no HDF5),
    // started after this batch's last fork; if the process ends first, init reaps them.
    std::thread([pids = std::move(exiting)] {
      for (const pid_t pid : pids) {
        while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
        }
      }
    }).detach();
  }
  return result;
}

}  // namespace quadwalk
