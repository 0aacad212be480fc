// A test shim for tests/cluster/slurm_array.sh, loaded with LD_PRELOAD into the jobs of one
// submission: in the Slurm array task QUADWALK_HOLD_TASK, the trial file renames after the
// first QUADWALK_HOLD_AFTER ones never happen; the task writes QUADWALK_HOLD_MARK and waits
// there until it is cancelled. So the test cancels a task that is deterministically in the
// middle of its shard (some trial files renamed into place, one written as a temporary and
// not renamed), where a bundled trial takes a few milliseconds and no timing could catch it.
// Everywhere else (other tasks, the summary job, sbatch, bash) it renames as usual.

#include <dlfcn.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace {

bool ends_with_h5(const char* s) {
  const std::size_t n = std::strlen(s);
  return n >= 3 && std::strcmp(s + n - 3, ".h5") == 0;
}

bool holding_task() {
  const char* task = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* hold = std::getenv("QUADWALK_HOLD_TASK");
  return task != nullptr && hold != nullptr && std::strcmp(task, hold) == 0;
}

[[noreturn]] void hold_here(const char* to) {
  if (const char* mark = std::getenv("QUADWALK_HOLD_MARK")) {
    const int fd = ::open(mark, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd >= 0) {
      const char* parts[] = {"held before renaming to ", to, "\n"};
      for (const char* p : parts) {
        if (::write(fd, p, std::strlen(p)) < 0) break;
      }
      ::close(fd);
    }
  }
  for (;;) ::pause();  // until scancel's signal ends the process
}

}  // namespace

extern "C" int rename(const char* from, const char* to) {
  using Rename = int (*)(const char*, const char*);
  static const Rename real = reinterpret_cast<Rename>(::dlsym(RTLD_NEXT, "rename"));
  static int renamed = 0;
  if (holding_task() && ends_with_h5(to)) {
    const char* after = std::getenv("QUADWALK_HOLD_AFTER");
    if (renamed >= (after ? std::atoi(after) : 0)) hold_here(to);
    ++renamed;
  }
  return real(from, to);
}
