#include "stages/model/linkage.hpp"

#include <cmath>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"

namespace quadwalk::model {

namespace {

Eigen::Vector2d unit(double a) {
  return {std::sin(a), std::cos(a)};
}  // from vertical

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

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

LinkageState eval_linkage(const Morphology& m, double hind_foot_m, double fore_foot_m,
                          double theta_rad) {
  const double Lh = m.hindlimb_m, Lf = m.forelimb_m, B = m.back_m;
  LinkageState s;
  s.theta_rad = theta_rad;
  s.fore_foot_m = fore_foot_m;
  const Eigen::Vector2d uh = unit(theta_rad);
  const Eigen::Vector2d H = Eigen::Vector2d(hind_foot_m, 0.0) + Lh * uh;
  const Eigen::Vector2d H1 = Lh * Eigen::Vector2d(uh.y(), -uh.x());  // Lh dunit(theta)
  const Eigen::Vector2d H2 = -Lh * uh;
  const Eigen::Vector2d F(fore_foot_m, 0.0);

  // Fore angle: |F + Lf u(phi) - H| = B with w = H - F = |w| u(alpha) gives
  // cos(phi - alpha) = c = (Lf^2 + |w|^2 - B^2) / (2 Lf |w|); the shoulder ahead of the hip is
  // the root phi = alpha + acos(c). Its direction u(phi) is u(alpha) = w / |w| turned by that
  // angle, whose cosine is c and sine sqrt((1 - c)(1 + c)): no angle is needed.
  const Eigen::Vector2d w = H - F;
  const double wn = w.norm();
  require(wn > 1e-12, "linkage degenerate: hip over the fore foot");
  const double c = (Lf * Lf + wn * wn - B * B) / (2.0 * Lf * wn);
  require(std::abs(c) <= 1.0,
          "the 4-bar linkage cannot close (legs, back and foot spacing incompatible)");
  const double sn = std::sqrt((1.0 - c) * (1.0 + c));
  const Eigen::Vector2d ua = w / wn;  // (sin alpha, cos alpha)
  const Eigen::Vector2d u(ua.x() * c + ua.y() * sn, ua.y() * c - ua.x() * sn);
  const Eigen::Vector2d uf(u.y(), -u.x());  // dunit(phi)
  const Eigen::Vector2d S = F + Lf * u;
  const Eigen::Vector2d d = S - H;

  // Implicit derivatives of |d|^2 = B^2: d . d' = 0 and d' . d' + d . d'' = 0.
  const double den = Lf * d.dot(uf);
  require(std::abs(den) > 1e-12 * Lf * B, "the 4-bar linkage is at a toggle point");
  const double phi1 = d.dot(H1) / den;
  const Eigen::Vector2d d1 = Lf * uf * phi1 - H1;
  const double phi2 = (-d1.dot(d1) + Lf * phi1 * phi1 * d.dot(u) + d.dot(H2)) / den;
  const Eigen::Vector2d d2 = Lf * (uf * phi2 - u * phi1 * phi1) - H2;

  s.dphi = phi1;
  s.hip_m = H;
  s.shoulder_m = S;
  s.com_m = H + m.p * d;
  s.dcom = H1 + m.p * d1;
  s.d2com = H2 + m.p * d2;
  const double B2 = d.squaredNorm();
  s.dbeta = cross(d, d1) / B2;
  s.d2beta = cross(d, d2) / B2;
  return s;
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
