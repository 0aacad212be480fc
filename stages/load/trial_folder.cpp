#include "stages/load/trial_folder.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>

#include "stages/common/errors.hpp"
#include "stages/load/lab_trial.hpp"
#include "stages/load/plain_text.hpp"

namespace quadwalk {

std::optional<std::size_t> Raw::marker_index(const std::string& name) const {
  for (std::size_t i = 0; i < marker_names.size(); ++i) {
    if (marker_names[i] == name) return i;
  }
  return std::nullopt;
}

std::string read_file_bytes(const std::filesystem::path& path) {
  // open + fstat + read + close: each system call costs ~5 us on the benchmark VMs, and the
  // std::filesystem checks plus std::ifstream took eight per file (docs/performance.md).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT || errno == ENOTDIR) throw InputError(path.string(), "file not found");
    throw InputError(path.string(), "cannot open file for reading");
  }
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw InputError(path.string(), "cannot open file for reading");
  if (S_ISDIR(st.st_mode)) throw InputError(path.string(), "is a directory, expected a file");
  // One read into a string of the file's size (a stringstream copy cost as much as parsing),
  // then whatever is left (a file that grew, or one whose size is unknown, e.g. a pipe).
  std::string bytes(S_ISREG(st.st_mode) ? static_cast<std::size_t>(st.st_size) : 0, '\0');
  std::size_t have = 0;
  char chunk[65536];
  while (true) {
    // Into the string while it has room; then through a chunk, so that the end of a file of
    // the expected size costs no reallocation.
    const bool room = have < bytes.size();
    char* to = room ? bytes.data() + have : chunk;
    const std::size_t want = room ? bytes.size() - have : sizeof chunk;
    const ssize_t n = ::read(fd, to, want);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path.string(), "read error");
    if (n == 0) break;
    if (!room) {
      bytes.resize(have);
      bytes.append(chunk, static_cast<std::size_t>(n));
    }
    have += static_cast<std::size_t>(n);
  }
  bytes.resize(have);
  return bytes;
}

Raw load_trial_folder(const std::filesystem::path& dir, FileCache* files) {
  FileCache own;
  FileCache& cache = files ? *files : own;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw InputError(dir.string(),
                     "trial folder not found (expected a directory holding "
                     "grf.csv and markers.csv)");
  }
  Raw raw;
  const std::filesystem::path grf_path = dir / "grf.csv";
  const std::filesystem::path markers_path = dir / "markers.csv";
  // The plain-text pair first; without it, one lab export (docs/formats.md).
  const bool plain = cache.exists(grf_path) || cache.exists(markers_path);
  const std::vector<std::filesystem::path> lab =
      plain ? std::vector<std::filesystem::path>{} : find_lab_files(dir);
  if (!lab.empty()) {
    raw = load_lab_files(lab);
  } else {
    const std::string& grf_text = cache.bytes(grf_path);
    const std::string& markers_text = cache.bytes(markers_path);
    raw.sources.push_back({grf_path.string(), cache.sha256(grf_path)});
    raw.sources.push_back({markers_path.string(), cache.sha256(markers_path)});

    ForceRecord force = parse_grf_csv(grf_text, grf_path.string());
    raw.force_rate_hz = force.rate_hz;
    raw.force_t0_s = force.t0_s;
    raw.force_N = std::move(force.force_N);

    MarkerRecord markers = parse_markers_csv(markers_text, markers_path.string());
    raw.marker_rate_hz = markers.rate_hz;
    raw.marker_t0_s = markers.t0_s;
    raw.marker_names = std::move(markers.names);
    raw.markers_m = std::move(markers.positions_m);
  }

  const std::filesystem::path meta_path = dir / "trial.yaml";
  if (cache.exists(meta_path)) {
    const std::string& meta_text = cache.bytes(meta_path);
    raw.sources.push_back({meta_path.string(), cache.sha256(meta_path)});
    raw.meta = parse_trial_yaml(meta_text, meta_path.string(), raw.warnings);
  }
  return raw;
}

}  // namespace quadwalk
