#include "pipeline/lib/batch.hpp"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <map>

#include <nlohmann/json.hpp>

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

struct Worker {
  std::size_t job = 0;
  pid_t pid = -1;
  int fd = -1;
  std::string buffer;
};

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
    for (std::size_t i = 0; i < jobs.size(); ++i) finish(i, run_one(jobs[i], options));
    return result;
  }

  std::map<int, Worker> active;  // by pipe fd
  std::size_t next = 0;
  auto start = [&](std::size_t i) {
    int fds[2];
    if (::pipe(fds) != 0) {
      finish(i, crashed(jobs[i], std::string("cannot create a pipe: ") + std::strerror(errno)));
      return;
    }
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(fds[0]);
      ::close(fds[1]);
      finish(i, crashed(jobs[i], std::string("cannot fork: ") + std::strerror(errno)));
      return;
    }
    if (pid == 0) {
      ::close(fds[0]);
      std::string report;
      try {
        report = encode(run_one(jobs[i], options));
      } catch (const std::exception& e) {
        report = encode(crashed(jobs[i], e.what()));
      }
      write_all(fds[1], report);
      ::close(fds[1]);
      ::_exit(0);  // the child must not run the parent's atexit handlers
    }
    ::close(fds[1]);
    active[fds[0]] = Worker{i, pid, fds[0], {}};
  };

  while (next < jobs.size() || !active.empty()) {
    while (next < jobs.size() && static_cast<int>(active.size()) < options.jobs) start(next++);
    if (active.empty()) continue;
    std::vector<pollfd> pfds;
    for (const auto& [fd, w] : active) pfds.push_back({fd, POLLIN, 0});
    if (::poll(pfds.data(), pfds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("poll failed: ") + std::strerror(errno));
    }
    for (const pollfd& p : pfds) {
      if (!(p.revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Worker& w = active[p.fd];
      char buf[65536];
      const ssize_t n = ::read(p.fd, buf, sizeof buf);
      if (n > 0) {
        w.buffer.append(buf, static_cast<std::size_t>(n));
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      // EOF: the child is done.
      ::close(p.fd);
      int status = 0;
      while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
      }
      TrialRun run;
      if (WIFSIGNALED(status)) {
        run = crashed(jobs[w.job], "worker crashed (signal " + std::to_string(WTERMSIG(status)) +
                                       ") while processing this trial");
      } else {
        try {
          run = decode(w.buffer);
        } catch (const std::exception& e) {
          run = crashed(jobs[w.job], std::string("worker report unreadable: ") + e.what());
        }
      }
      const std::size_t job = w.job;
      active.erase(p.fd);
      finish(job, std::move(run));
    }
  }
  return result;
}

}  // namespace quadwalk
