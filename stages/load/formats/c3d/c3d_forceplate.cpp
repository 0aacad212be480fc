#include "stages/load/formats/c3d/c3d_forceplate.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"

namespace quadwalk::c3d {
namespace {

int channels_for_type(int type) {
  switch (type) {
    case 1:
    case 2:
    case 4:
      return 6;
    case 3:
      return 8;
    default:
      return 0;
  }
}

std::string lower_compact(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == ' ' || c == '.' || c == '*' || c == '-' || c == '\0') continue;
    out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  }
  return out;
}

// Factor from a moment channel's ANALOG:UNITS to N.mm; 0 if unknown.
double nmm_per_unit(const std::string& units) {
  const std::string u = lower_compact(units);
  if (u == "nmm" || u == "ntmm") return 1.0;
  if (u == "nm" || u == "ntm") return 1000.0;
  return 0.0;
}

}  // namespace

std::vector<PlateDescription> describe_plates(const C3dFile& f) {
  std::vector<PlateDescription> out;
  const Parameter* used_p = f.find("FORCE_PLATFORM", "USED");
  if (!used_p || used_p->values.empty()) return out;
  // USED is int16 by the guide, but byte or float are seen in the wild: the
  // numeric value is what counts, whatever the stored type.
  const long used = used_p->integer(0);
  if (used <= 0) return out;
  const Parameter* type_p = f.find("FORCE_PLATFORM", "TYPE");
  const Parameter* chan_p = f.find("FORCE_PLATFORM", "CHANNEL");
  if (!type_p || type_p->values.size() < static_cast<std::size_t>(used)) {
    throw InputError(f.file, "parameter FORCE_PLATFORM:TYPE has fewer than USED = " +
                                 std::to_string(used) + " values");
  }
  if (!chan_p || chan_p->values.empty() || chan_p->dims.empty()) {
    throw InputError(f.file, "parameter FORCE_PLATFORM:CHANNEL missing for " +
                                 std::to_string(used) + " plate(s)");
  }
  // CHANNEL is (rows, plates), rows 6 or 8 (8 when any plate is TYPE 3; the
  // rows a plate does not use are padded with 0).
  const auto rows = static_cast<std::size_t>(chan_p->dims[0]);
  const std::size_t nch = f.analog_labels.size();
  for (long i = 0; i < used; ++i) {
    PlateDescription d;
    const std::string who = "plate " + std::to_string(i + 1);
    d.type = static_cast<int>(type_p->integer(static_cast<std::size_t>(i)));
    const int need = channels_for_type(d.type);
    if (need == 0) {
      d.problem = who + ": FORCE_PLATFORM:TYPE " + std::to_string(d.type) +
                  " is not supported (types 1, 2, 3, 4 are)";
      out.push_back(std::move(d));
      continue;
    }
    if (rows < static_cast<std::size_t>(need) ||
        chan_p->values.size() < rows * static_cast<std::size_t>(i + 1)) {
      d.problem = who + " (TYPE " + std::to_string(d.type) + ") needs " + std::to_string(need) +
                  " channels but FORCE_PLATFORM:CHANNEL has " + std::to_string(rows) +
                  " rows and " + std::to_string(chan_p->values.size()) + " values";
      out.push_back(std::move(d));
      continue;
    }
    for (int k = 0; k < need; ++k) {
      const long c =
          chan_p->integer(rows * static_cast<std::size_t>(i) + static_cast<std::size_t>(k));
      if (c < 1 || static_cast<std::size_t>(c) > nch) {
        d.problem = who + ": FORCE_PLATFORM:CHANNEL(" + std::to_string(k + 1) + "," +
                    std::to_string(i + 1) + ") = " + std::to_string(c) +
                    " is not an analog channel (1.." + std::to_string(nch) + ")";
        d.channels.clear();
        break;
      }
      d.channels.push_back(static_cast<int>(c));
    }
    out.push_back(std::move(d));
  }
  return out;
}

