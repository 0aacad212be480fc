#include "pipeline/lib/run_lock.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "pipeline/lib/output_file.hpp"
#include "pipeline/lib/trial_runner.hpp"
#include "stages/common/errors.hpp"

namespace fs = std::filesystem;

namespace quadwalk {
namespace {

constexpr const char* kFirstLine = "quadwalk lock";

std::string host_name() {
  char host[256] = {0};
  if (::gethostname(host, sizeof host - 1) != 0) return "";
  return host;
}

// Field 22 of /proc/<pid>/stat (the start time in clock ticks after boot); -1 when unknown.
long long start_ticks(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return -1;
  const auto close = line.rfind(')');  // "pid (comm) state ...": comm may hold ')'
  if (close == std::string::npos) return -1;
  std::istringstream rest(line.substr(close + 1));
  std::string field;
  for (int i = 3; i <= 22; ++i) {
    if (!(rest >> field)) return -1;
  }
  try {
    return std::stoll(field);
  } catch (const std::exception&) {
    return -1;
  }
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// The whole file, or nullopt when it does not exist (released in the meantime).
std::optional<std::string> read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    if (errno == ENOENT) return std::nullopt;
    throw std::runtime_error("cannot read the lock file " + file.string() + ": " +
                             std::strerror(errno));
  }
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) {
    throw std::runtime_error("cannot write the lock file " + file.string() + ": " +
                             std::strerror(errno));
  }
}

// link(2) from a complete file: atomic, also on NFS (where a lost reply can report a failure
// of a link that was made, hence the link count).
bool link_file(const fs::path& from, const fs::path& to, int& error) {
  if (::link(from.c_str(), to.c_str()) == 0) return true;
  error = errno;
  struct stat st {};
  if (error != EEXIST && ::stat(from.c_str(), &st) == 0 && st.st_nlink == 2) return true;
  return false;
}

}  // namespace

std::string describe(const LockHolder& h) {
  std::string s = "pid " + std::to_string(h.pid) + " on host " + h.host;
  if (!h.started_utc.empty()) s += ", since " + h.started_utc;
  if (!h.command.empty()) s += ": " + h.command;
  return s;
}

std::string lock_text(const LockHolder& h) {
  std::string command = h.command;
  for (char& c : command) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return std::string(kFirstLine) + "\nhost: " + h.host + "\npid: " + std::to_string(h.pid) +
         "\nstart_ticks: " + std::to_string(h.start_ticks) + "\nstarted_utc: " + h.started_utc +
         "\ncommand: " + command + "\n";
}

LockHolder parse_lock_text(const std::string& text, const fs::path& file) {
  std::istringstream in(text);
  std::string line;
  long n = 0;
  auto bad = [&](const std::string& why) {
    return InputError(file.string(),
                      why +
                          " (not a quadwalk lock file; remove it if no quadwalk run or "
                          "summarize is using this folder)",
                      n);
  };
  n = 1;
  if (!std::getline(in, line) || line != kFirstLine) {
    throw bad(std::string("expected the first line '") + kFirstLine + "'");
  }
  LockHolder h;
  bool have_host = false, have_pid = false;
  while (std::getline(in, line)) {
    ++n;
    const auto colon = line.find(": ");
    if (colon == std::string::npos) throw bad("expected 'key: value'");
    const std::string key = line.substr(0, colon), value = line.substr(colon + 2);
    try {
      if (key == "host") {
        h.host = value;
        have_host = true;
      } else if (key == "pid") {
        std::size_t used = 0;
        const long long pid = std::stoll(value, &used);
        if (used != value.size() || pid <= 0) throw std::invalid_argument(value);
        h.pid = static_cast<pid_t>(pid);
        have_pid = true;
      } else if (key == "start_ticks") {
        std::size_t used = 0;
        h.start_ticks = std::stoll(value, &used);
        if (used != value.size()) throw std::invalid_argument(value);
      } else if (key == "started_utc") {
        h.started_utc = value;
      } else if (key == "command") {
        h.command = value;
      }
    } catch (const std::logic_error&) {
      throw bad("key '" + key + "': expected a whole number, got '" + value + "'");
    }
  }
  if (!have_host || !have_pid) throw bad("expected the keys 'host' and 'pid'");
  return h;
}

