#include "stages/load/lab_trial.hpp"

#include "stages/load/plausible.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "stages/common/errors.hpp"
#include "stages/common/sha256.hpp"
#include "stages/load/opensim.hpp"
#include "stages/load/qtm_tsv.hpp"
#include "stages/load/trial_folder.hpp"

namespace fs = std::filesystem;

namespace quadwalk {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string lower_ext(const fs::path& p) {
  std::string e = p.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

std::span<const std::uint8_t> as_bytes(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

// Sampling of a time column: rate from its span, each sample within a
// quarter period of the uniform grid (tolerates times rounded in the file).
double uniform_rate(const std::vector<double>& t, const std::string& file, const char* what) {
  if (t.size() < 2) throw InputError(file, std::string(what) + ": fewer than 2 samples");
  const double span = t.back() - t.front();
  if (!(span > 0.0)) throw InputError(file, std::string(what) + ": time does not increase");
  const double dt = span / static_cast<double>(t.size() - 1);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (std::fabs(t[i] - (t.front() + static_cast<double>(i) * dt)) > 0.25 * dt) {
      throw InputError(file, std::string(what) + ": sample " + std::to_string(i + 1) +
                                 " at t = " + std::to_string(t[i]) +
                                 " s is off the uniform grid (non-uniform sampling)");
    }
  }
  return 1.0 / dt;
}

// The physics check shared by all readers: the ground pushes the animal up.
void check_upward(Eigen::MatrixXd& force, double threshold, const std::string& who,
                  std::vector<std::string>& warnings) {
  double up = 0.0, down = 0.0;
  for (Eigen::Index i = 0; i < force.rows(); ++i) {
    const double fz = force(i, 2);
    if (fz > threshold) up += fz;
    if (fz < -threshold) down -= fz;
  }
  if (down > up) {
    warnings.push_back(who + ": the vertical force points down when loaded; negated");
    force = -force;
  }
}

Raw load_c3d(const fs::path& path, const LabLoadOptions& opt) {
  std::string sha;
  const c3d::C3dFile f = c3d::read_c3d(path, &sha);
  const c3d::PlateForces pf = c3d::compute_plate_forces(f, opt.plates);
  if (pf.plates.empty()) {
    throw InputError(path.string(),
                     "no force plates (FORCE_PLATFORM:USED is 0 or missing): a "
                     "trial needs the ground reaction force");
  }
  Raw raw = raw_from_c3d(f, pf);
  raw.sources.push_back({path.string(), sha});
  check_sampling_rate(raw.marker_rate_hz, RecordKind::markers, path.string(), 0, 0,
                      "POINT:RATE");
  check_sampling_rate(raw.force_rate_hz, RecordKind::force, path.string(), 0, 0, "ANALOG:RATE");
  return raw;
}

Raw load_qtm(const std::vector<fs::path>& files, const LabLoadOptions& opt) {
  Raw raw;
  std::vector<qtm::PlateForce> plates;
  std::vector<std::string> plate_files;
  bool have_3d = false;
  for (const auto& p : files) {
    const std::string text = read_file_bytes(p);
    raw.sources.push_back({p.string(), sha256_hex(text)});
    if (qtm::is_force_export(text)) {
      plates.push_back(qtm::parse_force(text, p.string()));
      plate_files.push_back(p.string());
      continue;
    }
    if (have_3d) throw InputError(p.string(), "a second QTM 3D export in the same trial");
    have_3d = true;
    const qtm::Markers3d m = qtm::parse_markers_3d(text, p.string());
    raw.marker_rate_hz = m.rate_hz;
    raw.marker_t0_s = m.time_s.empty() ? 0.0 : m.time_s.front();
    raw.marker_names = m.names;
    for (const auto& pos : m.positions_mm) raw.markers_m.push_back(pos * 1e-3);
  }
  if (!have_3d) throw InputError(files.front().string(), "QTM set without a 3D (marker) export");
  if (plates.empty()) {
    throw InputError(files.front().string(), "QTM set without a force export (<name>_f_1.tsv)");
  }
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
    // Plate axes from the corners (+x+y, -x+y, -x-y, +x-y).
    const auto& c = pf.corners_mm;
    Eigen::Vector3d ex = (c.col(0) - c.col(1)) + (c.col(3) - c.col(2));
    Eigen::Vector3d ey = (c.col(0) - c.col(3)) + (c.col(1) - c.col(2));
    if (ex.norm() < 1e-9 || ey.norm() < 1e-9)
      throw InputError(plate_files[k], "degenerate corners");
    ex.normalize();
    ey = (ey - ey.dot(ex) * ex).normalized();
    Eigen::Matrix3d R;
    R.col(0) = ex;
    R.col(1) = ey;
    R.col(2) = ex.cross(ey);
    if (!pf.local_coordinates) R.setIdentity();
    const Eigen::Vector3d centre_m = c.rowwise().mean() * 1e-3;
    // QTM exports the force the subject exerts on the plate: the force on
    // the animal is its opposite.
    Eigen::MatrixXd f = -(pf.force_N * R.transpose());
    const std::string who = plate_files[k] + " (" + pf.plate_name + ")";
    check_upward(f, opt.plates.cop_min_fz_N, who, raw.warnings);
    Eigen::MatrixXd cop(n, 3);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!(std::fabs(f(i, 2)) >= opt.plates.cop_min_fz_N)) {
        cop.row(i).setConstant(kNaN);
        continue;
      }
      const Eigen::Vector3d local = pf.cop_mm.row(i).transpose() * 1e-3;
      cop.row(i) =
          (pf.local_coordinates ? Eigen::Vector3d(centre_m + R * local) : local).transpose();
    }
    raw.force_N += f;
    raw.plate_force_N.push_back(std::move(f));
    raw.plate_cop_m.push_back(std::move(cop));
  }
  return raw;
}

