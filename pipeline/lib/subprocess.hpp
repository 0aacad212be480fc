#pragma once
// External programs (gnuplot): started from an argument vector with posix_spawnp, never through
// a shell, so no file or folder name can become a command. The child gets its own process
// group, standard input from a string and standard output and error into strings; its exit
// status is reported; a child that outlives its timeout, or is running when SIGINT or SIGTERM
// arrives, is stopped with its whole process group (SIGTERM, then SIGKILL) and reaped.

#include <signal.h>

#include <chrono>
#include <string>
#include <vector>

namespace quadwalk {

struct ProcessOptions {
  std::string input;                      // written to the child's standard input
  std::chrono::milliseconds timeout{0};   // 0: none
  std::chrono::milliseconds grace{2000};  // after SIGTERM, before SIGKILL
};

struct ProcessResult {
  bool started = false;     // false: the program could not be started (start_error says why)
  std::string start_error;  // e.g. "No such file or directory"
  int exit_status = -1;     // its exit status, when it exited
  int signal = 0;           // the signal that ended it, when one did
  bool timed_out = false;   // stopped by quadwalk after the timeout
  std::string out, err;     // what it wrote on standard output and standard error

  bool ok() const { return started && !timed_out && signal == 0 && exit_status == 0; }
  // "exited with status 1", "was killed by signal 9", "did not finish within 60 s and was
  // stopped", "could not be started: No such file or directory"; then the first line of its
  // standard error, if any.
  std::string describe(const ProcessOptions& options) const;
};

// Runs argv[0] (looked up on PATH) with argv. Throws Interrupted (pipeline/lib/interrupt.hpp)
// after stopping the child when SIGINT or SIGTERM arrives while it runs.
ProcessResult run_process(const std::vector<std::string>& argv, const ProcessOptions& options = {});

// SIGPIPE ignored while it lives: a write to a reader that has gone (a child program, a batch
// worker) fails with EPIPE instead of killing quadwalk.
class ScopedIgnoreSigpipe {
 public:
  ScopedIgnoreSigpipe();
  ~ScopedIgnoreSigpipe();
  ScopedIgnoreSigpipe(const ScopedIgnoreSigpipe&) = delete;
  ScopedIgnoreSigpipe& operator=(const ScopedIgnoreSigpipe&) = delete;

 private:
  struct sigaction previous_ {};
};

}  // namespace quadwalk
