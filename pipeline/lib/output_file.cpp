#include "pipeline/lib/output_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/random.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace fs = std::filesystem;

namespace quadwalk {
namespace {

std::string host_name() {
  char host[256] = {0};
  if (::gethostname(host, sizeof host - 1) != 0) host[0] = 0;
  return host;
}

std::string random_hex() {
  unsigned char bytes[8] = {0};
  std::size_t got = 0;
  while (got < sizeof bytes) {
    const ssize_t n = ::getrandom(bytes + got, sizeof bytes - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw OutputError(std::string("no random bytes for a temporary file's name: ") +
                        std::strerror(errno));
    got += static_cast<std::size_t>(n);
  }
  char hex[2 * sizeof bytes + 1];
  for (std::size_t i = 0; i < sizeof bytes; ++i) std::snprintf(hex + 2 * i, 3, "%02x", bytes[i]);
  return hex;
}

// True when `p` is `root` or below it (both absolute and normal).
bool inside(const fs::path& p, const fs::path& root) {
  auto r = root.begin(), q = p.begin();
  for (; r != root.end(); ++r, ++q) {
    if (r->empty()) continue;  // a trailing separator
    if (q == p.end() || *q != *r) return false;
  }
  return true;
}

}  // namespace

std::string temporary_name(const std::string& file_name) {
  return file_name + ".tmp-" + host_name() + "-" + std::to_string(::getpid()) + "-" + random_hex();
}

OutputFile::OutputFile(fs::path target) : target_(std::move(target)) {
  // A name taken by another file (vanishingly unlikely) just means another draw.
  for (int attempt = 0; attempt < 8; ++attempt) {
    temporary_ = target_.parent_path() / temporary_name(target_.filename().string());
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ >= 0) return;
    if (errno != EEXIST) break;
  }
  const int error = errno;
  temporary_.clear();
  fail("cannot create a temporary file for " + target_.string(), error);
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temporary_.empty()) ::unlink(temporary_.c_str());
}

void OutputFile::fail(const std::string& what, int error) {
  throw OutputError(what + ": " + std::strerror(error));
}

void OutputFile::write(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("cannot write " + target_.string(), errno);
    if (n == 0) fail("cannot write " + target_.string(), EIO);
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

void OutputFile::commit() {
  const int fd = fd_;
  fd_ = -1;
  // close() is where a file system that defers its errors (NFS, quotas) reports them.
  if (::close(fd) != 0) fail("cannot write " + target_.string(), errno);
  if (::rename(temporary_.c_str(), target_.c_str()) != 0) {
    fail("cannot rename " + temporary_.string() + " to " + target_.string(), errno);
  }
  committed_ = true;
}

void write_file_atomically(const fs::path& target, std::string_view bytes) {
  OutputFile out(target);
  out.write(bytes);
  out.commit();
}

bool process_alive(pid_t pid) {
  if (::kill(pid, 0) != 0 && errno == ESRCH) return false;
  // kill(pid, 0) also succeeds for a zombie (a writer killed but not yet reaped by its
  // parent, e.g. a batch worker whose parent was killed with it): it writes nothing more.
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return true;  // no /proc: trust kill()
  const auto close = line.rfind(')');          // "pid (comm) state ...": comm may hold ')'
  if (close == std::string::npos || close + 2 >= line.size()) return true;
  const char state = line[close + 2];
  return state != 'Z' && state != 'X';
}

void remove_stale_temporaries(const fs::path& dir) {
  const std::string host = host_name();
  if (host.empty()) return;
  const std::string prefix = ".tmp-" + host + "-";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const auto at = name.rfind(prefix);
    if (at == std::string::npos) continue;
    // "<pid>-<random hex>" (or "<pid>", as quadwalk 0.1 wrote them).
    const std::string rest = name.substr(at + prefix.size());
    char* end = nullptr;
    const long pid = std::strtol(rest.c_str(), &end, 10);
    if (end == rest.c_str() || pid <= 0) continue;
    if (*end != 0 && (*end != '-' || std::string(end + 1).find_first_not_of("0123456789abcdef") !=
                                         std::string::npos)) {
      continue;
    }
    // Only files whose writer is gone: another live run may be writing.
    if (!process_alive(static_cast<pid_t>(pid))) fs::remove(e.path(), ec);
  }
}

fs::path output_folder(const fs::path& root, const std::string& name) {
  const fs::path dir = root / name;
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(dir, ec))) {
    // Followed link by link (a dangling one too: create_directories would make its target).
    fs::path at = dir;
    for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(at, ec)); ++hops) {
      const fs::path to = fs::read_symlink(at, ec);
      at = (to.is_absolute() ? to : at.parent_path() / to).lexically_normal();
    }
    const fs::path real = fs::weakly_canonical(at, ec);
    const fs::path real_root = fs::weakly_canonical(root, ec);
    if (!inside(real, real_root)) {
      throw OutputError(dir.string() + " is a symbolic link to " + real.string() +
                        ", outside the output folder " + root.string() +
                        ": refused (nothing is written through it; remove the link or choose "
                        "another output folder)");
    }
  }
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw OutputError("cannot create the output folder " + dir.string() + ": " +
                      (ec ? ec.message() : std::string("a file of that name is in the way")));
  }
  return dir;
}

}  // namespace quadwalk