// OpenSim's ground frame (x forward, y up, z lateral) to quadwalk's lab
// (x forward, y lateral, z up), keeping a right-handed frame: (x, -z, y).
Eigen::MatrixXd from_opensim_axes(const Eigen::MatrixXd& v) {
  Eigen::MatrixXd out(v.rows(), 3);
  out.col(0) = v.col(0);
  out.col(1) = -v.col(2);
  out.col(2) = v.col(1);
  return out;
}

Raw load_opensim(const std::vector<fs::path>& files, const LabLoadOptions& opt) {
  Raw raw;
  bool have_trc = false, have_mot = false;
  for (const auto& p : files) {
    const std::string text = read_file_bytes(p);
    raw.sources.push_back({p.string(), sha256_hex(text)});
    const std::string file = p.string();
    if (opensim::looks_like_trc(text)) {
      if (have_trc) throw InputError(file, "a second .trc file in the same trial");
      have_trc = true;
      const opensim::Trc t = opensim::parse_trc(text, file);
      const double k = c3d::metres_per_unit(t.units.empty() ? "mm" : t.units);
      if (k == 0.0) throw InputError(file, "Units '" + t.units + "' not known (mm, cm, m)", 3);
      raw.marker_rate_hz = t.rate_hz;
      check_sampling_rate(t.rate_hz, RecordKind::markers, file, 3, 0, "DataRate");
      raw.marker_t0_s = t.time_s.empty() ? 0.0 : t.time_s.front();
      raw.marker_names = t.names;
      for (const auto& pos : t.positions) raw.markers_m.push_back(from_opensim_axes(pos) * k);
      continue;
    }
    if (have_mot) throw InputError(file, "a second .mot file in the same trial");
    have_mot = true;
    const opensim::Mot m = opensim::parse_mot(text, file);
    const long ct = m.column("time");
    if (ct < 0) throw InputError(file, "no 'time' column");
    std::vector<double> t(static_cast<std::size_t>(m.data.rows()));
    for (Eigen::Index i = 0; i < m.data.rows(); ++i) t[static_cast<std::size_t>(i)] = m.data(i, ct);
    raw.force_rate_hz = uniform_rate(t, file, "time column");
    check_sampling_rate(raw.force_rate_hz, RecordKind::force, file, 0, 0, "time");
    raw.force_t0_s = t.empty() ? 0.0 : t.front();
    raw.force_N = Eigen::MatrixXd::Zero(m.data.rows(), 3);
    for (std::size_t c = 0; c < m.columns.size(); ++c) {
      const std::string& label = m.columns[c];
      if (!label.ends_with("_vx")) continue;
      const std::string base = label.substr(0, label.size() - 1);  // "..._v"
      const long cy = m.column(base + "y"), cz = m.column(base + "z");
      if (cy < 0 || cz < 0) continue;
      Eigen::MatrixXd v(m.data.rows(), 3);
      v.col(0) = m.data.col(static_cast<Eigen::Index>(c));
      v.col(1) = m.data.col(cy);
      v.col(2) = m.data.col(cz);
      Eigen::MatrixXd f = from_opensim_axes(v);  // the force applied to the body
      check_upward(f, opt.plates.cop_min_fz_N, file + " (" + base + "xyz)", raw.warnings);
      std::string pbase = base;
      pbase.back() = 'p';
      const long px = m.column(pbase + "x"), py = m.column(pbase + "y"), pz = m.column(pbase + "z");
      Eigen::MatrixXd cop = Eigen::MatrixXd::Constant(m.data.rows(), 3, kNaN);
      if (px >= 0 && py >= 0 && pz >= 0) {
        Eigen::MatrixXd pos(m.data.rows(), 3);
        pos.col(0) = m.data.col(px);
        pos.col(1) = m.data.col(py);
        pos.col(2) = m.data.col(pz);
        cop = from_opensim_axes(pos);  // metres already
        for (Eigen::Index i = 0; i < cop.rows(); ++i) {
          if (!(std::fabs(f(i, 2)) >= opt.plates.cop_min_fz_N)) cop.row(i).setConstant(kNaN);
        }
      }
      raw.force_N += f;
      raw.plate_force_N.push_back(std::move(f));
      raw.plate_cop_m.push_back(std::move(cop));
    }
    if (raw.plate_force_N.empty()) {
      throw InputError(file, "no force columns (<name>_vx, <name>_vy, <name>_vz)");
    }
  }
  if (!have_trc) throw InputError(files.front().string(), "OpenSim pair without a .trc file");
  if (!have_mot) throw InputError(files.front().string(), "OpenSim pair without a .mot file");
  return raw;
}

}  // namespace

