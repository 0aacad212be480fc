#include "pipeline/lib/subprocess.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "pipeline/lib/interrupt.hpp"

extern char** environ;
// glibc's own (2.36, <sys/pidfd.h>) lacks C linkage when included from C++ (fixed in 2.37).
extern "C" int pidfd_open(pid_t pid, unsigned int flags) noexcept;

namespace quadwalk {
namespace {

using Clock = std::chrono::steady_clock;

// How often a running child is looked at (exit, timeout, interrupt) when it writes nothing.
constexpr int kPollSliceMs = 50;

class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() { reset(); }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  Fd(Fd&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  Fd& operator=(Fd&& other) noexcept {
    if (this != &other) {
      reset();
      fd_ = other.fd_;
      other.fd_ = -1;
    }
    return *this;
  }
  int get() const { return fd_; }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_ = -1;
};

struct Pipe {
  Fd read, write;
};

Pipe make_pipe() {
  int p[2];
  if (::pipe2(p, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
  }
  Pipe out;
  out.read = Fd(p[0]);
  out.write = Fd(p[1]);
  return out;
}

void set_nonblocking(int fd) {
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
}

// Reads what is there; false at end-of-file (or an error other than "try again").
bool drain(int fd, std::string& into) {
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n > 0) {
      into.append(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    return n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK);
  }
}

// Waits for the child at most `limit`; true when it has been reaped (status filled in).
bool wait_for(pid_t pid, int& status, std::chrono::milliseconds limit) {
  const auto end = Clock::now() + limit;
  for (;;) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return true;
    if (r < 0 && errno != EINTR) return true;  // not ours any more: nothing to wait for
    if (Clock::now() >= end) return false;
    ::usleep(10000);
  }
}

// SIGTERM to the child's process group, SIGKILL after the grace period, then reaped; a last
// SIGKILL to the group takes anything the child left behind in it.
void stop(pid_t pid, int& status, std::chrono::milliseconds grace) {
  ::kill(-pid, SIGTERM);
  if (!wait_for(pid, status, grace)) {
    ::kill(-pid, SIGKILL);
    wait_for(pid, status, std::chrono::hours(1));
  }
  ::kill(-pid, SIGKILL);
}

}  // namespace

std::string ProcessResult::describe(const ProcessOptions& options) const {
  std::string what;
  if (!started) {
    what = "could not be started: " + start_error;
  } else if (timed_out) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g",
                  std::chrono::duration<double>(options.timeout).count());
    what = std::string("did not finish within ") + seconds + " s and was stopped";
  } else if (signal != 0) {
    what = "was killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  } else {
    what = "exited with status " + std::to_string(exit_status);
  }
  const std::string first = err.substr(0, err.find('\n'));
  const std::size_t b = first.find_first_not_of(" \t\r");
  if (b != std::string::npos) what += ": " + first.substr(b);
  return what;
}

ProcessResult run_process(const std::vector<std::string>& argv, const ProcessOptions& options) {
  ProcessResult result;
  if (argv.empty()) throw std::logic_error("run_process: empty argument vector");
  Pipe in = make_pipe(), out = make_pipe(), err = make_pipe();

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in.read.get(), STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out.write.get(), STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err.write.get(), STDERR_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // Its own process group: stopped as a whole (a script and what it started), and not in the
  // terminal's foreground group, so a Ctrl-C reaches quadwalk, which stops it, and only then.
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t defaults, none;
  sigemptyset(&defaults);
  for (const int s : {SIGINT, SIGTERM, SIGPIPE, SIGCHLD}) sigaddset(&defaults, s);
  sigemptyset(&none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr,
                           POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);

  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = ::posix_spawnp(&pid, args[0], &actions, &attr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    result.start_error = std::strerror(rc);
    return result;
  }
  result.started = true;
  // Readable once the child has exited: poll wakes then, not at the end of its slice. The pipes
  // alone cannot tell (they close a moment before the child can be reaped, and poll on no open
  // pipe waited out the slice: 50 ms after each gnuplot, a third of the figures' time). Without
  // pidfds (Linux < 5.3) the slice still bounds the wait.
  const Fd exited(::pidfd_open(pid, 0));
  in.read.reset();
  out.write.reset();
  err.write.reset();
  set_nonblocking(in.write.get());
  set_nonblocking(out.read.get());
  set_nonblocking(err.read.get());

  const ScopedIgnoreSigpipe no_sigpipe;
  const auto deadline = Clock::now() + options.timeout;
  std::size_t written = 0;
  if (options.input.empty()) in.write.reset();
  bool out_open = true, err_open = true;
  int status = 0;
  for (;;) {
    std::vector<pollfd> fds;
    if (in.write.get() >= 0) fds.push_back({in.write.get(), POLLOUT, 0});
    if (out_open) fds.push_back({out.read.get(), POLLIN, 0});
    if (err_open) fds.push_back({err.read.get(), POLLIN, 0});
    if (exited.get() >= 0) fds.push_back({exited.get(), POLLIN, 0});
    ::poll(fds.data(), fds.size(), kPollSliceMs);  // EINTR: looked at below like a timeout
    if (in.write.get() >= 0) {
      bool give_up = false;
      while (written < options.input.size()) {
        const ssize_t n =
            ::write(in.write.get(), options.input.data() + written, options.input.size() - written);
        if (n > 0) {
          written += static_cast<std::size_t>(n);
        } else if (n < 0 && errno == EINTR) {
          continue;
        } else {
          // Full: more at the next turn. Any other error (EPIPE: it closed its input) ends it.
          give_up = !(n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK));
          break;
        }
      }
      if (give_up || written == options.input.size()) in.write.reset();  // its end-of-file
    }
    if (out_open) out_open = drain(out.read.get(), result.out);
    if (err_open) err_open = drain(err.read.get(), result.err);
    // Exited: everything it wrote is in the pipes (a program it left behind holding them open
    // is not waited for).
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid || (r < 0 && errno != EINTR)) {
      if (out_open) drain(out.read.get(), result.out);
      if (err_open) drain(err.read.get(), result.err);
      break;
    }
    if (const int sig = interrupt_signal()) {
      stop(pid, status, options.grace);
      throw Interrupted{sig};
    }
    if (options.timeout.count() > 0 && Clock::now() >= deadline) {
      result.timed_out = true;
      stop(pid, status, options.grace);
      break;
    }
  }
  if (WIFEXITED(status)) result.exit_status = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  return result;
}

ScopedIgnoreSigpipe::ScopedIgnoreSigpipe() {
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous_);
}

ScopedIgnoreSigpipe::~ScopedIgnoreSigpipe() {
  ::sigaction(SIGPIPE, &previous_, nullptr);
}

}  // namespace quadwalk
