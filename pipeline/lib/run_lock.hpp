#pragma once
// The lock of an output folder: OUT/quadwalk.lock, held by the `quadwalk run` (without
// --shard) or `quadwalk summarize` that writes OUT's summaries, so that two of them started on
// the same OUT do not interleave (docs/batch.md). Shards take no lock: they run at the same
// time by design and never write the same file.
//
// The file names its holder (host, pid, the process's start time, the command), so that a
// second process can say who holds it, and can tell a lock left by a dead process on this host
// (killed, or its node's power cut) from a live one. It is made by link(2) from a complete
// temporary file, which is atomic also on NFS: a reader never sees half a lock file.
//
// A lock held from another host is never taken over: this host cannot know whether that
// process still runs. The message says so and names the file to remove if it is gone.

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

namespace quadwalk {

// Who holds (or held) a lock: the lock file's fields.
struct LockHolder {
  std::string host;
  pid_t pid = 0;
  // The process's start time in clock ticks after boot (/proc/<pid>/stat field 22), to tell
  // the holder from a later process that was given the same pid; -1 when unknown.
  long long start_ticks = -1;
  std::string started_utc;  // ISO 8601, for the user
  std::string command;      // what it runs, for the user
};

// "pid 1234 on host node7, since 2026-01-02T03:04:05Z: quadwalk run study.yaml -o out".
std::string describe(const LockHolder& holder);

// The lock file's text for `holder`, and its parse (InputError naming the file and line for a
// file that is not a quadwalk lock).
std::string lock_text(const LockHolder& holder);
LockHolder parse_lock_text(const std::string& text, const std::filesystem::path& file);

// This process as a lock holder.
LockHolder this_process(const std::string& command);

// True when the holder is a process of this host that is gone (or a zombie, or a pid now
// used by another process). False for a live holder and for any holder on another host.
bool holder_is_dead(const LockHolder& holder);

// Thrown when the lock is held by another live process (or one on another host) and the
// caller asked not to wait.
class LockBusy : public std::runtime_error {
 public:
  LockBusy(std::filesystem::path file, LockHolder holder);
  const std::filesystem::path& file() const { return file_; }
  const LockHolder& holder() const { return holder_; }

 private:
  std::filesystem::path file_;
  LockHolder holder_;
};

inline constexpr const char* kRunLockFile = "quadwalk.lock";

class RunLock {
 public:
  struct Options {
    bool wait = false;  // false: throw LockBusy when held; true: wait until it is free
    std::chrono::milliseconds poll{200};  // how often a waiter looks again
    // Called once when the caller has to wait, with the holder (for a message).
    std::function<void(const LockHolder&)> on_wait = {};
  };

  // Takes dir/quadwalk.lock for this process; `command` is recorded for other processes'
  // messages. A lock whose holder is dead (holder_is_dead) is taken over; taken_over() then
  // names it. Throws LockBusy (without wait), std::runtime_error when the file cannot be made,
  // InputError for a lock file that is not quadwalk's.
  static RunLock acquire(const std::filesystem::path& dir, const std::string& command,
                         const Options& options);

  RunLock(RunLock&& other) noexcept;
  RunLock& operator=(RunLock&&) = delete;
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  // Removes the lock file if it is still this process's (a forked child never removes it).
  ~RunLock();

  const std::filesystem::path& file() const { return file_; }
  const std::optional<LockHolder>& taken_over() const { return taken_over_; }

 private:
  RunLock(std::filesystem::path file, std::string text, std::optional<LockHolder> taken_over);
  std::filesystem::path file_;
  std::string text_;  // what this process wrote: released only while the file still holds it
  std::optional<LockHolder> taken_over_;
  pid_t owner_ = 0;
};

}  // namespace quadwalk
