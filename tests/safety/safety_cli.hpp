#pragma once
// What the safety tests share: a small study made from the bundled sample trials under any
// names, the quadwalk binary run as a user would (its own process group, a chosen working
// folder and environment, optionally a signal sent when a condition holds), and looks at what
// it left behind.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/temp_dir.hpp"

namespace quadwalk::safety {

namespace fs = std::filesystem;

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_text(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// A study of one dog, `dog`, whose trials are copies of sample_trials/dog3/trial_01.. under the
// names given; fig3_trials names `fig3` (dog/trial entries). Returns the study file.
inline fs::path make_study(const fs::path& root, const std::string& dog,
                           const std::vector<std::string>& trial_names,
                           const std::vector<std::string>& fig3 = {}) {
  const fs::path src = fs::path(QUADWALK_SOURCE_DIR) / "sample_trials/dog3";
  const char* samples[] = {"trial_01", "trial_02", "trial_03", "trial_04", "trial_05", "trial_06"};
  for (std::size_t i = 0; i < trial_names.size(); ++i) {
    const fs::path to = root / "trials" / dog / trial_names[i];
    fs::create_directories(to);
    for (const char* f : {"grf.csv", "markers.csv", "trial.yaml"}) {
      fs::copy_file(src / samples[i % 6] / f, to / f);
    }
  }
  write_text(root / (dog + ".yaml"),
             "id: " + dog +
                 "\nbreed: Collie\nsex: male\nmass_kg: 21.7\nhindlimb_m: 0.46\nback_m: 0.52\n"
                 "forelimb_m: 0.47\ntrials: trials/" +
                 dog + "/*\n");
  std::string list;
  for (const auto& f : fig3) {
    std::string q;
    for (char c : f) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    list += (list.empty() ? "\"" : ", \"") + q + "\"";
  }
  write_text(root / "study.yaml",
             "study: safety\ndogs: [" + dog + ".yaml]\nfig3_trials: [" + list + "]\n");
  return root / "study.yaml";
}

struct CliResult {
  int status = -1;  // exit status, -1 when killed by a signal
  int signal = 0;   // the signal that killed it
  std::string output;
  double seconds = 0;
  bool group_left = false;  // a process of its process group still ran after it ended
};

struct CliOptions {
  fs::path cwd;                            // default: the log's folder
  std::map<std::string, std::string> env;  // set (or, when empty, unset) in the child
  std::function<bool()> signal_when;       // looked at every 5 ms while it runs
  int signal = 0;                          // sent once signal_when() is true
  bool to_group = false;                   // to its whole process group (a Ctrl-C)
  long fsize_limit_bytes = 0;              // RLIMIT_FSIZE in the child (0: none)
};

inline bool has_temporaries(const fs::path& dir) {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->path().filename().string().find(".tmp") != std::string::npos) return true;
  }
  return false;
}

// Every file named `name` under `dir`.
inline std::vector<fs::path> find_named(const fs::path& dir, const std::string& name) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->path().filename() == name) out.push_back(it->path());
  }
  return out;
}

// A fake `gnuplot` in `dir` (put first on PATH): answers --version as gnuplot does, otherwise
// appends its pid to `pid_file` and runs `then` (shell code).
inline void write_fake_gnuplot(const fs::path& dir, const fs::path& pid_file,
                               const std::string& then) {
  fs::create_directories(dir);
  write_text(dir / "gnuplot",
             "#!/bin/sh\nif [ \"$1\" = --version ]; then echo 'gnuplot 5.4'; "
             "exit 0; fi\necho $$ >> '" +
                 pid_file.string() + "'\n" + then + "\n");
  fs::permissions(dir / "gnuplot", fs::perms::owner_all);
}

// Options whose PATH finds a fake gnuplot (write_fake_gnuplot) in `dir` first.
inline CliOptions with_fake_gnuplot(const fs::path& dir, const fs::path& pid_file,
                                    const std::string& then) {
  write_fake_gnuplot(dir, pid_file, then);
  CliOptions o;
  o.env["PATH"] = dir.string() + ":" + std::getenv("PATH");
  return o;
}

// `quadwalk run STUDY -o OUT` and then `extra`.
inline std::vector<std::string> run_args(const fs::path& study, const fs::path& out,
                                         const std::vector<std::string>& extra) {
  std::vector<std::string> a = {"run", study.string(), "-o", out.string()};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

inline std::vector<pid_t> read_pids(const fs::path& pid_file) {
  std::vector<pid_t> out;
  std::ifstream in(pid_file);
  for (long p; in >> p;) out.push_back(static_cast<pid_t>(p));
  return out;
}

inline bool alive(pid_t pid) {
  return ::kill(pid, 0) == 0;
}

// Runs build/quadwalk with `args`; its stdout and stderr together are returned (and kept in
// `log`).
inline CliResult run_quadwalk(const std::vector<std::string>& args, const fs::path& log,
                              const CliOptions& o = {}) {
  const auto t0 = std::chrono::steady_clock::now();
  // The output through a pipe, not a file: a file size limit set for quadwalk must not cut it.
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) throw std::runtime_error("pipe");
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    const fs::path cwd = o.cwd.empty() ? log.parent_path() : o.cwd;
    if (::chdir(cwd.c_str()) != 0) ::_exit(126);
    for (const auto& [k, v] : o.env) {
      if (v.empty()) {
        ::unsetenv(k.c_str());
      } else {
        ::setenv(k.c_str(), v.c_str(), 1);
      }
    }
    if (o.fsize_limit_bytes > 0) {
      ::signal(SIGXFSZ, SIG_IGN);  // the write fails with EFBIG instead
      const rlimit lim{static_cast<rlim_t>(o.fsize_limit_bytes),
                       static_cast<rlim_t>(o.fsize_limit_bytes)};
      ::setrlimit(RLIMIT_FSIZE, &lim);
    }
    ::dup2(pipe_fds[1], 1);
    ::dup2(pipe_fds[1], 2);
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    std::vector<char*> argv = {const_cast<char*>(QUADWALK_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(QUADWALK_BINARY, argv.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // both sides, so the group exists whichever runs first
  ::close(pipe_fds[1]);
  ::fcntl(pipe_fds[0], F_SETFL, O_NONBLOCK);
  CliResult r;
  auto drain = [&] {
    char buf[4096];
    for (ssize_t n; (n = ::read(pipe_fds[0], buf, sizeof buf)) > 0;) {
      r.output.append(buf, static_cast<std::size_t>(n));
    }
  };
  bool sent = false;
  int status = 0;
  for (;;) {
    drain();
    const pid_t w = ::waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (!sent && o.signal != 0 && o.signal_when && o.signal_when()) {
      ::kill(o.to_group ? -pid : pid, o.signal);
      sent = true;
    }
    ::usleep(5000);
  }
  drain();
  ::close(pipe_fds[0]);
  write_text(log, r.output);  // kept with the test's folder (QUADWALK_KEEP_TEST_DIRS=1)
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (WIFEXITED(status)) r.status = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  // Its workers are in its group; any left would answer.
  r.group_left = ::kill(-pid, 0) == 0;
  return r;
}

}  // namespace quadwalk::safety
