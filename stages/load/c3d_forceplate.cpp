#include "stages/load/c3d_forceplate.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "stages/common/errors.hpp"

namespace quadwalk::c3d {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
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
    d.type = static_cast<int>(type_p->integer(static_cast<std::size_t>(i)));
    const int need = channels_for_type(d.type);
    if (need == 0) {
      throw InputError(f.file, "plate " + std::to_string(i + 1) + ": FORCE_PLATFORM:TYPE " +
                                   std::to_string(d.type) +
                                   " is not supported (types 1, 2, 3, 4 are)");
    }
    if (rows < static_cast<std::size_t>(need) ||
        chan_p->values.size() < rows * static_cast<std::size_t>(i + 1)) {
      throw InputError(f.file, "plate " + std::to_string(i + 1) + " (TYPE " +
                                   std::to_string(d.type) + ") needs " + std::to_string(need) +
                                   " channels but FORCE_PLATFORM:CHANNEL has " +
                                   std::to_string(rows) + " rows and " +
                                   std::to_string(chan_p->values.size()) + " values");
    }
    for (int k = 0; k < need; ++k) {
      const long c =
          chan_p->integer(rows * static_cast<std::size_t>(i) + static_cast<std::size_t>(k));
      if (c < 1 || static_cast<std::size_t>(c) > nch) {
        throw InputError(f.file, "plate " + std::to_string(i + 1) + ": FORCE_PLATFORM:CHANNEL(" +
                                     std::to_string(k + 1) + "," + std::to_string(i + 1) +
                                     ") = " + std::to_string(c) + " is not an analog channel (1.." +
                                     std::to_string(nch) + ")");
      }
      d.channels.push_back(static_cast<int>(c));
    }
    out.push_back(std::move(d));
  }
  return out;
}

