// C3D as a registered reader: one .c3d file holds the markers and the force plates.

#include <cctype>

#include "stages/common/errors.hpp"
#include "stages/load/formats/c3d/c3d_raw.hpp"
#include "stages/load/plausible.hpp"
#include "stages/load/reader.hpp"

namespace fs = std::filesystem;

namespace quadwalk {

Raw raw_from_c3d(const c3d::C3dFile& f, const c3d::PlateForces& plates) {
  Raw raw;
  const double k = c3d::metres_per_unit(f.point_units);
  if (k == 0.0) {
    throw InputError(f.file,
                     "POINT:UNITS '" + f.point_units + "' is not a length unit (mm, cm, m)");
  }
  raw.markers_file = raw.force_file = f.file;
  raw.marker_rate_hz = f.point_rate_hz;
  raw.marker_t0_s = static_cast<double>(f.first_frame - 1) / f.point_rate_hz;
  raw.marker_names = f.point_labels;
  // The file's lab axes into quadwalk's z-up frame (rows are samples: v' = v R^T).
  const Eigen::Matrix3d Rt = to_z_up(plates.lab_up).transpose();
  // Only samples x 3 matrices are rotated: an unusable plate or a file without points leaves
  // empty ones, and an empty matrix times a 3 x 3 one is a size mismatch (a fuzz finding).
  auto rotated = [&Rt](const Eigen::MatrixXd& m) -> Eigen::MatrixXd {
    return m.cols() == 3 ? Eigen::MatrixXd(m * Rt) : m;
  };
  for (const auto& p : f.points) raw.markers_m.push_back(rotated(p * k));
  raw.force_rate_hz = plates.rate_hz;
  raw.force_t0_s = plates.t0_s;
  raw.force_N = rotated(plates.total_N);
  for (const auto& p : plates.plates) {
    raw.plate_force_N.push_back(rotated(p.force_N));
    raw.plate_cop_m.push_back(rotated(p.cop_m));
  }
  for (const auto& w : f.warnings) raw.warnings.push_back(f.file + ": " + w);
  for (const auto& w : plates.warnings) raw.warnings.push_back(f.file + ": " + w);
  return raw;
}

namespace {
namespace c3d_format {  // unique within a unity build of the readers

std::vector<fs::path> claim_folder(const TrialFolder& folder, bool) {
  return folder.files_with_extension(".c3d");
}

// By content (the 0x50 keys and the processor byte), or by the extension, so that the C3D
// reader says what is wrong with a damaged .c3d.
bool claims_file(const fs::path& path, std::string_view bytes) {
  return lower_extension(path) == ".c3d" ||
         c3d::looks_like_c3d({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()});
}

Raw load(const std::vector<fs::path>& files, FileCache& cache, const LoadOptions& options) {
  if (files.empty()) throw InputError("", "no input files");
  if (files.size() != 1) {
    throw InputError(files[1].string(),
                     "a second C3D file in the same trial (a C3D trial is one .c3d file)");
  }
  const fs::path& path = files.front();
  const c3d::C3dFile f = c3d::read_c3d(path, &cache);
  const c3d::PlateForces pf = c3d::compute_plate_forces(f, options.plates);
  if (pf.plates.empty()) {
    throw InputError(path.string(),
                     "no force plates (FORCE_PLATFORM:USED is 0 or missing): a "
                     "trial needs the ground reaction force");
  }
  for (const auto& p : pf.plates) {
    if (!p.usable()) {
      throw InputError(path.string(), p.problem +
                                          " (the plate is unusable; `quadwalk inspect` shows "
                                          "the file's other plates)");
    }
  }
  Raw raw = raw_from_c3d(f, pf);
  read_source(raw, path, cache);
  check_sampling_rate(raw.marker_rate_hz, RecordKind::markers, path.string(), 0, 0, "POINT:RATE");
  check_sampling_rate(raw.force_rate_hz, RecordKind::force, path.string(), 0, 0, "ANALOG:RATE");
  return raw;
}

}  // namespace c3d_format
}  // namespace

const FormatReader& c3d_reader() {
  static const FormatReader r{"c3d", "one .c3d file", c3d_format::claim_folder,
                              c3d_format::claims_file, c3d_format::load};
  return r;
}

}  // namespace quadwalk
