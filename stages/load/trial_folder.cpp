#include "stages/load/trial_folder.hpp"

#include <fstream>
#include <sstream>

#include "stages/common/errors.hpp"
#include "stages/common/sha256.hpp"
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
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path.string(), "file not found");
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path.string(), "is a directory, expected a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open file for reading");
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw InputError(path.string(), "read error");
  return std::move(buf).str();
}

Raw load_trial_folder(const std::filesystem::path& dir) {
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
  const bool plain =
      std::filesystem::exists(grf_path, ec) || std::filesystem::exists(markers_path, ec);
  const std::vector<std::filesystem::path> lab =
      plain ? std::vector<std::filesystem::path>{} : find_lab_files(dir);
  if (!lab.empty()) {
    raw = load_lab_files(lab);
  } else {
    const std::string grf_text = read_file_bytes(grf_path);
    const std::string markers_text = read_file_bytes(markers_path);
    raw.sources.push_back({grf_path.string(), sha256_hex(grf_text)});
    raw.sources.push_back({markers_path.string(), sha256_hex(markers_text)});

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
  if (std::filesystem::exists(meta_path, ec)) {
    const std::string meta_text = read_file_bytes(meta_path);
    raw.sources.push_back({meta_path.string(), sha256_hex(meta_text)});
    raw.meta = parse_trial_yaml(meta_text, meta_path.string(), raw.warnings);
  }
  return raw;
}

}  // namespace quadwalk