std::optional<BaselineRows> zero_baseline(const C3dFile& f, const ForcePlateParams& params,
                                          std::vector<std::string>& warnings) {
  // Baseline frames: 1-based indices into the stored frames; 0 means 1; [0, 0] none.
  long z0 = 0, z1 = 0;
  if (const Parameter* zp = f.find("FORCE_PLATFORM", "ZERO"); zp && zp->values.size() >= 2) {
    z0 = zp->integer(0, true);
    z1 = zp->integer(1, true);
  }
  // [0, 0] and [n, 0] are the writers' "no baseline" (Vicon writes [1, 0]).
  if (!params.zero_baseline || z1 == 0) return std::nullopt;
  z0 = std::max(z0, 1L);
  z1 = std::min(z1, f.frames());
  if (z1 < z0) {
    warnings.push_back("FORCE_PLATFORM:ZERO does not lie within the " + std::to_string(f.frames()) +
                       " stored frames; no baseline subtracted");
    return std::nullopt;
  }
  const long spf = f.samples_per_frame;
  return BaselineRows{(z0 - 1) * spf, (z1 - z0 + 1) * spf};
}

bool baseline_usable(const Eigen::MatrixXd& local_force_N, const BaselineRows& window,
                     const ForcePlateParams& params, const std::string& who,
                     std::vector<std::string>& warnings) {
  const Eigen::VectorXd fz = local_force_N.col(2);
  const Eigen::VectorXd w = fz.segment(window.first, window.count);
  const double mean = w.mean();
  const double sd = std::sqrt((w.array() - mean).square().mean());
  const std::vector<bool> filler = constant_runs(local_force_N);
  double level = 0.0;  // the trial's loaded level, against the window
  for (Eigen::Index i = 0; i < fz.size(); ++i) {
    if (!filler[static_cast<std::size_t>(i)] && std::isfinite(fz(i))) {
      level = std::max(level, std::fabs(fz(i) - mean));
    }
  }
  const double unloaded_N = std::max(0.5 * level, params.cop_min_fz_N);
  const double quiet_N = std::max(0.05 * level, 0.5 * params.cop_min_fz_N);
  std::string why;
  if (!std::isfinite(mean) || std::fabs(mean) > unloaded_N) {
    why = "the plate is loaded there (mean force along its normal " + message_number(mean) +
          " N, more than " + message_number(unloaded_N) +
          " N from zero, while the trial departs from that level by at most " +
          message_number(level) + " N)";
  } else if (sd > quiet_N) {
    why = "the plate is not quiet there (standard deviation " + message_number(sd) +
          " N, more than " + message_number(quiet_N) + " N)";
  }
  if (why.empty()) return true;
  warnings.push_back(who + ": FORCE_PLATFORM:ZERO frames are no baseline: " + why +
                     "; no baseline subtracted and the stored sign kept");
  return false;
}

Eigen::MatrixXd plate_channels(const C3dFile& f, const PlateDescription& d,
                               const std::optional<BaselineRows>& baseline) {
  const auto nc = static_cast<Eigen::Index>(d.channels.size());
  Eigen::MatrixXd ch(f.analog.rows(), nc);
  for (Eigen::Index k = 0; k < nc; ++k) {
    ch.col(k) = f.analog.col(d.channels[static_cast<std::size_t>(k)] - 1);
    if (baseline) ch.col(k).array() -= ch.col(k).segment(baseline->first, baseline->count).mean();
  }
  return ch;
}

double mm_per_point_unit(const C3dFile& f) {
  const double mm = metres_per_unit(f.point_units) * 1000.0;
  if (mm == 0.0) {
    throw InputError(f.file, "POINT:UNITS '" + f.point_units +
                                 "' is not a length unit this reader knows (mm, cm, m)");
  }
  return mm;
}

Eigen::Matrix<double, 3, 4> plate_corners_mm(const C3dFile& f, std::size_t ip,
                                             const std::string& who) {
  // Corners (3, 4, USED) in POINT:UNITS, lab axes.
  const Parameter* corners_p = f.find("FORCE_PLATFORM", "CORNERS");
  if (!corners_p || corners_p->values.size() < 12 * (ip + 1)) {
    throw InputError(f.file, who + ": FORCE_PLATFORM:CORNERS missing or too short");
  }
  const double mm = mm_per_point_unit(f);
  Eigen::Matrix<double, 3, 4> c;
  for (std::size_t k = 0; k < 4; ++k) {
    for (std::size_t a = 0; a < 3; ++a) {
      c(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(k)) =
          corners_p->values[12 * ip + 3 * k + a] * mm;
    }
  }
  return c;
}