PlateForces compute_plate_forces(const C3dFile& f, const ForcePlateParams& params) {
  PlateForces out;
  out.rate_hz = f.analog_rate_hz;
  out.t0_s = f.point_rate_hz > 0 ? static_cast<double>(f.first_frame - 1) / f.point_rate_hz : 0.0;
  const Eigen::Index n = f.analog.rows();
  out.total_N = Eigen::MatrixXd::Zero(n, 3);
  const std::vector<PlateDescription> descs = describe_plates(f);
  if (descs.empty()) return out;

  const double mm_per_point_unit = metres_per_unit(f.point_units) * 1000.0;
  if (mm_per_point_unit == 0.0) {
    throw InputError(f.file, "POINT:UNITS '" + f.point_units +
                                 "' is not a length unit this reader knows (mm, cm, m)");
  }
  const Parameter* corners_p = f.find("FORCE_PLATFORM", "CORNERS");
  const Parameter* origin_p = f.find("FORCE_PLATFORM", "ORIGIN");
  const Parameter* cal_p = f.find("FORCE_PLATFORM", "CAL_MATRIX");
  bool cal_by_row = false;
  if (const Parameter* ms = f.find("FORCE_PLATFORM", "MATRIX_STORE")) {
    const auto s = ms->strings();
    cal_by_row = !s.empty() && (s[0] == "BYROW" || s[0] == "byrow" || s[0] == "ByRow");
  }

  // Baseline frames: 1-based indices into the stored frames; 0 means 1; [0, 0] none.
  long z0 = 0, z1 = 0;
  if (const Parameter* zp = f.find("FORCE_PLATFORM", "ZERO"); zp && zp->values.size() >= 2) {
    z0 = zp->integer(0, true);
    z1 = zp->integer(1, true);
  }
  const bool want_zero = params.zero_baseline && !(z0 == 0 && z1 == 0);
  if (want_zero) {
    z0 = std::max(z0, 1L);
    z1 = std::min(z1, f.frames());
    if (z1 < z0) {
      out.warnings.push_back("FORCE_PLATFORM:ZERO does not lie within the " +
                             std::to_string(f.frames()) + " stored frames; no baseline subtracted");
    }
  }
  const bool do_zero = want_zero && z1 >= z0;
  const long spf = f.samples_per_frame;
  const Eigen::Index zb = do_zero ? (z0 - 1) * spf : 0;
  const Eigen::Index zn = do_zero ? (z1 - z0 + 1) * spf : 0;

  for (std::size_t ip = 0; ip < descs.size(); ++ip) {
    const std::string who =
        "plate " + std::to_string(ip + 1) + " (TYPE " + std::to_string(descs[ip].type) + ")";
    PlateResult pr;
    pr.desc = descs[ip];
    const int type = pr.desc.type;
    const auto nc = static_cast<Eigen::Index>(pr.desc.channels.size());

    // The plate's channels, in the channels' units, baseline removed.
    Eigen::MatrixXd ch(n, nc);
    for (Eigen::Index k = 0; k < nc; ++k) {
      ch.col(k) = f.analog.col(pr.desc.channels[static_cast<std::size_t>(k)] - 1);
      if (do_zero) ch.col(k).array() -= ch.col(k).segment(zb, zn).mean();
    }

    // Geometry: corners (3, 4, USED) in POINT:UNITS, lab axes.
    if (!corners_p || corners_p->values.size() < 12 * (ip + 1)) {
      throw InputError(f.file, who + ": FORCE_PLATFORM:CORNERS missing or too short");
    }
    Eigen::Matrix<double, 3, 4> c;
    for (int k = 0; k < 4; ++k) {
      for (int a = 0; a < 3; ++a) {
        c(a, k) =
            corners_p
                ->values[12 * ip + 3 * static_cast<std::size_t>(k) + static_cast<std::size_t>(a)] *
            mm_per_point_unit;
      }
    }
    // Corners 1..4 lie in the plate's +x+y, -x+y, -x-y, +x-y quadrants.
    Eigen::Vector3d ex = (c.col(0) - c.col(1)) + (c.col(3) - c.col(2));
    Eigen::Vector3d ey = (c.col(0) - c.col(3)) + (c.col(1) - c.col(2));
    if (ex.norm() < 1e-9 || ey.norm() < 1e-9) {
      throw InputError(f.file, who + ": FORCE_PLATFORM:CORNERS are degenerate");
    }
    ex.normalize();
    ey -= ey.dot(ex) * ex;  // corners measured with small errors: make the axes orthogonal
    ey.normalize();
    const Eigen::Vector3d ez = ex.cross(ey);
    pr.plate_to_lab.col(0) = ex;
    pr.plate_to_lab.col(1) = ey;
    pr.plate_to_lab.col(2) = ez;
    pr.centre_m = c.rowwise().mean() * 1e-3;
    if (std::fabs(ez.z()) < 0.9) {
      out.warnings.push_back(who + ": its normal is not along the lab z axis (" + fmt(ez.x()) +
                             ", " + fmt(ez.y()) + ", " + fmt(ez.z()) +
                             "); quadwalk expects z vertical");
    }

    Eigen::Vector3d o = Eigen::Vector3d::Zero();
    if (origin_p && origin_p->values.size() >= 3 * (ip + 1)) {
      for (int a = 0; a < 3; ++a) o(a) = origin_p->values[3 * ip + static_cast<std::size_t>(a)];
    } else {
      out.warnings.push_back(who + ": FORCE_PLATFORM:ORIGIN missing; taken as (0, 0, 0)");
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
      out.warnings.push_back(who + ": FORCE_PLATFORM:ORIGIN z is positive (" + fmt(-o.z()) +
                             "); taken as the opposite vector (" + fmt(o.x()) + ", " + fmt(o.y()) +
                             ", " + fmt(o.z()) + ")");
    }
    pr.origin = o;
    const Eigen::Vector3d o_mm = o * mm_per_point_unit;

    auto moment_factor = [&](int k) {
      const std::string& u = f.analog_units[static_cast<std::size_t>(
          pr.desc.channels[static_cast<std::size_t>(k)] - 1)];
      const double m = nmm_per_unit(u);
      if (m == 0.0) {
        out.warnings.push_back(who + ": moment channel units '" + u +
                               "' not recognised; taken as N.mm");
        return 1.0;
      }
      return m;
    };

    pr.local_force_N.resize(n, 3);
    pr.local_moment_Nmm.resize(n, 3);
    Eigen::MatrixXd cop_local;  // n x 2, plate axes, mm, relative to the plate origin
    bool cop_given = false;
    if (type == 2 || type == 4) {
      Eigen::MatrixXd w = ch;  // F, M in channel units
      if (type == 4) {
        if (!cal_p || cal_p->values.size() < 36 * (ip + 1)) {
          throw InputError(f.file, who + ": FORCE_PLATFORM:CAL_MATRIX missing or too short");
        }
        // Stored with the first dimension fastest: element (row r, input j)
        // at r + 6 j (the guide's order, the "BYCOLUMN" of MATRIX_STORE).
        Eigen::Matrix<double, 6, 6> cal;
        for (int r = 0; r < 6; ++r) {
          for (int j = 0; j < 6; ++j) {
            const std::size_t idx = cal_by_row ? static_cast<std::size_t>(6 * r + j)
                                               : static_cast<std::size_t>(r + 6 * j);
            cal(r, j) = cal_p->values[36 * ip + idx];
          }
        }
        if (cal.isZero(0.0)) {
          out.warnings.push_back(who +
                                 ": FORCE_PLATFORM:CAL_MATRIX is all zeros; taken as the "
                                 "identity (channels already calibrated)");
          cal.setIdentity();
        }
        w = ch * cal.transpose();
      } else if (cal_p && cal_p->values.size() >= 36 * (ip + 1)) {
        bool nonzero = false;
        for (std::size_t k = 0; k < 36; ++k) nonzero = nonzero || cal_p->values[36 * ip + k] != 0.0;
        out.warnings.push_back(who + ": FORCE_PLATFORM:CAL_MATRIX present (" +
                               std::string(nonzero ? "non-zero" : "all zeros") +
                               ") but ignored: a TYPE-2 plate's channels are calibrated by "
                               "ANALOG:SCALE");
      }
      const double mf[3] = {moment_factor(3), moment_factor(4), moment_factor(5)};
      for (int a = 0; a < 3; ++a) {
        pr.local_force_N.col(a) = w.col(a);
        pr.local_moment_Nmm.col(a) = w.col(3 + a) * mf[a];
      }
    } else if (type == 3) {
      // Kistler: fx12, fx34, fy14, fy23, fz1, fz2, fz3, fz4; a, b = ORIGIN x, y.
      const double a = std::fabs(o_mm.x()), b = std::fabs(o_mm.y());
      for (Eigen::Index i = 0; i < n; ++i) {
        const double fx12 = ch(i, 0), fx34 = ch(i, 1), fy14 = ch(i, 2), fy23 = ch(i, 3);
        const double fz1 = ch(i, 4), fz2 = ch(i, 5), fz3 = ch(i, 6), fz4 = ch(i, 7);
        pr.local_force_N(i, 0) = fx12 + fx34;
        pr.local_force_N(i, 1) = fy14 + fy23;
        pr.local_force_N(i, 2) = fz1 + fz2 + fz3 + fz4;
        pr.local_moment_Nmm(i, 0) = b * (fz1 + fz2 - fz3 - fz4);
        pr.local_moment_Nmm(i, 1) = a * (-fz1 + fz2 + fz3 - fz4);
        pr.local_moment_Nmm(i, 2) = b * (-fx12 + fx34) + a * (fy14 - fy23);
      }
    } else {  // type 1: FX, FY, FZ, PX, PY, MZ (free moment)
      const double lf = [&] {
        const std::string& u = f.analog_units[static_cast<std::size_t>(pr.desc.channels[3] - 1)];
        const double m = metres_per_unit(u);
        return m > 0.0 ? m * 1000.0 : mm_per_point_unit;
      }();
      const double mf = moment_factor(5);
      cop_local.resize(n, 2);
      for (int a = 0; a < 3; ++a) pr.local_force_N.col(a) = ch.col(a);
      cop_local.col(0) = ch.col(3) * lf;
      cop_local.col(1) = ch.col(4) * lf;
      pr.local_moment_Nmm.setZero();
      pr.local_moment_Nmm.col(2) = ch.col(5) * mf;
      cop_given = true;
    }
    const Eigen::Vector3d surface_offset =
        type == 3 ? Eigen::Vector3d(0.0, 0.0, o_mm.z()) : o_mm;  // plate origin -> surface centre

    // The stored outputs in plate axes are the force on the subject (the
    // ground reaction): every system we read stores a loaded plate with its
    // z output opposite to the plate's downward z axis. When the baseline has
    // been removed (unloaded = 0), a plate storing the opposite sign is caught
    // by the physics: the ground pushes up.
    pr.force_N = pr.local_force_N * pr.plate_to_lab.transpose();
    double sign = 1.0;
    if (do_zero) {
      double up = 0.0, down = 0.0;
      for (Eigen::Index i = 0; i < n; ++i) {
        const double fz = pr.force_N(i, 2);
        if (fz > params.cop_min_fz_N) up += fz;
        if (fz < -params.cop_min_fz_N) down -= fz;
      }
      if (down > up) {
        out.warnings.push_back(who +
                               ": its vertical force points down in lab axes when "
                               "loaded; its outputs are taken as the force on the plate "
                               "and negated");
        pr.force_N = -pr.force_N;
        sign = -1.0;
      }
    }

    pr.cop_m.resize(n, 3);
    pr.free_moment_Nm = Eigen::VectorXd::Zero(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double fx = pr.local_force_N(i, 0), fy = pr.local_force_N(i, 1),
                   fz = pr.local_force_N(i, 2);
      if (!(std::fabs(fz) >= params.cop_min_fz_N)) {
        pr.cop_m.row(i).setConstant(kNaN);
        continue;
      }
      double px, py;  // point of application on the surface, plate axes, mm from the plate origin
      double tz;
      if (cop_given) {
        px = cop_local(i, 0) + surface_offset.x();
        py = cop_local(i, 1) + surface_offset.y();
        tz = pr.local_moment_Nmm(i, 2);
      } else {
        // M = P x F + (0, 0, Tz) with P = (px, py, oz) on the surface.
        const double mx = pr.local_moment_Nmm(i, 0), my = pr.local_moment_Nmm(i, 1),
                     mz = pr.local_moment_Nmm(i, 2);
        const double oz = surface_offset.z();
        px = (oz * fx - my) / fz;
        py = (mx + oz * fy) / fz;
        tz = mz - px * fy + py * fx;
      }
      const Eigen::Vector3d rel(px - surface_offset.x(), py - surface_offset.y(), 0.0);
      pr.cop_m.row(i) = (pr.centre_m + pr.plate_to_lab * rel * 1e-3).transpose();
      // The free moment on the animal about the vertical, in N.m.
      pr.free_moment_Nm(i) = sign * tz * 1e-3 * pr.plate_to_lab(2, 2);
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
