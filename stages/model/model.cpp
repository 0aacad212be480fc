#include "stages/model/model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"

namespace quadwalk::model {

namespace {

void require_valid(const std::vector<std::string>& problems, const char* what) {
  if (problems.empty()) return;
  std::string msg = std::string("invalid ") + what + ":";
  for (const auto& p : problems) msg += " " + p;
  throw NumericsError("model", msg);
}

// Phase of Eq. 1 that the model gives for a geometric phase (Eq. 3).
double model_phase_time_pct(const Morphology& m, double theta_hind, double phase_geom, double T_s,
                            const ModelParams& p) {
  const StepModel sm(m, theta_hind, phase_geom, p);
  const double E0 = sm.solve_energy(0.5 * T_s, p.strategy);
  const StepLevels L = sm.levels(E0, p.strategy);
  const double t0 = sm.segment_time(0, L.E_seg[0]);
  const double t1 = sm.segment_time(1, L.E_seg[1]);
  return 100.0 * t0 / (2.0 * (t0 + t1));
}

// Solves Eq. 3's phi_geom so that the model's Eq. 1 phase equals phase_pct.
double geometric_phase_for_timing(const Morphology& m, double theta_hind, double phase_pct,
                                  double T_s, const ModelParams& p) {
  double target = std::fmod(phase_pct, 50.0);
  if (target < 0) target += 50.0;
  if (target == 0.0) return 0.0;
  auto f = [&](double pg) { return model_phase_time_pct(m, theta_hind, pg, T_s, p) - target; };
  const RootResult r = brent(f, 1e-9, 50.0 - 1e-9, 1e-9, 1e-12, "model timing-phase solve");
  return r.x;
}

}  // namespace

double theta_hind_from_kinematics(double V_mps, double T_s, double hindlimb_m) {
  const double s = V_mps * T_s / (4.0 * hindlimb_m);
  if (!(s > 0.0 && s < 1.0)) {
    throw NumericsError("model", "V T / (4 L_hind) = " + std::to_string(s) +
                                     " is outside (0, 1): no hind-leg sweep fits (Eq. 2)");
  }
  return std::asin(s);  // Eq. 2
}

ModelOutput run_model(const ModelInput& in, const ModelParams& params) {
  require_valid(in.morph.validate(), "morphology");
  require_valid(params.validate(), "model parameters");
  if (!(in.V_mps > 0.0 && std::isfinite(in.V_mps))) {
    throw NumericsError("model", "speed V must be positive");
  }
  if (!(in.T_s > 0.0 && std::isfinite(in.T_s))) {
    throw NumericsError("model", "stride period T must be positive");
  }
  if (!std::isfinite(in.phase_pct)) throw NumericsError("model", "phase must be finite");

  const Morphology& mo = in.morph;
  const double th = theta_hind_from_kinematics(in.V_mps, in.T_s, mo.hindlimb_m);
  const double phase_geom = params.phase_input == PhaseInput::timing
                                ? geometric_phase_for_timing(mo, th, in.phase_pct, in.T_s, params)
                                : in.phase_pct;
  const StepModel sm(mo, th, phase_geom, params);
  const StepGeometry& g = sm.geometry();

  ModelOutput out;
  out.morph = mo;
  out.strategy = params.strategy;
  out.integrator = params.integrator;
  out.V_mps = in.V_mps;
  out.T_s = in.T_s;
  out.I_kgm2 = sm.inertia_kgm2();
  out.geometry = g;
  out.theta_hind_rad = g.theta_hind_rad;
  out.theta_fore_rad = g.theta_fore_rad;
  out.theta_fore_star_rad = -g.theta_fore_star_rad;
  out.phase_geom_pct = g.phase_geom_pct;

  RootResult info;
  const double E0 = sm.solve_energy(0.5 * in.T_s, params.strategy, &info);
  out.E_total_J = E0;
  out.energy_evaluations = info.evaluations;
  out.energy_kinsol = info.kinsol;
  const StepLevels L = sm.levels(E0, params.strategy);
  for (int k = 0; k < 2; ++k) out.segments[k] = sm.segment_table(k, L.E_seg[k]);
  const double tF = out.segments[0].duration_s;
  const double t_step = tF + out.segments[1].duration_s;
  out.T_model_s = 2.0 * t_step;
  out.V_model_mps = g.step_m / t_step;
  out.phase_time_pct = 100.0 * tF / out.T_model_s;

  out.gamma_hind_rad = sm.gamma_hind_rad();
  out.gamma_fore_rad = sm.gamma_fore_rad();
  out.v_hind_mps = L.v_hind_mps;
  out.v_fore_mps = L.v_fore_mps;
  out.dE_hind_J = L.dE_hind_J;
  out.dE_fore_J = L.dE_fore_J;
  out.dE_step_J = L.dE_hind_J + L.dE_fore_J;

  // Contacts: the velocity either side comes from the tangent of each path and the energy
  // level of its segment.
  auto velocity = [&](const LinkageState& s, double E) {
    return Eigen::Vector2d(s.dcom * std::sqrt(std::max(0.0, sm.thetadot2(s, E))));
  };
  // One contact: the foot lands at t_s with the linkage's state either side of it, moving the
  // COM from energy level E_before to E_after (Eqs 4-6 give gamma, v and the loss dE).
  auto contact = [&](Foot foot, double t_s, double x0, double theta_hind_rad,
                     const LinkageState& before, const LinkageState& after, double E_before,
                     double E_after, double gamma_rad, double v_mps, double dE_J) {
    ContactEvent c;
    c.t_s = t_s;
    c.foot = foot;
    c.theta_hind_rad = theta_hind_rad;
    c.x_m = x0 + after.com_m.x();
    c.z_m = after.com_m.y();
    c.gamma_rad = gamma_rad;
    c.v_before_mps = v_mps;
    c.v_after_mps = v_mps * std::cos(gamma_rad);
    c.dE_coll_J = dE_J;
    c.E_before_J = E_before;
    c.E_after_J = E_after;
    const Eigen::Vector2d dv = velocity(after, E_after) - velocity(before, E_before);
    c.dvx_mps = dv.x();
    c.dvz_mps = dv.y();
    return c;
  };
  for (int step = 0; step < 2; ++step) {
    const double t0 = step * t_step, x0 = step * g.step_m;
    out.contacts.push_back(contact(Foot::hind, t0, x0, -g.theta_hind_rad, sm.hind_before(),
                                   sm.hind_after(), L.E_before_hind_J, L.E_seg[0],
                                   out.gamma_hind_rad, L.v_hind_mps, L.dE_hind_J));
    out.contacts.push_back(contact(Foot::fore, t0 + tF, x0, g.theta_contact_rad, sm.fore_before(),
                                   sm.fore_after(), L.E_before_fore_J, L.E_seg[1],
                                   out.gamma_fore_rad, L.v_fore_mps, L.dE_fore_J));
  }

  // Amplitudes and the lowest vertical acceleration between contacts, on the continuous model.
  const double m = mo.mass_kg, I = out.I_kgm2;
  out.Ep_amp_mod_J = m * g_mps2 * (sm.z_max_m() - sm.z_min_m());
  double ek_lo = 1e300, ek_hi = -1e300, er_lo = 1e300, er_hi = -1e300;
  out.az_min_mps2 = 1e300;
  for (int k = 0; k < 2; ++k) {
    const double E = L.E_seg[k];
    if (in.kinetic_amplitudes) {
      const auto ek = sm.extremes(k, [&](const LinkageState& s) {
        return 0.5 * m * s.dcom.squaredNorm() * sm.thetadot2(s, E);
      });
      const auto er = sm.extremes(k, [&](const LinkageState& s) {
        return 0.5 * I * s.dbeta * s.dbeta * sm.thetadot2(s, E);
      });
      ek_lo = std::min(ek_lo, ek[0]);
      ek_hi = std::max(ek_hi, ek[2]);
      er_lo = std::min(er_lo, er[0]);
      er_hi = std::max(er_hi, er[2]);
    }
    // Only the lowest vertical acceleration is wanted (the walking limit's test).
    const auto az = sm.minimum(k, [&](const LinkageState& s) { return sm.az(s, E); });
    if (az[0] < out.az_min_mps2) {
      out.az_min_mps2 = az[0];
      const auto& T = out.segments[k];
      // Time of that angle: linear in the segment's (theta, t) table (reporting only).
      const auto it = std::lower_bound(T.theta_rad.begin(), T.theta_rad.end(), az[1]);
      double t = T.t_s.back();
      if (it == T.theta_rad.begin()) {
        t = 0.0;
      } else if (it != T.theta_rad.end()) {
        const std::size_t j = static_cast<std::size_t>(it - T.theta_rad.begin());
        const double w = (az[1] - T.theta_rad[j - 1]) / (T.theta_rad[j] - T.theta_rad[j - 1]);
        t = T.t_s[j - 1] + w * (T.t_s[j] - T.t_s[j - 1]);
      }
      out.az_min_t_s = (k == 0 ? 0.0 : tF) + t;
    }
  }
  out.Ek_amp_J = in.kinetic_amplitudes ? ek_hi - ek_lo : kNaN;
  out.Erot_amp_J = in.kinetic_amplitudes ? er_hi - er_lo : kNaN;

  if (in.sample_own_series) {
    out.series = sample_stride(out, uniform_time_base(out.T_model_s, params.sample_rate_hz));
  }
  return out;
}

std::vector<double> uniform_time_base(double T_s, double rate_hz) {
  if (!(T_s > 0.0 && rate_hz > 0.0)) {
    throw NumericsError("model", "time base needs a positive period and rate");
  }
  const auto n = static_cast<std::size_t>(std::floor(T_s * rate_hz + 1e-9)) + 1;
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = static_cast<double>(k) / rate_hz;
  return t;
}

StrideSeries sample_stride(const ModelOutput& out, const std::vector<double>& t) {
  if (!std::is_sorted(t.begin(), t.end())) {
    throw NumericsError("model", "sample_stride needs increasing times");
  }
  const Morphology& mo = out.morph;
  const double m = mo.mass_kg, I = out.I_kgm2, mg = m * g_mps2;
  const auto& seg = out.segments;
  const double tF = seg[0].duration_s;
  const double t_step = tF + seg[1].duration_s;
  const double T = 2.0 * t_step;
  const double S = out.geometry.step_m;

  StrideSeries s;
  const std::size_t n = t.size();
  for (auto* v : {&s.t_s, &s.hind_angle_rad, &s.x_m, &s.z_m, &s.vx_mps, &s.vz_mps, &s.ax_mps2,
                  &s.az_mps2, &s.Fx_N, &s.Fz_N, &s.Ep_J, &s.Ek_J, &s.Erot_J, &s.body_angle_rad}) {
    v->resize(n);
  }
  // A sample at a contact instant belongs to what starts there (the next stride, step or
  // segment). The observed stride's time base puts a sample at the second hind contact whenever
  // the stride spans an even number of sample intervals, and the instants are sums of computed
  // durations: "at" means within 1e-9 of the stride, far below any sampling interval, so that
  // the last bit of a duration does not decide on which side of a contact the sample falls.
  const double at = 1e-9 * T;
  for (std::size_t i = 0; i < n; ++i) {
    const double kstride = std::floor((t[i] + at) / T);
    double tau = t[i] - kstride * T;
    int step = 0;
    if (tau >= t_step - at) {
      step = 1;
      tau -= t_step;
    }
    tau = std::clamp(tau, 0.0, t_step);
    const int k = (tau < tF - at) ? 0 : 1;
    const SegmentTable& tb = seg[k];
    const double ts = std::clamp(k == 0 ? tau : tau - tF, 0.0, tb.duration_s);
    // theta(t) by cubic Hermite interpolation of the table, with the exact rates at its nodes.
    double th = tb.theta_rad[0];
    if (tb.t_s.size() > 1) {
      auto it = std::upper_bound(tb.t_s.begin(), tb.t_s.end(), ts);
      std::size_t j = static_cast<std::size_t>(it - tb.t_s.begin());
      j = std::clamp<std::size_t>(j, 1, tb.t_s.size() - 1);
      const double h = tb.t_s[j] - tb.t_s[j - 1];
      const double u = (ts - tb.t_s[j - 1]) / h;
      const double u2 = u * u, u3 = u2 * u;
      th = (2 * u3 - 3 * u2 + 1) * tb.theta_rad[j - 1] +
           (u3 - 2 * u2 + u) * h * tb.thetadot_rad_s[j - 1] + (-2 * u3 + 3 * u2) * tb.theta_rad[j] +
           (u3 - u2) * h * tb.thetadot_rad_s[j];
    }
    const LinkageState st = eval_linkage(mo, tb.hind_foot_m, tb.fore_foot_m, th);
    const double Mg = m * st.dcom.squaredNorm() + I * st.dbeta * st.dbeta;
    const double dMg = 2.0 * m * st.dcom.dot(st.d2com) + 2.0 * I * st.dbeta * st.d2beta;
    const double w2 = std::max(0.0, 2.0 * (tb.E_J - mg * st.com_m.y()) / Mg);
    const double w = std::sqrt(w2);
    const double acc = -(mg * st.dcom.y() + 0.5 * dMg * w2) / Mg;
    s.t_s[i] = t[i];
    s.hind_angle_rad[i] = th;
    s.x_m[i] = st.com_m.x() + (2.0 * kstride + step) * S;
    s.z_m[i] = st.com_m.y();
    s.vx_mps[i] = st.dcom.x() * w;
    s.vz_mps[i] = st.dcom.y() * w;
    s.ax_mps2[i] = st.d2com.x() * w2 + st.dcom.x() * acc;
    s.az_mps2[i] = st.d2com.y() * w2 + st.dcom.y() * acc;
    s.Ep_J[i] = mg * st.com_m.y();
    s.Ek_J[i] = 0.5 * m * (s.vx_mps[i] * s.vx_mps[i] + s.vz_mps[i] * s.vz_mps[i]);
    s.Erot_J[i] = 0.5 * I * st.dbeta * st.dbeta * w2;
    s.body_angle_rad[i] = st.beta_rad();
  }
  // Contact impulses: each (and its images in other strides) into the sample whose interval,
  // half-way to its neighbours, holds it.
  if (n >= 2) {
    auto lo = [&](std::size_t i) {
      return i == 0 ? t[0] - 0.5 * (t[1] - t[0]) : 0.5 * (t[i - 1] + t[i]);
    };
    auto hi = [&](std::size_t i) {
      return i + 1 == n ? t[n - 1] + 0.5 * (t[n - 1] - t[n - 2]) : 0.5 * (t[i] + t[i + 1]);
    };
    const double t_lo = lo(0), t_hi = hi(n - 1);
    for (const ContactEvent& e : out.contacts) {
      for (double img = e.t_s + T * std::floor((t_lo - e.t_s) / T); img < t_hi; img += T) {
        if (img < t_lo) continue;
        auto it = std::upper_bound(t.begin(), t.end(), img);
        // Candidates: the samples either side; keep the one whose interval holds img.
        std::size_t j = static_cast<std::size_t>(it - t.begin());
        std::size_t pick = n;
        for (std::size_t c : {j == 0 ? 0 : j - 1, std::min(j, n - 1)}) {
          if (img >= lo(c) && img < hi(c)) pick = c;
        }
        if (pick == n) continue;
        const double width = hi(pick) - lo(pick);
        s.ax_mps2[pick] += e.dvx_mps / width;
        s.az_mps2[pick] += e.dvz_mps / width;
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    s.Fx_N[i] = m * s.ax_mps2[i];
    s.Fz_N[i] = m * (s.az_mps2[i] + g_mps2);
  }
  return s;
}

double compression_ratio(double Ep_amp_obs_J, double Ep_amp_mod_J) {
  if (!(Ep_amp_mod_J > 0.0 && std::isfinite(Ep_amp_mod_J))) {
    throw NumericsError("model", "model Ep amplitude must be positive for CR (Eq. 9)");
  }
  if (!(Ep_amp_obs_J >= 0.0 && std::isfinite(Ep_amp_obs_J))) {
    throw NumericsError("model", "observed Ep amplitude must be finite and >= 0 (Eq. 9)");
  }
  return Ep_amp_obs_J / Ep_amp_mod_J;  // Eq. 9
}

double compression_ratio_biped(double Ep_amp_obs_J, double mass_kg, double L_m, double theta_rad) {
  const double den = mass_kg * g_mps2 * L_m * (1.0 - std::cos(theta_rad));
  if (!(mass_kg > 0.0 && L_m > 0.0 && den > 0.0 && std::isfinite(den))) {
    throw NumericsError("model", "Eq. 10 needs positive mass, leg length and angle");
  }
  return compression_ratio(Ep_amp_obs_J, den);  // Eq. 10
}

}  // namespace quadwalk::model
