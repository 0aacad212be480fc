// OpenSim as a registered reader: one .trc (markers) and one .mot (force sets).

#include <cctype>
#include <cmath>
#include <limits>

#include "stages/common/errors.hpp"
#include "stages/load/force_plate.hpp"
#include "stages/load/formats/c3d/c3d.hpp"
#include "stages/load/formats/opensim/opensim.hpp"
#include "stages/load/plausible.hpp"
#include "stages/load/reader.hpp"

namespace fs = std::filesystem;

namespace quadwalk {
namespace {
namespace opensim_format {  // unique within a unity build of the readers

std::vector<fs::path> claim_folder(const TrialFolder& folder, bool) {
  std::vector<fs::path> out;
  for (const auto& p : folder.files()) {
    const std::string x = lower_extension(p);
    if (x == ".trc" || x == ".mot") out.push_back(p);
  }
  return out;
}

bool claims_file(const fs::path&, std::string_view bytes) {
  return opensim::looks_like_trc(bytes) || opensim::looks_like_mot(bytes);
}

// OpenSim's ground frame has y up (x forward, z lateral): the lab_up setting's automatic choice
// for these files is +y, whose rotation into quadwalk's z-up lab keeps x: (x, -z, y).
Eigen::Matrix3d opensim_to_z_up(const ForcePlateParams& params) {
  return to_z_up(params.lab_up == LabUp::automatic ? LabUp::pos_y : params.lab_up);
}

void read_trc(Raw& raw, const std::string& text, const std::string& file,
              const ForcePlateParams& params) {
  const opensim::Trc t = opensim::parse_trc(text, file);
  const double k = c3d::metres_per_unit(t.units.empty() ? "mm" : t.units);
  if (k == 0.0) throw InputError(file, "Units '" + t.units + "' not known (mm, cm, m)", 3);
  raw.marker_rate_hz = t.rate_hz;
  check_sampling_rate(t.rate_hz, RecordKind::markers, file, 3, 0, "DataRate");
  raw.marker_t0_s = t.time_s.empty() ? 0.0 : t.time_s.front();
  raw.marker_names = t.names;
  const Eigen::Matrix3d Rt = opensim_to_z_up(params).transpose();
  for (const auto& pos : t.positions) raw.markers_m.push_back(pos * Rt * k);
  for (const auto& w : t.warnings) raw.warnings.push_back(file + ": " + w);
}

Eigen::MatrixXd columns3(const opensim::Mot& m, long cx, long cy, long cz) {
  Eigen::MatrixXd v(m.data.rows(), 3);
  v.col(0) = m.data.col(cx);
  v.col(1) = m.data.col(cy);
  v.col(2) = m.data.col(cz);
  return v;
}

void read_mot(Raw& raw, const std::string& text, const std::string& file,
              const ForcePlateParams& params) {
  const opensim::Mot m = opensim::parse_mot(text, file);
  const long ct = m.column("time");
  if (ct < 0) throw InputError(file, "no 'time' column");
  std::vector<double> t(static_cast<std::size_t>(m.data.rows()));
  for (Eigen::Index i = 0; i < m.data.rows(); ++i) t[static_cast<std::size_t>(i)] = m.data(i, ct);
  raw.force_rate_hz = opensim::uniform_rate(t, file, "time column");
  check_sampling_rate(raw.force_rate_hz, RecordKind::force, file, 0, 0, "time");
  raw.force_t0_s = t.empty() ? 0.0 : t.front();
  raw.force_N = Eigen::MatrixXd::Zero(m.data.rows(), 3);
  for (std::size_t c = 0; c < m.columns.size(); ++c) {
    const std::string& label = m.columns[c];
    if (!label.ends_with("_vx")) continue;
    const std::string base = label.substr(0, label.size() - 1);  // "..._v"
    const long cy = m.column(base + "y"), cz = m.column(base + "z");
    if (cy < 0 || cz < 0) continue;
    // The force applied to the body.
    const Eigen::Matrix3d Rt = opensim_to_z_up(params).transpose();
    Eigen::MatrixXd f = columns3(m, static_cast<long>(c), cy, cz) * Rt;
    if (points_down_when_loaded(f, params)) {
      raw.warnings.push_back(file + " (" + base + "xyz" +
                             "): the vertical force points down when loaded; negated");
      f = -f;
    }
    std::string pbase = base;
    pbase.back() = 'p';
    const long px = m.column(pbase + "x"), py = m.column(pbase + "y"), pz = m.column(pbase + "z");
    Eigen::MatrixXd cop =
        Eigen::MatrixXd::Constant(m.data.rows(), 3, std::numeric_limits<double>::quiet_NaN());
    if (px >= 0 && py >= 0 && pz >= 0) {
      cop = columns3(m, px, py, pz) * Rt;  // metres already
      mask_cop(cop, f, params);
    }
    raw.force_N += f;
    raw.plate_force_N.push_back(std::move(f));
    raw.plate_cop_m.push_back(std::move(cop));
  }
  if (raw.plate_force_N.empty()) {
    throw InputError(file, "no force columns (<name>_vx, <name>_vy, <name>_vz)");
  }
}

Raw load(const std::vector<fs::path>& files, FileCache& cache, const LoadOptions& options) {
  if (files.empty()) throw InputError("", "no input files");
  Raw raw;
  for (const auto& p : files) {
    const std::string& text = read_source(raw, p, cache);
    const std::string file = p.string();
    if (opensim::looks_like_trc(text)) {
      if (!raw.markers_file.empty()) throw InputError(file, "a second .trc file in the same trial");
      raw.markers_file = file;
      read_trc(raw, text, file, options.plates);
      continue;
    }
    if (!raw.force_file.empty()) throw InputError(file, "a second .mot file in the same trial");
    raw.force_file = file;
    read_mot(raw, text, file, options.plates);
  }
  if (raw.markers_file.empty()) {
    throw InputError(files.front().string(), "OpenSim pair without a .trc file");
  }
  if (raw.force_file.empty()) {
    throw InputError(files.front().string(), "OpenSim pair without a .mot file");
  }
  return raw;
}

}  // namespace opensim_format
}  // namespace

const FormatReader& opensim_reader() {
  static const FormatReader r{"opensim", "one .trc with one .mot", opensim_format::claim_folder,
                              opensim_format::claims_file, opensim_format::load};
  return r;
}

}  // namespace quadwalk