PlateFrame plate_frame(const C3dFile& f, const Eigen::Matrix<double, 3, 4>& corners_mm,
                       const std::string& who, std::vector<std::string>& warnings) {
  std::optional<PlateFrame> frame = plate_frame_from_corners(corners_mm);
  if (!frame) throw InputError(f.file, who + ": FORCE_PLATFORM:CORNERS are degenerate");
  frame->centre *= 1e-3;
  // A normal off every lab axis is a tilted plate; a normal along x or y is the y-up (or x-up)
  // laboratory that resolve_lab_up detects and says.
  const Eigen::Vector3d ez = frame->plate_to_lab.col(2);
  if (ez.cwiseAbs().maxCoeff() < 0.9) {
    warnings.push_back(who + ": its normal (" + message_number(ez.x()) + ", " +
                       message_number(ez.y()) + ", " + message_number(ez.z()) +
                       ") is along no lab axis (a tilted plate)");
  }
  (void)f;
  return *frame;
}

Eigen::Vector3d plate_origin(const C3dFile& f, std::size_t ip, int type, const std::string& who,
                             std::vector<std::string>& warnings) {
  const Parameter* origin_p = f.find("FORCE_PLATFORM", "ORIGIN");
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  if (origin_p && origin_p->values.size() >= 3 * (ip + 1)) {
    for (std::size_t a = 0; a < 3; ++a) {
      o(static_cast<Eigen::Index>(a)) = origin_p->values[3 * ip + a];
    }
  } else {
    warnings.push_back(who + ": FORCE_PLATFORM:ORIGIN missing; taken as (0, 0, 0)");
  }
  // ORIGIN runs from the plate origin (below the surface) to the surface
  // centre, in plate axes whose z points down: its z must be negative. A
  // positive z is the Vicon habit of storing the opposite vector.
  if (o.z() > 0.0) {
    if (type == 3) {
      o.z() = -o.z();  // Kistler: x, y are sensor spacings a, b; only az0 is a direction
    } else {
      o = -o;
    }
    warnings.push_back(who + ": FORCE_PLATFORM:ORIGIN z is positive (" + message_number(-o.z()) +
                       "); taken as the opposite vector (" + message_number(o.x()) + ", " +
                       message_number(o.y()) + ", " + message_number(o.z()) + ")");
  }
  return o;
}

std::optional<Eigen::Matrix<double, 6, 6>> plate_calibration(const C3dFile& f, std::size_t ip,
                                                             int type, const std::string& who,
                                                             std::vector<std::string>& warnings) {
  const Parameter* cal_p = f.find("FORCE_PLATFORM", "CAL_MATRIX");
  if (type == 4) {
    if (!cal_p || cal_p->values.size() < 36 * (ip + 1)) {
      throw InputError(f.file, who + ": FORCE_PLATFORM:CAL_MATRIX missing or too short");
    }
    bool by_row = false;
    if (const Parameter* ms = f.find("FORCE_PLATFORM", "MATRIX_STORE")) {
      const auto s = ms->strings();
      by_row = !s.empty() && (s[0] == "BYROW" || s[0] == "byrow" || s[0] == "ByRow");
    }
    // Stored with the first dimension fastest: element (row r, input j)
    // at r + 6 j (the guide's order, the "BYCOLUMN" of MATRIX_STORE).
    Eigen::Matrix<double, 6, 6> cal;
    for (int r = 0; r < 6; ++r) {
      for (int j = 0; j < 6; ++j) {
        const std::size_t idx =
            by_row ? static_cast<std::size_t>(6 * r + j) : static_cast<std::size_t>(r + 6 * j);
        cal(r, j) = cal_p->values[36 * ip + idx];
      }
    }
    if (cal.isZero(0.0)) {
      warnings.push_back(who +
                         ": FORCE_PLATFORM:CAL_MATRIX is all zeros; taken as the "
                         "identity (channels already calibrated)");
      cal.setIdentity();
    }
    return cal;
  }
  if (type == 2 && cal_p && cal_p->values.size() >= 36 * (ip + 1)) {
    bool nonzero = false;
    for (std::size_t k = 0; k < 36; ++k) nonzero = nonzero || cal_p->values[36 * ip + k] != 0.0;
    warnings.push_back(who + ": FORCE_PLATFORM:CAL_MATRIX present (" +
                       std::string(nonzero ? "non-zero" : "all zeros") +
                       ") but ignored: a TYPE-2 plate's channels are calibrated by "
                       "ANALOG:SCALE");
  }
  return std::nullopt;
}