const char* lab_format_name(LabFormat f) {
  switch (f) {
    case LabFormat::c3d:
      return "c3d";
    case LabFormat::qtm_3d:
    case LabFormat::qtm_force:
      return "qtm-tsv";
    case LabFormat::trc:
      return "trc";
    case LabFormat::mot:
      return "mot";
    case LabFormat::csv:
      return "csv";
    case LabFormat::unknown:
      break;
  }
  return "unknown";
}

LabFormat sniff_lab_format(const fs::path& path, std::string_view bytes) {
  if (c3d::looks_like_c3d(as_bytes(bytes))) return LabFormat::c3d;
  if (qtm::looks_like_qtm_tsv(bytes)) {
    return qtm::is_force_export(bytes) ? LabFormat::qtm_force : LabFormat::qtm_3d;
  }
  if (opensim::looks_like_trc(bytes)) return LabFormat::trc;
  if (opensim::looks_like_mot(bytes)) return LabFormat::mot;
  const std::string e = lower_ext(path);
  if (e == ".csv") return LabFormat::csv;
  if (e == ".c3d") return LabFormat::c3d;  // let the C3D reader say what is wrong
  return LabFormat::unknown;
}

Raw raw_from_c3d(const c3d::C3dFile& f, const c3d::PlateForces& plates) {
  Raw raw;
  const double k = c3d::metres_per_unit(f.point_units);
  if (k == 0.0) {
    throw InputError(f.file,
                     "POINT:UNITS '" + f.point_units + "' is not a length unit (mm, cm, m)");
  }
  raw.marker_rate_hz = f.point_rate_hz;
  raw.marker_t0_s = static_cast<double>(f.first_frame - 1) / f.point_rate_hz;
  raw.marker_names = f.point_labels;
  for (const auto& p : f.points) raw.markers_m.push_back(p * k);
  raw.force_rate_hz = plates.rate_hz;
  raw.force_t0_s = plates.t0_s;
  raw.force_N = plates.total_N;
  for (const auto& p : plates.plates) {
    raw.plate_force_N.push_back(p.force_N);
    raw.plate_cop_m.push_back(p.cop_m);
  }
  for (const auto& w : f.warnings) raw.warnings.push_back(f.file + ": " + w);
  for (const auto& w : plates.warnings) raw.warnings.push_back(f.file + ": " + w);
  return raw;
}

Raw load_lab_files(const std::vector<fs::path>& files, const LabLoadOptions& options) {
  if (files.empty()) throw InputError("", "no input files");
  std::vector<LabFormat> kinds;
  for (const auto& p : files) {
    // Sniff from the first 4 KiB (a C3D needs its parameter block: 1 KiB).
    std::string head;
    {
      const std::string all = lower_ext(p) == ".c3d" ? std::string() : read_file_bytes(p);
      head = all.substr(0, std::min<std::size_t>(all.size(), 4096));
    }
    LabFormat k = lower_ext(p) == ".c3d" ? LabFormat::c3d : sniff_lab_format(p, head);
    if (k == LabFormat::unknown) {
      const std::string all = read_file_bytes(p);
      if (c3d::looks_like_c3d(as_bytes(all))) k = LabFormat::c3d;
    }
    kinds.push_back(k);
  }
  auto all_of = [&](std::initializer_list<LabFormat> ok) {
    return std::all_of(kinds.begin(), kinds.end(),
                       [&](LabFormat k) { return std::find(ok.begin(), ok.end(), k) != ok.end(); });
  };
  if (kinds.size() == 1 && kinds[0] == LabFormat::c3d) return load_c3d(files[0], options);
  if (all_of({LabFormat::qtm_3d, LabFormat::qtm_force})) return load_qtm(files, options);
  if (all_of({LabFormat::trc, LabFormat::mot}) && files.size() == 2) {
    return load_opensim(files, options);
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (kinds[i] == LabFormat::unknown || kinds[i] == LabFormat::csv) {
      throw InputError(files[i].string(), "not a C3D, QTM TSV, TRC or MOT file");
    }
  }
  throw InputError(files.front().string(),
                   "these files do not make one trial: give one .c3d, or one QTM 3D export with "
                   "its force exports, or one .trc with one .mot");
}

std::vector<fs::path> find_lab_files(const fs::path& dir) {
  std::vector<fs::path> c3ds, tsvs, opens;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file(ec)) continue;
    const std::string x = lower_ext(e.path());
    if (x == ".c3d") c3ds.push_back(e.path());
    if (x == ".tsv") tsvs.push_back(e.path());
    if (x == ".trc" || x == ".mot") opens.push_back(e.path());
  }
  for (auto* v : {&c3ds, &tsvs, &opens}) std::sort(v->begin(), v->end());
  if (!c3ds.empty()) return c3ds;
  if (!tsvs.empty()) return tsvs;
  return opens;
}

}  // namespace quadwalk
