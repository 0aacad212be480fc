#include "stages/model/linkage.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"

namespace quadwalk::model {

namespace {

Eigen::Vector2d unit(double a) {
  return {std::sin(a), std::cos(a)};
}  // from vertical

// The message is a literal, turned into a string only when the check fails: eval_linkage runs
// thousands of times per matched run, and a std::string parameter would build (and, past the
// small-string size, allocate) each message on every call.
void require(bool ok, const char* what) {
  if (!ok) throw NumericsError("model", what);
}

}  // namespace

std::vector<std::string> Morphology::validate() const {
  std::vector<std::string> out;
  auto positive = [&](double v, const char* name) {
    if (!(v > 0.0 && std::isfinite(v))) {
      out.push_back(std::string(name) + " must be positive (got " + std::to_string(v) + ").");
    }
  };
  positive(hindlimb_m, "hindlimb_m");
  positive(forelimb_m, "forelimb_m");
  positive(back_m, "back_m");
  positive(mass_kg, "mass_kg");
  if (!(p > 0.0 && p < 1.0)) {
    out.push_back("p (COM fraction from hip to shoulder) must be in (0, 1) (got " +
                  std::to_string(p) + ").");
  }
  return out;
}

double body_inertia_kgm2(const Morphology& m) {
  return m.mass_kg * m.back_m * m.back_m * m.p * (1.0 - m.p) / 3.0;
}

namespace {

// The closure's arithmetic, once for every lane type: T is double (one angle) or Lanes (four
// angles, whose independent square roots and divisions then overlap instead of each waiting on
// the one before; Eigen computes each lane with the scalar's operations in the scalar's order,
// so every lane is bit for bit the one-angle result). sin_t, cos_t: of theta.
using Lanes = Eigen::Array<double, 4, 1>;

template <class T>
struct Closed {
  T dphi, hip_x, hip_z, shoulder_x, shoulder_z, com_x, com_z, dcom_x, dcom_z, d2com_x, d2com_z,
      dbeta, d2beta;
};

bool all_of(bool b) {
  return b;
}
bool all_of(const Eigen::Array<bool, 4, 1>& b) {
  return b.all();
}

// What the first failing check of the closure says, nullptr when every lane closes.
template <class T>
const char* close_linkage(const Morphology& m, double hind_foot_m, double fore_foot_m,
                          const T& sin_t, const T& cos_t, Closed<T>& s) {
  using std::abs;
  using std::sqrt;
  const double Lh = m.hindlimb_m, Lf = m.forelimb_m, B = m.back_m;
  // uh = u(theta) = (sin, cos); H = hind foot + Lh uh; H1 = Lh du(theta) = Lh (cos, -sin);
  // H2 = -Lh uh.
  const T Hx = hind_foot_m + Lh * sin_t, Hz = Lh * cos_t;
  const T H1x = Lh * cos_t, H1z = -Lh * sin_t;
  const T H2x = -Lh * sin_t, H2z = -Lh * cos_t;

  // Fore angle: |F + Lf u(phi) - H| = B with w = H - F = |w| u(alpha) gives
  // cos(phi - alpha) = c = (Lf^2 + |w|^2 - B^2) / (2 Lf |w|); the shoulder ahead of the hip is
  // the root phi = alpha + acos(c). Its direction u(phi) is u(alpha) = w / |w| turned by that
  // angle, whose cosine is c and sine sqrt((1 - c)(1 + c)): no angle is needed.
  const T wx = Hx - fore_foot_m, wz = Hz;
  const T wn = sqrt(wx * wx + wz * wz);
  if (!all_of(wn > 1e-12)) return "linkage degenerate: hip over the fore foot";
  const T c = (Lf * Lf + wn * wn - B * B) / (2.0 * Lf * wn);
  if (!all_of(abs(c) <= 1.0)) {
    return "the 4-bar linkage cannot close (legs, back and foot spacing incompatible)";
  }
  const T sn = sqrt((1.0 - c) * (1.0 + c));
  const T uax = wx / wn, uaz = wz / wn;  // (sin alpha, cos alpha)
  const T ux = uax * c + uaz * sn, uz = uaz * c - uax * sn;
  const T ufx = uz, ufz = -ux;  // du(phi)
  const T Sx = fore_foot_m + Lf * ux, Sz = Lf * uz;
  const T dx = Sx - Hx, dz = Sz - Hz;

  // Implicit derivatives of |d|^2 = B^2: d . d' = 0 and d' . d' + d . d'' = 0.
  const T den = Lf * (dx * ufx + dz * ufz);
  if (!all_of(abs(den) > 1e-12 * Lf * B)) return "the 4-bar linkage is at a toggle point";
  const T phi1 = (dx * H1x + dz * H1z) / den;
  const T d1x = Lf * ufx * phi1 - H1x, d1z = Lf * ufz * phi1 - H1z;
  const T phi2 =
      (-(d1x * d1x + d1z * d1z) + Lf * phi1 * phi1 * (dx * ux + dz * uz) + (dx * H2x + dz * H2z)) /
      den;
  const T d2x = Lf * (ufx * phi2 - ux * phi1 * phi1) - H2x;
  const T d2z = Lf * (ufz * phi2 - uz * phi1 * phi1) - H2z;

  s.dphi = phi1;
  s.hip_x = Hx;
  s.hip_z = Hz;
  s.shoulder_x = Sx;
  s.shoulder_z = Sz;
  s.com_x = Hx + m.p * dx;
  s.com_z = Hz + m.p * dz;
  s.dcom_x = H1x + m.p * d1x;
  s.dcom_z = H1z + m.p * d1z;
  s.d2com_x = H2x + m.p * d2x;
  s.d2com_z = H2z + m.p * d2z;
  const T B2 = dx * dx + dz * dz;
  s.dbeta = (dx * d1z - dz * d1x) / B2;
  s.d2beta = (dx * d2z - dz * d2x) / B2;
  return nullptr;
}

template <class T>
LinkageState state_of(const Closed<T>& c, int l, double theta_rad, double fore_foot_m) {
  auto at = [l](const T& v) {
    if constexpr (std::is_same_v<T, double>) {
      return v;
    } else {
      return v[l];
    }
  };
  LinkageState s;
  s.theta_rad = theta_rad;
  s.fore_foot_m = fore_foot_m;
  s.dphi = at(c.dphi);
  s.hip_m = {at(c.hip_x), at(c.hip_z)};
  s.shoulder_m = {at(c.shoulder_x), at(c.shoulder_z)};
  s.com_m = {at(c.com_x), at(c.com_z)};
  s.dcom = {at(c.dcom_x), at(c.dcom_z)};
  s.d2com = {at(c.d2com_x), at(c.d2com_z)};
  s.dbeta = at(c.dbeta);
  s.d2beta = at(c.d2beta);
  return s;
}

}  // namespace

LinkageState eval_linkage(const Morphology& m, double hind_foot_m, double fore_foot_m,
                          double theta_rad) {
  Closed<double> c;
  if (const char* what =
          close_linkage(m, hind_foot_m, fore_foot_m, std::sin(theta_rad), std::cos(theta_rad), c)) {
    throw NumericsError("model", what);
  }
  return state_of(c, 0, theta_rad, fore_foot_m);
}

void eval_linkage(const Morphology& m, double hind_foot_m, double fore_foot_m,
                  std::span<const double> theta_rad, std::vector<LinkageState>& out) {
  out.clear();
  out.reserve(theta_rad.size());
  const std::size_t n = theta_rad.size();
  for (std::size_t i = 0; i < n; i += 4) {
    // The last group repeats its last angle in the lanes past the end.
    Lanes s, co;
    for (std::size_t l = 0; l < 4; ++l) {
      const double th = theta_rad[std::min(i + l, n - 1)];
      s[static_cast<Eigen::Index>(l)] = std::sin(th);
      co[static_cast<Eigen::Index>(l)] = std::cos(th);
    }
    Closed<Lanes> c;
    if (close_linkage(m, hind_foot_m, fore_foot_m, s, co, c) != nullptr) {
      // Some lane does not close: angle by angle, so the error is the one-angle form's.
      for (std::size_t l = i; l < std::min(i + 4, n); ++l) {
        out.push_back(eval_linkage(m, hind_foot_m, fore_foot_m, theta_rad[l]));
      }
      continue;
    }
    for (std::size_t l = i; l < std::min(i + 4, n); ++l) {
      out.push_back(state_of(c, static_cast<int>(l - i), theta_rad[l], fore_foot_m));
    }
  }
}

double LinkageState::phi_rad() const {
  return std::atan2(shoulder_m.x() - fore_foot_m, shoulder_m.y());
}

double LinkageState::beta_rad() const {
  const Eigen::Vector2d d = shoulder_m - hip_m;
  return std::atan2(d.y(), d.x());
}

StepGeometry step_geometry(const Morphology& m, double theta_hind_rad, double phase_pct) {
  const double Lh = m.hindlimb_m, Lf = m.forelimb_m, B = m.back_m;
  require(theta_hind_rad > 0.0 && theta_hind_rad < 0.5 * pi, "theta_hind must be in (0, 90) deg");
  require(std::isfinite(phase_pct), "phase must be finite");
  StepGeometry g;
  g.theta_hind_rad = theta_hind_rad;
  // The back is rigid and the gait periodic, so hip and shoulder advance the same step
  // S = 2 L_hind sin(theta_hind) per step; a fore leg sweeping equal angles either side of
  // the vertical then needs L_fore sin(theta_fore) = L_hind sin(theta_hind).
  g.step_m = 2.0 * Lh * std::sin(theta_hind_rad);
  const double sf = Lh * std::sin(theta_hind_rad) / Lf;
  require(sf < 1.0, "the fore leg is too short to make the hind leg's step");
  g.theta_fore_rad = std::asin(sf);

  // Eq. 3 in this file's sign convention: phi_geom = (theta_fore - theta_star) / (4 theta_fore),
  // i.e. the fore leg still has 4 phi_geom theta_fore to sweep at hind contact.
  double ph = std::fmod(phase_pct, 50.0);
  if (ph < 0) ph += 50.0;
  if (ph >= 50.0) ph -= 50.0;
  g.phase_geom_pct = ph;
  const double tf = g.theta_fore_rad;
  g.theta_fore_star_rad = tf * (1.0 - 4.0 * ph / 100.0);

  // Foot gap from the closed linkage at hind contact.
  const Eigen::Vector2d H0(-Lh * std::sin(theta_hind_rad), Lh * std::cos(theta_hind_rad));
  const double Sz = Lf * std::cos(g.theta_fore_star_rad);
  const double dz = Sz - H0.y();
  require(std::abs(dz) < B, "the back is too short for these leg lengths and angles");
  const double Sx = H0.x() + std::sqrt(B * B - dz * dz);
  g.foot_gap_m = Sx - Lf * std::sin(g.theta_fore_star_rad);

  // Hind angle at fore contact: the shoulder is then at Sc = (D + Lf sin tf, Lf cos tf) and the
  // hip on the hind leg's circle, B behind it: cos(theta - sigma) = (Lh^2 + |Sc|^2 - B^2) /
  // (2 Lh |Sc|) with Sc = |Sc| u(sigma); the hip behind the shoulder is theta = sigma - acos(.).
  if (ph == 0.0) {
    g.theta_contact_rad = -theta_hind_rad;  // the fore foot lands with the hind foot
  } else {
    const Eigen::Vector2d Sc = Eigen::Vector2d(g.foot_gap_m, 0.0) + Lf * unit(tf);
    const double sn = Sc.norm();
    const double c = (Lh * Lh + sn * sn - B * B) / (2.0 * Lh * sn);
    require(std::abs(c) <= 1.0, "the 4-bar linkage cannot close at fore-foot contact");
    const double th = std::atan2(Sc.x(), Sc.y()) - std::acos(c);
    require(th >= -theta_hind_rad - 1e-9 && th <= theta_hind_rad + 1e-9,
            "fore-foot contact falls outside the hind stance");
    g.theta_contact_rad = std::min(std::max(th, -theta_hind_rad), theta_hind_rad);
  }
  return g;
}

}  // namespace quadwalk::model
