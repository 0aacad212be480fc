// Qualisys TSV as a registered reader: one 3D export and one force export per plate.

#include <cctype>

#include "stages/common/errors.hpp"
#include "stages/load/force_plate.hpp"
#include "stages/load/formats/qtm_tsv/qtm_tsv.hpp"
#include "stages/load/reader.hpp"

namespace fs = std::filesystem;

namespace quadwalk {
namespace {
namespace qtm_tsv_format {  // unique within a unity build of the readers

std::vector<fs::path> claim_folder(const TrialFolder& folder, bool) {
  return folder.files_with_extension(".tsv");
}

bool claims_file(const fs::path&, std::string_view bytes) {
  return qtm::looks_like_qtm_tsv(bytes);
}

// One plate's force on the animal (lab axes, N) and COP (lab axes, m), with the shared plate
// geometry and physics of force_plate.hpp.
// `up`: the lab's vertical in the file's axes; `to_quadwalk`: the rotation into the z-up frame.
void add_plate(Raw& raw, const qtm::PlateForce& pf, const std::string& file,
               const ForcePlateParams& params, const Eigen::Vector3d& up,
               const Eigen::Matrix3d& to_quadwalk) {
  const std::optional<PlateFrame> frame = plate_frame_from_corners(pf.corners_mm);
  if (!frame) throw InputError(file, "degenerate corners");
  // Values in plate axes (from the corners) when the export says "local" coordinates.
  const Eigen::Matrix3d R =
      pf.local_coordinates ? frame->plate_to_lab : Eigen::Matrix3d::Identity();
  const Eigen::Vector3d centre_m = frame->centre * 1e-3;
  // QTM exports the force the subject exerts on the plate: the force on the
  // animal is its opposite.
  Eigen::MatrixXd f = -(pf.force_N * R.transpose());
  if (points_down_when_loaded(f, params, up)) {
    raw.warnings.push_back(file + " (" + pf.plate_name +
                           "): the vertical force points down when loaded; negated");
    f = -f;
  }
  const Eigen::Index n = f.rows();
  Eigen::MatrixXd cop(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d local = pf.cop_mm.row(i).transpose() * 1e-3;
    cop.row(i) = (pf.local_coordinates ? Eigen::Vector3d(centre_m + R * local) : local).transpose();
  }
  f = f * to_quadwalk.transpose();
  cop = cop * to_quadwalk.transpose();
  mask_cop(cop, f, params);
  raw.force_N += f;
  raw.plate_force_N.push_back(std::move(f));
  raw.plate_cop_m.push_back(std::move(cop));
}

Raw load(const std::vector<fs::path>& files, FileCache& cache, const LoadOptions& options) {
  if (files.empty()) throw InputError("", "no input files");
  Raw raw;
  std::vector<qtm::PlateForce> plates;
  std::vector<std::string> plate_files;
  for (const auto& p : files) {
    const std::string& text = read_source(raw, p, cache);
    if (qtm::is_force_export(text)) {
      plates.push_back(qtm::parse_force(text, p.string()));
      plate_files.push_back(p.string());
      continue;
    }
    if (!raw.markers_file.empty()) {
      throw InputError(p.string(), "a second QTM 3D export in the same trial");
    }
    raw.markers_file = p.string();
    const qtm::Markers3d m = qtm::parse_markers_3d(text, p.string());
    raw.marker_rate_hz = m.rate_hz;
    raw.marker_t0_s = m.time_s.empty() ? 0.0 : m.time_s.front();
    raw.marker_names = m.names;
    for (const auto& pos : m.positions_mm) raw.markers_m.push_back(pos * 1e-3);
  }
  if (raw.markers_file.empty()) {
    throw InputError(files.front().string(), "QTM set without a 3D (marker) export");
  }
  if (plates.empty()) {
    throw InputError(files.front().string(), "QTM set without a force export (<name>_f_1.tsv)");
  }
  // The lab's vertical from the plates' corners (lab axes) and the markers.
  std::vector<Eigen::Vector3d> normals, centres_mm;
  for (const auto& pf : plates) {
    if (const auto fr = plate_frame_from_corners(pf.corners_mm)) {
      normals.push_back(fr->plate_to_lab.col(2));
      centres_mm.push_back(fr->centre);
    }
  }
  std::vector<Eigen::MatrixXd> markers_mm;
  for (const auto& m : raw.markers_m) markers_mm.push_back(m * 1e3);
  std::vector<std::string> found;
  const LabUp lab_up = resolve_lab_up(options.plates, normals, centres_mm, markers_mm, found);
  for (const auto& w : found) raw.warnings.push_back(raw.markers_file + ": " + w);
  const Eigen::Matrix3d to_quadwalk = to_z_up(lab_up);
  for (auto& m : raw.markers_m) m = m * to_quadwalk.transpose();
  raw.force_file = plate_files.front();
  const auto n = static_cast<Eigen::Index>(plates.front().sample.size());
  raw.force_rate_hz = plates.front().rate_hz;
  raw.force_t0_s = plates.front().time_s.empty() ? 0.0 : plates.front().time_s.front();
  raw.force_N = Eigen::MatrixXd::Zero(n, 3);
  for (std::size_t k = 0; k < plates.size(); ++k) {
    const qtm::PlateForce& pf = plates[k];
    if (static_cast<Eigen::Index>(pf.sample.size()) != n || pf.rate_hz != raw.force_rate_hz ||
        pf.first_sample != plates.front().first_sample) {
      throw InputError(plate_files[k],
                       "force export does not share the first plate's samples "
                       "(count, FREQUENCY, FIRST_SAMPLE)");
    }
    add_plate(raw, pf, plate_files[k], options.plates, up_vector(lab_up), to_quadwalk);
  }
  return raw;
}

}  // namespace qtm_tsv_format
}  // namespace

const FormatReader& qtm_tsv_reader() {
  static const FormatReader r{"qtm-tsv", "one QTM 3D export (.tsv) with its force exports",
                              qtm_tsv_format::claim_folder, qtm_tsv_format::claims_file,
                              qtm_tsv_format::load};
  return r;
}

}  // namespace quadwalk