PlateWrench plate_wrench(const C3dFile& f, const PlateDescription& d, const Eigen::MatrixXd& ch,
                         const Eigen::Vector3d& origin_mm,
                         const std::optional<Eigen::Matrix<double, 6, 6>>& cal,
                         const std::string& who, std::vector<std::string>& warnings) {
  const Eigen::Index n = ch.rows();
  auto moment_factor = [&](int k) {
    const std::string& u =
        f.analog_units[static_cast<std::size_t>(d.channels[static_cast<std::size_t>(k)] - 1)];
    const double m = nmm_per_unit(u);
    if (m == 0.0) {
      warnings.push_back(who + ": moment channel units '" + u + "' not recognised; taken as N.mm");
      return 1.0;
    }
    return m;
  };
  PlateWrench w;
  w.force_N.resize(n, 3);
  w.moment_Nmm.resize(n, 3);
  if (d.type == 2 || d.type == 4) {
    const Eigen::MatrixXd fm = cal ? Eigen::MatrixXd(ch * cal->transpose()) : ch;
    const double mf[3] = {moment_factor(3), moment_factor(4), moment_factor(5)};
    for (int a = 0; a < 3; ++a) {
      w.force_N.col(a) = fm.col(a);
      w.moment_Nmm.col(a) = fm.col(3 + a) * mf[a];
    }
  } else if (d.type == 3) {
    // Kistler: fx12, fx34, fy14, fy23, fz1, fz2, fz3, fz4; a, b = ORIGIN x, y.
    const double a = std::fabs(origin_mm.x()), b = std::fabs(origin_mm.y());
    for (Eigen::Index i = 0; i < n; ++i) {
      const double fx12 = ch(i, 0), fx34 = ch(i, 1), fy14 = ch(i, 2), fy23 = ch(i, 3);
      const double fz1 = ch(i, 4), fz2 = ch(i, 5), fz3 = ch(i, 6), fz4 = ch(i, 7);
      w.force_N(i, 0) = fx12 + fx34;
      w.force_N(i, 1) = fy14 + fy23;
      w.force_N(i, 2) = fz1 + fz2 + fz3 + fz4;
      w.moment_Nmm(i, 0) = b * (fz1 + fz2 - fz3 - fz4);
      w.moment_Nmm(i, 1) = a * (-fz1 + fz2 + fz3 - fz4);
      w.moment_Nmm(i, 2) = b * (-fx12 + fx34) + a * (fy14 - fy23);
    }
  } else {  // type 1: FX, FY, FZ, PX, PY, MZ (free moment)
    const double lf = [&] {
      const std::string& u = f.analog_units[static_cast<std::size_t>(d.channels[3] - 1)];
      const double m = metres_per_unit(u);
      return m > 0.0 ? m * 1000.0 : mm_per_point_unit(f);
    }();
    const double mf = moment_factor(5);
    w.cop_mm.resize(n, 2);
    for (int a = 0; a < 3; ++a) w.force_N.col(a) = ch.col(a);
    w.cop_mm.col(0) = ch.col(3) * lf;
    w.cop_mm.col(1) = ch.col(4) * lf;
    w.moment_Nmm.setZero();
    w.moment_Nmm.col(2) = ch.col(5) * mf;
  }
  return w;
}

void plate_cop(PlateResult& pr, const PlateWrench& w, const Eigen::Vector3d& surface_offset_mm,
               double sign, const ForcePlateParams& params, const Eigen::Vector3d& up) {
  const Eigen::Index n = w.force_N.rows();
  pr.cop_m.resize(n, 3);
  pr.free_moment_Nm = Eigen::VectorXd::Zero(n);
  const bool cop_given = w.cop_mm.size() > 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double fx = w.force_N(i, 0), fy = w.force_N(i, 1), fz = w.force_N(i, 2);
    if (!cop_defined(fz, params)) {
      pr.cop_m.row(i).setConstant(kNaN);
      continue;
    }
    double px, py;  // point of application on the surface, plate axes, mm from the plate origin
    double tz;
    if (cop_given) {
      px = w.cop_mm(i, 0) + surface_offset_mm.x();
      py = w.cop_mm(i, 1) + surface_offset_mm.y();
      tz = w.moment_Nmm(i, 2);
    } else {
      // M = P x F + (0, 0, Tz) with P = (px, py, oz) on the surface.
      const double mx = w.moment_Nmm(i, 0), my = w.moment_Nmm(i, 1), mz = w.moment_Nmm(i, 2);
      const double oz = surface_offset_mm.z();
      px = (oz * fx - my) / fz;
      py = (mx + oz * fy) / fz;
      tz = mz - px * fy + py * fx;
    }
    const Eigen::Vector3d rel(px - surface_offset_mm.x(), py - surface_offset_mm.y(), 0.0);
    pr.cop_m.row(i) = (pr.centre_m + pr.plate_to_lab * rel * 1e-3).transpose();
    // The free moment on the animal about the vertical, in N.m.
    pr.free_moment_Nm(i) = sign * tz * 1e-3 * pr.plate_to_lab.col(2).dot(up);
  }
}