LockHolder this_process(const std::string& command) {
  LockHolder h;
  h.host = host_name();
  h.pid = ::getpid();
  h.start_ticks = start_ticks(h.pid);
  h.started_utc = utc_now();
  h.command = command;
  return h;
}

bool holder_is_dead(const LockHolder& h) {
  if (h.host != host_name()) return false;  // cannot be known from here
  if (!process_alive(h.pid)) return true;
  // Alive, but is it the holder? A pid is reused once its process is gone.
  const long long now = start_ticks(h.pid);
  return h.start_ticks >= 0 && now >= 0 && now != h.start_ticks;
}

LockBusy::LockBusy(fs::path file, LockHolder holder)
    : std::runtime_error(
          "the output folder " + file.parent_path().string() + " is in use: its lock " +
          file.string() + " is held by " + describe(holder) +
          (holder.host == host_name()
               ? ". Wait for it to finish, or pass --wait to wait for it"
               : ". That host is not this one, so quadwalk cannot tell whether the process "
                 "still runs: if it is gone, remove " +
                     file.string() + "; else wait for it, or pass --wait")),
      file_(std::move(file)),
      holder_(std::move(holder)) {}

RunLock::RunLock(fs::path file, std::string text, std::optional<LockHolder> taken_over)
    : file_(std::move(file)),
      text_(std::move(text)),
      taken_over_(std::move(taken_over)),
      owner_(::getpid()) {}

RunLock::RunLock(RunLock&& other) noexcept
    : file_(std::move(other.file_)),
      text_(std::move(other.text_)),
      taken_over_(std::move(other.taken_over_)),
      owner_(other.owner_) {
  other.file_.clear();
}

RunLock::~RunLock() {
  if (file_.empty() || ::getpid() != owner_) return;
  try {
    const auto now = read_file(file_);
    if (now && *now == text_) ::unlink(file_.c_str());
  } catch (...) {
    // A lock that cannot be read back is left: it names this process, which is then gone,
    // so the next run on this host takes it over.
  }
}

RunLock RunLock::acquire(const fs::path& dir, const std::string& command, const Options& options) {
  const fs::path lock = dir / kRunLockFile;
  const LockHolder me = this_process(command);
  const std::string text = lock_text(me);
  // The complete file first, linked into place below; its name is this process's own.
  const fs::path mine =
      dir / (std::string(kRunLockFile) + ".tmp-" + me.host + "-" + std::to_string(me.pid));
  struct RemoveMine {
    const fs::path& f;
    ~RemoveMine() { ::unlink(f.c_str()); }
  } remove_mine{mine};  // also when it cannot be written (a full disk)
  write_file(mine, text);

  std::optional<LockHolder> taken_over;
  bool told = false;
  for (;;) {
    int error = 0;
    if (link_file(mine, lock, error)) return RunLock(lock, text, taken_over);
    if (error != EEXIST) {
      throw std::runtime_error("cannot create the lock file " + lock.string() + ": " +
                               std::strerror(error));
    }
    const auto held = read_file(lock);
    if (!held) continue;  // released in the meantime
    const LockHolder holder = parse_lock_text(*held, lock);
    if (holder_is_dead(holder)) {
      // Taken over under a second lock, so that of two processes finding the same dead
      // holder only one removes the file, and only while it still holds the dead holder's
      // text (the other may have made a fresh lock by then).
      const fs::path guard = dir / (std::string(kRunLockFile) + ".takeover");
      int guard_error = 0;
      if (link_file(mine, guard, guard_error)) {
        const auto again = read_file(lock);
        if (again && *again == *held && ::unlink(lock.c_str()) == 0) taken_over = holder;
        ::unlink(guard.c_str());
      } else if (guard_error == EEXIST) {
        // Another process is taking over; a guard left by one that died while doing so (an
        // instant's work) is removed like a dead holder's lock.
        const auto g = read_file(guard);
        if (g && holder_is_dead(parse_lock_text(*g, guard))) ::unlink(guard.c_str());
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      } else {
        throw std::runtime_error("cannot create the lock file " + guard.string() + ": " +
                                 std::strerror(guard_error));
      }
      continue;
    }
    if (!options.wait) throw LockBusy(lock, holder);
    if (!told && options.on_wait) options.on_wait(holder);
    told = true;
    std::this_thread::sleep_for(options.poll);
  }
}

}  // namespace quadwalk
