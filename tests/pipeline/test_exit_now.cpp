// pipeline/lib/exit_now: the process ends with the given status and nothing written to a
// stream is lost, although no destructor runs.

#include "pipeline/lib/exit_now.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <string>

namespace quadwalk {
namespace {

// Runs `body` in a child whose stdout and stderr go to one pipe; returns what the child wrote
// and sets `status` to its exit status.
template <class F>
std::string run_child(F body, int& status) {
  int fds[2];
  if (::pipe(fds) != 0) return "pipe failed";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    ::dup2(fds[1], 1);
    ::dup2(fds[1], 2);
    body();
    ::_exit(99);  // not reached when body calls exit_now
  }
  ::close(fds[1]);
  std::string out;
  char buf[256];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;)
    out.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return out;
}

TEST(ExitNow, FlushesEveryStreamAndExitsWithTheCode) {
  int status = 0;
  const std::string out = run_child(
      [] {
        // Buffered, not yet flushed when exit_now is called (stdout is a pipe: fully buffered).
        std::cout << "cout-line\n";
        std::printf("printf-line\n");
        std::clog << "clog-line\n";
        exit_now(7);
      },
      status);
  EXPECT_EQ(status, 7);
  EXPECT_NE(out.find("cout-line"), std::string::npos) << out;
  EXPECT_NE(out.find("printf-line"), std::string::npos) << out;
  EXPECT_NE(out.find("clog-line"), std::string::npos) << out;
}

TEST(ExitNow, SkipsStaticDestructorsOutsideSanitizerBuilds) {
  struct LoudAtExit {
    ~LoudAtExit() { std::fputs("destructor-ran\n", stdout); }
  };
  int status = 0;
  const std::string out = run_child(
      [] {
        static LoudAtExit loud;  // destroyed by std::exit, not by std::_Exit
        (void)loud;
        exit_now(0);
      },
      status);
  EXPECT_EQ(status, 0);
  if (exit_now_runs_teardown()) {
    EXPECT_NE(out.find("destructor-ran"), std::string::npos) << "sanitizer builds exit normally";
  } else {
    EXPECT_EQ(out.find("destructor-ran"), std::string::npos) << out;
  }
}

}  // namespace
}  // namespace quadwalk