LabUp file_lab_up(const C3dFile& f, const std::vector<PlateDescription>& descs,
                  const ForcePlateParams& params, std::vector<std::string>& warnings) {
  if (params.lab_up != LabUp::automatic) return params.lab_up;
  std::vector<Eigen::Vector3d> normals, centres_mm;
  std::vector<std::string> ignored;
  for (std::size_t ip = 0; ip < descs.size(); ++ip) {
    try {
      const PlateFrame fr = plate_frame(f, plate_corners_mm(f, ip, "plate"), "plate", ignored);
      normals.push_back(fr.plate_to_lab.col(2));
      centres_mm.push_back(fr.centre * 1e3);
    } catch (const InputError&) {
      // Its corners are reported with the plate itself.
    }
  }
  std::vector<Eigen::MatrixXd> markers_mm;
  const double mm = metres_per_unit(f.point_units) * 1e3;
  for (const auto& p : f.points) markers_mm.push_back(p * mm);
  return resolve_lab_up(params, normals, centres_mm, markers_mm, warnings);
}

namespace {

// A writer's zero-filled tail (sample21.c3d: every channel stored as raw 0, which decodes to a
// large constant through OFFSET) is no measurement: runs of at least kConstantRun samples in
// which every channel of the plate holds its decoded raw 0, where that is not 0 N, become
// missing (NaN), with a warning.
void mask_filler(Eigen::MatrixXd& force_N, PlateWrench& w, const C3dFile& f,
                 const PlateDescription& d, const Eigen::Vector3d& up, const std::string& who,
                 std::vector<std::string>& warnings) {
  const Eigen::Index n = force_N.rows();
  bool nonzero = false;
  std::vector<double> raw0;
  for (int c : d.channels) {
    const auto k = static_cast<std::size_t>(c - 1);
    raw0.push_back(-f.analog_offset[k] * f.analog_scale[k] * f.analog_gen_scale);
    nonzero = nonzero || raw0.back() != 0.0;
  }
  if (!nonzero) return;
  auto at_raw0 = [&](Eigen::Index i) {
    for (std::size_t k = 0; k < d.channels.size(); ++k) {
      if (f.analog(i, d.channels[k] - 1) != raw0[k]) return false;
    }
    return true;
  };
  Eigen::Index count = 0, first = -1;
  double value = 0.0;
  for (Eigen::Index i = 0; i < n;) {
    Eigen::Index j = i;
    while (j < n && at_raw0(j)) ++j;
    if (j - i >= kConstantRun) {
      if (first < 0) first = i, value = force_N.row(i).dot(up.transpose());
      count += j - i;
      force_N.middleRows(i, j - i).setConstant(kNaN);
      w.force_N.middleRows(i, j - i).setConstant(kNaN);
    }
    i = std::max(j, i + 1);
  }
  if (count == 0) return;
  const long spf = std::max(f.samples_per_frame, 1);
  warnings.push_back(who + ": " + std::to_string(count) + " analog samples from frame " +
                     std::to_string(f.first_frame + first / spf) +
                     " on hold every channel's raw 0 (" + message_number(value) +
                     " N along the vertical): a writer's filler, not a measurement; set missing");
}

// One plate through the steps; InputError for parameters it cannot use.
PlateResult one_plate(const C3dFile& f, std::size_t ip, const PlateDescription& desc,
                      const std::optional<BaselineRows>& window, const Eigen::Vector3d& up,
                      const ForcePlateParams& params, std::vector<std::string>& warnings) {
  const std::string who =
      "plate " + std::to_string(ip + 1) + " (TYPE " + std::to_string(desc.type) + ")";
  PlateResult pr;
  pr.desc = desc;
  const int type = pr.desc.type;
  const double mm = mm_per_point_unit(f);
  const PlateFrame frame = plate_frame(f, plate_corners_mm(f, ip, who), who, warnings);
  pr.plate_to_lab = frame.plate_to_lab;
  pr.centre_m = frame.centre;
  pr.origin = plate_origin(f, ip, type, who, warnings);
  const Eigen::Vector3d o_mm = pr.origin * mm;
  const auto cal = plate_calibration(f, ip, type, who, warnings);
  // The outputs as stored decide whether the ZERO window is a baseline for this plate.
  PlateWrench w =
      plate_wrench(f, pr.desc, plate_channels(f, pr.desc, std::nullopt), o_mm, cal, who, warnings);
  if (window && baseline_usable(w.force_N, *window, params, who, warnings)) {
    w = plate_wrench(f, pr.desc, plate_channels(f, pr.desc, window), o_mm, cal, who, warnings);
    pr.baseline_subtracted = true;
  }
  // Plate origin -> surface centre (TYPE 3: x, y of ORIGIN are the sensor spacings).
  const Eigen::Vector3d surface_offset = type == 3 ? Eigen::Vector3d(0.0, 0.0, o_mm.z()) : o_mm;

  // The stored outputs in plate axes are the force on the subject (the ground reaction): every
  // system we read stores a loaded plate with its z output opposite to the plate's downward z
  // axis. Where the plate's zero is known (a baseline subtracted, or ZERO saying the data need
  // none), a plate storing the opposite sign is caught by the physics: the ground pushes up,
  // along the lab's vertical, judged on loaded, varying samples.
  pr.force_N = w.force_N * pr.plate_to_lab.transpose();
  double sign = 1.0;
  const bool zero_known = pr.baseline_subtracted || !window;
  if (zero_known && params.zero_baseline && points_down_when_loaded(pr.force_N, params, up)) {
    warnings.push_back(who +
                       ": its force along the lab's vertical points down when loaded; its "
                       "outputs are taken as the force on the plate and negated");
    pr.force_N = -pr.force_N;
    sign = -1.0;
    pr.negated = true;
  }
  mask_filler(pr.force_N, w, f, pr.desc, up, who, warnings);
  plate_cop(pr, w, surface_offset, sign, params, up);
  pr.local_force_N = std::move(w.force_N);
  pr.local_moment_Nmm = std::move(w.moment_Nmm);
  return pr;
}

}  // namespace

