// OUT's lock (pipeline/lib/run_lock.hpp): the holder recorded, a live holder refused or waited
// for, a dead one (gone, a zombie, a reused pid) taken over by exactly one of several
// processes, a holder on another host never taken over, a malformed lock file reported.
// The holders are forked children, so they are other processes with pids of their own.

#include "pipeline/lib/run_lock.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "stages/common/errors.hpp"
#include "tests/support/temp_dir.hpp"

namespace quadwalk {
namespace {

using testing::TempDir;
namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string this_host() {
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  return host;
}

// Field 22 of /proc/<pid>/stat, read here independently of run_lock.cpp.
long long proc_start_ticks(pid_t pid) {
  const std::string line = read_text("/proc/" + std::to_string(pid) + "/stat");
  std::istringstream rest(line.substr(line.rfind(')') + 2));
  std::vector<std::string> fields;
  for (std::string f; rest >> f;) fields.push_back(f);
  return std::stoll(fields.at(22 - 3));
}

RunLock::Options refuse() {
  return {};
}

int wait_status(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A child that takes the lock, writes one byte on ready[1], and releases it when release[0]
// reaches end-of-file (its parent closed release[1]).
pid_t holder_child(const fs::path& dir, const int ready[2], const int release[2]) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  ::close(release[1]);  // else its own copy would keep the pipe from ever ending
  int code = 0;
  try {
    const RunLock lock = RunLock::acquire(dir, "child holder", refuse());
    if (::write(ready[1], "h", 1) != 1) code = 2;
    char c;
    while (::read(release[0], &c, 1) > 0) {
    }
  } catch (...) {
    code = 1;
  }
  ::_exit(code);
}

TEST(RunLock, RecordsTheHolderAndRemovesItsFileWhenReleased) {
  const TempDir dir = TempDir::for_current_test();
  const fs::path file = dir.path() / "quadwalk.lock";
  {
    const RunLock lock = RunLock::acquire(dir.path(), "quadwalk run s.yaml -o out", refuse());
    EXPECT_EQ(lock.file(), file);
    EXPECT_FALSE(lock.taken_over());
    const LockHolder h = parse_lock_text(read_text(file), file);
    EXPECT_EQ(h.host, this_host());
    EXPECT_EQ(h.pid, ::getpid());
    EXPECT_EQ(h.start_ticks, proc_start_ticks(::getpid()));
    EXPECT_EQ(h.command, "quadwalk run s.yaml -o out");
    EXPECT_EQ(h.started_utc.size(), std::string("2026-01-02T03:04:05Z").size());
  }
  EXPECT_FALSE(fs::exists(file));
  // Nothing else is left in the folder (the temporary it was linked from included).
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(RunLock, ALiveHolderIsRefusedWithAMessageNamingIt) {
  const TempDir dir = TempDir::for_current_test();
  int ready[2], release[2];
  ASSERT_EQ(::pipe(ready), 0);
  ASSERT_EQ(::pipe(release), 0);
  const pid_t child = holder_child(dir.path(), ready, release);
  char c;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  try {
    RunLock::acquire(dir.path(), "second", refuse());
    ADD_FAILURE() << "a second process took a held lock";
  } catch (const LockBusy& e) {
    EXPECT_EQ(e.holder().pid, child);
    EXPECT_EQ(e.holder().host, this_host());
    EXPECT_EQ(e.holder().command, "child holder");
    const std::string what = e.what();
    EXPECT_NE(what.find("pid " + std::to_string(child) + " on host " + this_host()),
              std::string::npos)
        << what;
    EXPECT_NE(what.find((dir.path() / "quadwalk.lock").string()), std::string::npos) << what;
    EXPECT_NE(what.find("--wait"), std::string::npos) << what;
  }
  ::close(release[1]);
  EXPECT_EQ(wait_status(child), 0);
  // Released by the child: free again.
  EXPECT_FALSE(fs::exists(dir.path() / "quadwalk.lock"));
  EXPECT_NO_THROW(RunLock::acquire(dir.path(), "third", refuse()));
  ::close(ready[0]);
  ::close(ready[1]);
  ::close(release[0]);
}

TEST(RunLock, AWaiterTakesTheLockWhenItsHolderReleasesIt) {
  const TempDir dir = TempDir::for_current_test();
  int ready[2], release[2];
  ASSERT_EQ(::pipe(ready), 0);
  ASSERT_EQ(::pipe(release), 0);
  const pid_t child = holder_child(dir.path(), ready, release);
  ::close(release[0]);
  char c;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  RunLock::Options wait;
  wait.wait = true;
  wait.poll = std::chrono::milliseconds(5);
  int told = 0;
  pid_t told_pid = 0;
  // The holder is told to release only once the waiter has found the lock held, so the wait
  // is certain to happen.
  wait.on_wait = [&](const LockHolder& h) {
    ++told;
    told_pid = h.pid;
    ::close(release[1]);
  };
  const RunLock lock = RunLock::acquire(dir.path(), "waiter", wait);
  EXPECT_EQ(told, 1);
  EXPECT_EQ(told_pid, child);
  EXPECT_FALSE(lock.taken_over());  // released, not taken over
  EXPECT_EQ(parse_lock_text(read_text(lock.file()), lock.file()).pid, ::getpid());
  EXPECT_EQ(wait_status(child), 0);
  ::close(ready[0]);
  ::close(ready[1]);
}

// A child that takes the lock and exits without releasing it (as a killed run would).
pid_t dying_holder(const fs::path& dir) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    try {
      const RunLock lock = RunLock::acquire(dir, "dies holding it", refuse());
      ::_exit(0);  // no destructor: the lock file stays
    } catch (...) {
      ::_exit(1);
    }
  }
  return pid;
}

TEST(RunLock, TheLockOfADeadProcessOnThisHostIsTakenOver) {
  const TempDir dir = TempDir::for_current_test();
  const pid_t child = dying_holder(dir.path());
  ASSERT_EQ(wait_status(child), 0);  // reaped: gone
  ASSERT_TRUE(fs::exists(dir.path() / "quadwalk.lock"));
  const RunLock lock = RunLock::acquire(dir.path(), "after a crash", refuse());
  ASSERT_TRUE(lock.taken_over());
  EXPECT_EQ(lock.taken_over()->pid, child);
  EXPECT_EQ(lock.taken_over()->command, "dies holding it");
  EXPECT_EQ(parse_lock_text(read_text(lock.file()), lock.file()).pid, ::getpid());
  EXPECT_FALSE(fs::exists(dir.path() / "quadwalk.lock.takeover"));
}

TEST(RunLock, AZombieHolderCountsAsDead) {
  const TempDir dir = TempDir::for_current_test();
  const pid_t child = dying_holder(dir.path());
  // Not reaped yet: kill(pid, 0) still succeeds, but it writes nothing more.
  for (int i = 0; i < 2000; ++i) {
    const std::string stat = read_text("/proc/" + std::to_string(child) + "/stat");
    if (stat.find(") Z") != std::string::npos) break;
    ::usleep(1000);
  }
  const RunLock lock = RunLock::acquire(dir.path(), "after a zombie", refuse());
  ASSERT_TRUE(lock.taken_over());
  EXPECT_EQ(lock.taken_over()->pid, child);
  EXPECT_EQ(wait_status(child), 0);
}

TEST(RunLock, APidReusedByAnotherProcessIsNotTheHolder) {
  const TempDir dir = TempDir::for_current_test();
  // This (live) process's pid, with a start time that is not its own: the holder of that
  // record has gone and the pid was given to this process since.
  LockHolder old;
  old.host = this_host();
  old.pid = ::getpid();
  old.start_ticks = proc_start_ticks(::getpid()) - 1;
  old.command = "long gone";
  EXPECT_TRUE(holder_is_dead(old));
  std::ofstream(dir.path() / "quadwalk.lock") << lock_text(old);
  const RunLock lock = RunLock::acquire(dir.path(), "new", refuse());
  ASSERT_TRUE(lock.taken_over());
  EXPECT_EQ(lock.taken_over()->command, "long gone");
  // With its own start time the same pid is alive.
  old.start_ticks = proc_start_ticks(::getpid());
  EXPECT_FALSE(holder_is_dead(old));
}

TEST(RunLock, AHolderOnAnotherHostIsNeverTakenOver) {
  const TempDir dir = TempDir::for_current_test();
  LockHolder other;
  other.host = this_host() + "-elsewhere";
  other.pid = 999999;  // no such pid here: it must not matter
  other.start_ticks = 5;
  other.started_utc = "2026-01-02T03:04:05Z";
  other.command = "quadwalk run study.yaml -o out";
  EXPECT_FALSE(holder_is_dead(other));
  const fs::path file = dir.path() / "quadwalk.lock";
  std::ofstream(file) << lock_text(other);
  try {
    RunLock::acquire(dir.path(), "here", refuse());
    ADD_FAILURE() << "took over another host's lock";
  } catch (const LockBusy& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("pid 999999 on host " + other.host + ", since 2026-01-02T03:04:05Z"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("cannot tell whether the process still runs: if it is gone, remove " +
                        file.string()),
              std::string::npos)
        << what;
  }
  EXPECT_EQ(parse_lock_text(read_text(file), file).host, other.host);  // left as it was
}

TEST(RunLock, OfSeveralProcessesFindingADeadHolderExactlyOneTakesTheLock) {
  const TempDir dir = TempDir::for_current_test();
  ASSERT_EQ(wait_status(dying_holder(dir.path())), 0);
  constexpr int kContenders = 6;
  int report[2], release[2], go[2];
  ASSERT_EQ(::pipe(report), 0);
  ASSERT_EQ(::pipe(release), 0);
  ASSERT_EQ(::pipe(go), 0);
  std::vector<pid_t> children;
  for (int i = 0; i < kContenders; ++i) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::close(go[1]);
      ::close(release[1]);
      char c;
      (void)::read(go[0], &c, 1);  // all start together when the parent closes `go`
      try {
        const RunLock lock = RunLock::acquire(dir.path(), "contender", refuse());
        (void)::write(report[1], "A", 1);
        while (::read(release[0], &c, 1) > 0) {
        }
        ::_exit(0);  // the winner's lock file is checked by the parent
      } catch (const LockBusy&) {
        (void)::write(report[1], "B", 1);
      } catch (...) {
        (void)::write(report[1], "E", 1);
      }
      ::_exit(0);
    }
    children.push_back(pid);
  }
  ::close(go[0]);
  ::close(go[1]);
  std::string answers;
  for (int i = 0; i < kContenders; ++i) {
    char c;
    ASSERT_EQ(::read(report[0], &c, 1), 1);
    answers += c;
  }
  EXPECT_EQ(std::count(answers.begin(), answers.end(), 'A'), 1) << answers;
  EXPECT_EQ(std::count(answers.begin(), answers.end(), 'B'), kContenders - 1) << answers;
  const LockHolder h = parse_lock_text(read_text(dir.path() / "quadwalk.lock"), "lock");
  EXPECT_NE(std::find(children.begin(), children.end(), h.pid), children.end());
  ::close(release[1]);
  for (const pid_t pid : children) EXPECT_EQ(wait_status(pid), 0);
  ::close(report[0]);
  ::close(report[1]);
  ::close(release[0]);
}

