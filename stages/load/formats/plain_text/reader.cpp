// The plain-text trial format as a registered reader: grf.csv + markers.csv, found by name.

#include "stages/load/reader.hpp"
#include "stages/load/formats/plain_text/plain_text.hpp"

namespace fs = std::filesystem;

namespace quadwalk {
namespace {
namespace plain_text_format {  // unique within a unity build of the readers

bool is_plain_name(const fs::path& p) {
  const std::string n = p.filename().string();
  return n == "grf.csv" || n == "markers.csv";
}

// The pair, whenever either is present (a missing partner is then an error naming it).
std::vector<fs::path> claim_folder(const TrialFolder& folder, bool fallback) {
  if (!fallback && !folder.has("grf.csv") && !folder.has("markers.csv")) return {};
  return {folder.dir() / "grf.csv", folder.dir() / "markers.csv"};
}

bool claims_file(const fs::path& path, std::string_view) {
  return is_plain_name(path);
}

Raw load(const std::vector<fs::path>& files, FileCache& cache, const LoadOptions&) {
  fs::path grf_path, markers_path;
  for (const auto& p : files) (p.filename() == "grf.csv" ? grf_path : markers_path) = p;
  if (grf_path.empty()) grf_path = markers_path.parent_path() / "grf.csv";
  if (markers_path.empty()) markers_path = grf_path.parent_path() / "markers.csv";
  Raw raw;
  // Both files are read (and hashed) before either is parsed: a missing file is reported
  // before a fault in the other.
  const std::string& grf_text = cache.bytes(grf_path);
  const std::string& markers_text = cache.bytes(markers_path);
  read_source(raw, grf_path, cache);
  read_source(raw, markers_path, cache);
  raw.force_file = grf_path.string();
  raw.markers_file = markers_path.string();

  ForceRecord force = parse_grf_csv(grf_text, raw.force_file);
  raw.force_rate_hz = force.rate_hz;
  raw.force_t0_s = force.t0_s;
  raw.force_N = std::move(force.force_N);

  MarkerRecord markers = parse_markers_csv(markers_text, raw.markers_file);
  raw.marker_rate_hz = markers.rate_hz;
  raw.marker_t0_s = markers.t0_s;
  raw.marker_names = std::move(markers.names);
  raw.markers_m = std::move(markers.positions_m);
  return raw;
}

}  // namespace plain_text_format
}  // namespace

const FormatReader& plain_text_reader() {
  static const FormatReader r{"plain-text", "grf.csv and markers.csv",
                              plain_text_format::claim_folder, plain_text_format::claims_file,
                              plain_text_format::load};
  return r;
}

}  // namespace quadwalk