PlateForces compute_plate_forces(const C3dFile& f, const ForcePlateParams& params) {
  PlateForces out;
  out.rate_hz = f.analog_rate_hz;
  out.t0_s = f.point_rate_hz > 0 ? static_cast<double>(f.first_frame - 1) / f.point_rate_hz : 0.0;
  out.total_N = Eigen::MatrixXd::Zero(f.analog.rows(), 3);
  const std::vector<PlateDescription> descs = describe_plates(f);
  if (descs.empty()) return out;
  mm_per_point_unit(f);  // a unit that is no length is the file's fault, before any plate's
  const std::optional<BaselineRows> window = zero_baseline(f, params, out.warnings);
  out.lab_up = file_lab_up(f, descs, params, out.warnings);
  const Eigen::Vector3d up = up_vector(out.lab_up);

  for (std::size_t ip = 0; ip < descs.size(); ++ip) {
    PlateResult pr;
    if (descs[ip].problem.empty()) {
      try {
        pr = one_plate(f, ip, descs[ip], window, up, params, out.warnings);
      } catch (const InputError& e) {
        pr = PlateResult{};
        pr.problem = e.message();
      }
    } else {
      pr.problem = descs[ip].problem;
    }
    if (!pr.usable()) {
      pr.desc = descs[ip];
      out.plates.push_back(std::move(pr));
      continue;
    }
    out.total_N += pr.force_N;
    out.plates.push_back(std::move(pr));
  }
  // One line per distinct finding (a unit warning would otherwise repeat per channel).
  std::vector<std::string> unique;
  for (auto& w : out.warnings) {
    if (std::find(unique.begin(), unique.end(), w) == unique.end()) unique.push_back(std::move(w));
  }
  out.warnings = std::move(unique);
  return out;
}

}  // namespace quadwalk::c3d