TEST(RunLock, AForkedChildOfTheHolderDoesNotReleaseIt) {
  const TempDir dir = TempDir::for_current_test();
  std::optional<RunLock> lock;
  lock.emplace(RunLock::acquire(dir.path(), "parent", refuse()));
  const pid_t pid = ::fork();
  if (pid == 0) {
    lock.reset();  // the child's copy destroyed: must leave the parent's file alone
    ::_exit(0);
  }
  ASSERT_EQ(wait_status(pid), 0);
  EXPECT_TRUE(fs::exists(dir.path() / "quadwalk.lock"));
  lock.reset();
  EXPECT_FALSE(fs::exists(dir.path() / "quadwalk.lock"));
}

TEST(RunLock, AFileThatIsNoLockIsReportedWithItsLine) {
  const TempDir dir = TempDir::for_current_test();
  const fs::path file = dir.path() / "quadwalk.lock";
  std::ofstream(file) << "quadwalk lock\nhost: h\npid: twelve\n";
  try {
    RunLock::acquire(dir.path(), "x", refuse());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("key 'pid': expected a whole number, got 'twelve'"),
              std::string::npos)
        << e.what();
  }
  std::ofstream(file) << "something else\n";
  try {
    RunLock::acquire(dir.path(), "x", refuse());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1);
  }
}

}  // namespace
}  // namespace quadwalk
