#include "stages/simulate/simulate.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"
#include "stages/model/model.hpp"

namespace quadwalk::simulate {

namespace {

bool is_hind_foot(std::size_t f) {
  return f < 2;
}
bool is_left_foot(std::size_t f) {
  return f == 0 || f == 2;
}

// First contact of each foot after (or at) H1, relative to H1: LH at 0, RH
// half a stride later, LF at the phase (Eq. 1), RF half a stride after LF.
double foot_offset_s(const TrialSpec& s, std::size_t f) {
  const double phase_s = s.phase_pct / 100.0 * s.T_s;
  switch (f) {
    case 0:
      return 0.0;
    case 1:
      return 0.5 * s.T_s;
    case 2:
      return phase_s;
    default:
      return phase_s + 0.5 * s.T_s;
  }
}

double duty_of(const TrialSpec& s, std::size_t f) {
  return is_hind_foot(f) ? s.duty_hind : s.duty_fore;
}

// Sum of the positive increments of a periodic series (wrap included), as
// the energetics stage computes Cavagna's works.
double positive_increments(const std::vector<double>& v) {
  double sum = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double d = v[(i + 1) % v.size()] - v[i];
    if (d > 0) sum += d;
  }
  return sum;
}

// Periodic integral of a periodic series sampled at spacing h: trapezoidal
// cumulative sum, linear trend of the (numerically tiny) net integral
// removed, mean removed (the integration constant of a steady walk).
std::vector<double> periodic_integral(const std::vector<double>& a, double h) {
  const std::size_t n = a.size();
  std::vector<double> w(n + 1, 0.0);
  for (std::size_t j = 0; j < n; ++j) w[j + 1] = w[j] + 0.5 * h * (a[j] + a[(j + 1) % n]);
  std::vector<double> out(n);
  double mean = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    out[j] = w[j] - w[n] * static_cast<double>(j) / static_cast<double>(n);
    mean += out[j];
  }
  mean /= static_cast<double>(n);
  for (double& v : out) v -= mean;
  return out;
}

// Fraction of the swing's horizontal travel covered after tau of a swing
// lasting sw_s over distance dist_m: the speed rises along a quarter sine
// whose slope at lift-off is accel (ramp time tr), cruises, and falls the same
// way into touchdown; tr = sw/2 is the plain half-sine ("arc") swing.
double swing_fraction(double tau, double sw_s, double dist_m, double accel) {
  double tr = 0.5 * sw_s;
  double vp = 0.0;
  for (int it = 0; it < 60; ++it) {
    vp = dist_m / (sw_s - 2.0 * tr * (1.0 - 2.0 / pi));
    tr = std::min(0.5 * sw_s, pi * vp / (2.0 * accel));
  }
  vp = dist_m / (sw_s - 2.0 * tr * (1.0 - 2.0 / pi));
  auto ramp = [&](double t) { return vp * 2.0 * tr / pi * (1.0 - std::cos(pi * t / (2.0 * tr))); };
  const double ramp_len = vp * 2.0 * tr / pi;
  double x = 0.0;
  if (tau <= tr) {
    x = ramp(tau);
  } else if (tau >= sw_s - tr) {
    x = dist_m - ramp(sw_s - tau);
  } else {
    x = ramp_len + vp * (tau - tr);
  }
  return dist_m > 0 ? x / dist_m : 0.0;
}

struct Sampler {
  const ComPath& c;
  double at(const std::vector<double>& v, double r) const {
    const double u = r / c.dt_s;
    const auto n = static_cast<long>(v.size());
    long j = static_cast<long>(std::floor(u));
    const double f = u - static_cast<double>(j);
    j = ((j % n) + n) % n;
    const long j1 = (j + 1) % n;
    return v[static_cast<std::size_t>(j)] * (1.0 - f) + v[static_cast<std::size_t>(j1)] * f;
  }
  double wrap(double t) const { return t - c.step_s * std::floor(t / c.step_s); }
};

}  // namespace

double vertical_shape(double s, double q) {
  if (s < 0.0 || s > 1.0) return 0.0;
  const double u = s - 0.5;
  return std::cos(pi * u) - q * std::cos(3.0 * pi * u);
}

double vertical_shape_integral(double q) {
  return 2.0 / pi * (1.0 + q / 3.0);
}

Eigen::Vector3d limb_forces(const TrialSpec& s, double t) {
  const double m = s.morph.mass_kg;
  const double p = s.morph.p;
  Eigen::Vector3d F(0, 0, 0);
  for (std::size_t f = 0; f < 4; ++f) {
    const double D = duty_of(s, f);
    const double t0 = foot_offset_s(s, f);
    const double k = std::floor((t - t0) / s.T_s);
    const double sf = (t - (t0 + k * s.T_s)) / (D * s.T_s);
    if (sf < 0.0 || sf > 1.0) continue;
    const bool hind = is_hind_foot(f);
    // Each contact carries its limb pair's share of the body weight over the
    // half stride it stands for (fore limbs p of it, Table 1's p = 0.6).
    const double share = hind ? 1.0 - p : p;
    const double A =
        share * m * g_mps2 * 0.5 * s.T_s / (D * s.T_s * vertical_shape_integral(s.shape_q));
    const double fz = A * vertical_shape(sf, s.shape_q);
    // Fore-aft: a fraction kx of the force along the leg, the foot standing
    // under its hip or shoulder at mid-stance (braking, then propulsion).
    const double L = hind ? s.morph.hindlimb_m : s.morph.forelimb_m;
    const double lean = s.V_mps * D * s.T_s * (sf - 0.5) / L;
    double fx = s.kx * fz * lean;
    // Hind limbs propel, fore limbs brake by the same impulse per stride.
    const double b =
        hind ? s.hind_propulsion_frac : -s.hind_propulsion_frac * s.duty_hind / s.duty_fore;
    fx += b * m * g_mps2 * std::sin(pi * sf);
    const double side = is_left_foot(f) ? 1.0 : -1.0;
    F += Eigen::Vector3d(fx, -side * s.feet.lateral_force_frac * fz, fz);
  }
  return F;
}

ComPath com_path(const TrialSpec& s, int samples_per_step) {
  ComPath c;
  const auto n = static_cast<std::size_t>(std::max(samples_per_step, 16));
  c.step_s = 0.5 * s.T_s;
  c.dt_s = c.step_s / static_cast<double>(n);
  std::vector<double> ax(n), az(n);
  for (std::size_t j = 0; j < n; ++j) {
    const Eigen::Vector3d F = limb_forces(s, static_cast<double>(j) * c.dt_s);
    ax[j] = F.x() / s.morph.mass_kg;
    az[j] = F.z() / s.morph.mass_kg - g_mps2;
  }
  c.vz_mps = periodic_integral(az, c.dt_s);
  c.z_m = periodic_integral(c.vz_mps, c.dt_s);
  const std::vector<double> dvx = periodic_integral(ax, c.dt_s);
  c.x_osc_m = periodic_integral(dvx, c.dt_s);
  c.vx_mps.resize(n);
  for (std::size_t j = 0; j < n; ++j) c.vx_mps[j] = s.V_mps + dvx[j];
  return c;
}

PathEnergetics path_energetics(const ComPath& c, double mass_kg) {
  const std::size_t n = c.z_m.size();
  std::vector<double> ep(n), ek(n), em(n);
  for (std::size_t j = 0; j < n; ++j) {
    ep[j] = mass_kg * g_mps2 * c.z_m[j];
    ek[j] = 0.5 * mass_kg * (c.vx_mps[j] * c.vx_mps[j] + c.vz_mps[j] * c.vz_mps[j]);
    em[j] = ep[j] + ek[j];
  }
  PathEnergetics e;
  const double sp = positive_increments(ep), sk = positive_increments(ek),
               sm = positive_increments(em);
  e.ER = (sp + sk - sm) / (sp + sk);  // Eq. 8
  e.Ep_amp_J = *std::max_element(ep.begin(), ep.end()) - *std::min_element(ep.begin(), ep.end());
  e.Ek_amp_J = *std::max_element(ek.begin(), ek.end()) - *std::min_element(ek.begin(), ek.end());
  return e;
}

double model_Ep_amp(const TrialSpec& s) {
  model::ModelInput in;
  in.morph = {s.morph.hindlimb_m, s.morph.forelimb_m, s.morph.back_m, s.morph.mass_kg, s.morph.p};
  in.V_mps = s.V_mps;
  in.T_s = s.T_s;
  in.phase_pct = s.phase_pct;
  in.sample_own_series = false;  // only the amplitude is needed
  return model::run_model(in, model::ModelParams{}).Ep_amp_mod_J;
}

double solve_shape_factor(const TrialSpec& spec, double ep_amp_J, bool vaulting) {
  TrialSpec s = spec;
  auto amp = [&](double q) {
    s.shape_q = q;
    return path_energetics(com_path(s, 2000), s.morph.mass_kg).Ep_amp_J;
  };
  // q in [-1/3, 1] keeps every limb's force >= 0 (Alexander and Jayes).
  const double q_lo = -0.3, q_hi = 0.95;
  double q_min = q_lo, a_min = amp(q_lo);
  for (int i = 1; i <= 50; ++i) {
    const double q = q_lo + (q_hi - q_lo) * i / 50.0;
    const double a = amp(q);
    if (a < a_min) a_min = a, q_min = q;
  }
  double lo = vaulting ? q_min : q_lo, hi = vaulting ? q_hi : q_min;
  const double a_lo = amp(lo), a_hi = amp(hi);
  if (ep_amp_J < std::min(a_lo, a_hi) || ep_amp_J > std::max(a_lo, a_hi)) {
    throw NumericsError(
        "simulate", fmt::format("{} {}: Ep amplitude {:.3f} J out of reach of the {} limb "
                                "force shapes (q {:.2f}..{:.2f} give {:.3f}..{:.3f} J)",
                                spec.dog, spec.name, ep_amp_J, vaulting ? "vaulting" : "bouncing",
                                lo, hi, a_lo, a_hi));
  }
  const bool rising = a_hi > a_lo;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    if ((amp(mid) < ep_amp_J) == rising) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

SimulatedTrial synthesize_trial(const TrialSpec& spec) {
  SimulatedTrial out;
  out.spec = spec;
  const MeasurementParams& M = spec.measurement;
  const FeetParams& P = spec.feet;
  out.force_rate_hz = M.force_rate_hz;
  out.marker_rate_hz = M.marker_rate_hz;
  Rng rng(spec.seed);

  const double T = spec.T_s, step = 0.5 * T;
  // The analysed step sits in the middle of the record, with enough before
  // and after for every foot's neighbouring contacts and the filter margins.
  const double margin = std::round((0.1 + 0.55 * T) * 1000.0) / 1000.0;
  const double t_H1 = margin;
  const double duration = 2.0 * margin + step;
  const double t_mid = t_H1 + 0.5 * step;

  const ComPath com = com_path(spec, static_cast<int>(std::lround(step * 48000.0)));
  const Sampler smp{com};
  const double com_height = 0.46 * (spec.morph.hindlimb_m + spec.morph.forelimb_m);
  auto com_x = [&](double t) {
    return spec.V_mps * (t - t_mid) + smp.at(com.x_osc_m, smp.wrap(t - t_H1));
  };
  auto com_z = [&](double t) { return com_height + smp.at(com.z_m, smp.wrap(t - t_H1)); };

  // Contacts of each foot overlapping the record.
  Truth& tr = out.truth;
  std::array<std::vector<double>, 4> ons;  // a few extra either side, for the swings
  for (std::size_t f = 0; f < 4; ++f) {
    const double t0 = t_H1 + foot_offset_s(spec, f);
    const double D = duty_of(spec, f);
    const auto k_lo = static_cast<long>(std::floor((0.0 - t0) / T)) - 2;
    const auto k_hi = static_cast<long>(std::ceil((duration - t0) / T)) + 2;
    for (long k = k_lo; k <= k_hi; ++k) {
      const double on = t0 + static_cast<double>(k) * T;
      ons[f].push_back(on);
      if (on < duration && on + D * T > 0.0) tr.contacts[f].push_back({on, on + D * T});
    }
  }
  const double half_w = P.half_width_frac * spec.morph.back_m;
  auto foot_pos = [&](std::size_t f, double t) {
    const double D = duty_of(spec, f);
    const bool hind = is_hind_foot(f);
    const double L = hind ? spec.morph.hindlimb_m : spec.morph.forelimb_m;
    const double joint =
        hind ? -spec.morph.p * spec.morph.back_m : (1.0 - spec.morph.p) * spec.morph.back_m;
    const auto& on = ons[f];
    std::size_t k = 0;
    while (k + 2 < on.size() && on[k + 1] <= t) ++k;
    // The foot stands under its hip (shoulder) at mid-stance.
    const double x_k = com_x(on[k] + 0.5 * D * T) + joint;
    const double off = on[k] + D * T;
    double x = x_k, z = P.stance_marker_z_m;
    if (t >= off) {
      const double x_next = com_x(on[k + 1] + 0.5 * D * T) + joint;
      const double sw = on[k + 1] - off;
      const double tau = std::min(t - off, sw);
      x = x_k + (x_next - x_k) * swing_fraction(tau, sw, x_next - x_k, P.touchdown_accel_mps2);
      z += P.swing_height_frac * L * std::sin(pi * tau / sw);
    }
    return Eigen::Vector3d(x, is_left_foot(f) ? half_w : -half_w, z);
  };

  // Markers, rotated by 180 deg about z for a walk towards -x.
  const double dir = spec.direction;
  const auto nm = static_cast<Eigen::Index>(std::floor(duration * M.marker_rate_hz)) + 1;
  out.marker_names = {"trunk", "LH", "RH", "LF", "RF"};
  out.markers_m.assign(5, Eigen::MatrixXd(nm, 3));
  for (Eigen::Index i = 0; i < nm; ++i) {
    const double t = static_cast<double>(i) / M.marker_rate_hz;
    out.markers_m[0].row(i) << dir * com_x(t), 0.0, com_z(t);
    for (std::size_t f = 0; f < 4; ++f) {
      const Eigen::Vector3d q = foot_pos(f, t);
      out.markers_m[f + 1].row(i) << dir * q.x(), dir * q.y(), q.z();
    }
  }
  for (auto& mk : out.markers_m) {
    for (Eigen::Index i = 0; i < mk.rows(); ++i) {
      for (Eigen::Index c = 0; c < 3; ++c) mk(i, c) += M.marker_noise_m * rng.normal();
    }
  }

  // Forces: the limbs' sum, then the plate's offsets, noise and hum.
  // Offsets of magnitude max/2..max and either sign: small, but never so
  // small that a test could not see them.
  auto offset = [&](double max_N) {
    const double mag = max_N * (0.5 + 0.5 * rng.uniform());
    return rng.uniform() < 0.5 ? -mag : mag;
  };
  tr.Fx_offset_N = offset(M.plate_offset_Fx_max_N);
  tr.Fz_offset_N = offset(M.plate_offset_Fz_max_N);
  tr.hum_N = rng.uniform() < M.mains_hum_fraction ? M.mains_hum_N : 0.0;
  std::array<double, 3> hum_phase{};
  for (double& ph : hum_phase) ph = 2.0 * pi * rng.uniform();
  const auto nf = static_cast<Eigen::Index>(std::floor(duration * M.force_rate_hz)) + 1;
  out.force_N.resize(nf, 3);
  for (Eigen::Index i = 0; i < nf; ++i) {
    const double t = static_cast<double>(i) / M.force_rate_hz;
    const Eigen::Vector3d F = limb_forces(spec, t - t_H1);
    const std::array<double, 3> lab = {dir * F.x() + tr.Fx_offset_N, dir * F.y(),
                                       F.z() + tr.Fz_offset_N};
    for (Eigen::Index c = 0; c < 3; ++c) {
      const auto cc = static_cast<std::size_t>(c);
      out.force_N(i, c) = lab[cc] + M.force_noise_N * rng.normal() +
                          tr.hum_N * std::sin(2.0 * pi * M.mains_hz * t + hum_phase[cc]);
    }
  }

  // Short occlusions: in a foot's mid-swing, or on the trunk well outside the
  // analysed step.
  const double fr = M.marker_rate_hz;
  for (int g = 0; g < M.gaps_per_trial; ++g) {
    const int len =
        M.gap_min_frames +
        static_cast<int>(std::floor(rng.uniform() * (M.gap_max_frames - M.gap_min_frames + 1)));
    const double which = rng.uniform();
    const double jitter = rng.uniform();
    double centre = kNaN;
    std::size_t marker = 0;
    if (which < 0.25) {
      const double before = t_H1 - 0.15, after = duration - (t_H1 + step + 0.15);
      if (before > 0.06) {
        centre = 0.03 + jitter * (before - 0.06);
      } else if (after > 0.06) {
        centre = t_H1 + step + 0.15 + 0.03 + jitter * (after - 0.06);
      }
    } else {
      const auto f = std::min<std::size_t>(
          3, static_cast<std::size_t>(std::floor((which - 0.25) / 0.75 * 4.0)));
      marker = f + 1;
      std::vector<double> mids;
      const double D = duty_of(spec, f);
      for (std::size_t k = 0; k + 1 < ons[f].size(); ++k) {
        const double mid = 0.5 * (ons[f][k] + D * T + ons[f][k + 1]);
        if (mid > 0.1 && mid < duration - 0.1) mids.push_back(mid);
      }
      if (!mids.empty()) {
        centre = mids[std::min(
            mids.size() - 1, static_cast<std::size_t>(jitter * static_cast<double>(mids.size())))];
      }
    }
    if (!std::isfinite(centre)) continue;
    const auto first = static_cast<Eigen::Index>(std::lround(centre * fr)) - len / 2;
    for (Eigen::Index i = std::max<Eigen::Index>(0, first);
         i < std::min<Eigen::Index>(nm, first + len); ++i) {
      out.markers_m[marker].row(i).setConstant(kNaN);
    }
    ++tr.marker_gaps;
  }

  tr.direction = spec.direction;
  tr.V_mps = spec.V_mps;
  tr.T_s = T;
  tr.phase_pct = spec.phase_pct;
  tr.theta_hind_deg =
      std::asin(spec.V_mps * T / (4.0 * spec.morph.hindlimb_m)) * 180.0 / pi;  // Eq. 2
  tr.froude = spec.V_mps * spec.V_mps / (g_mps2 * spec.morph.hindlimb_m);
  tr.mass_kg = spec.morph.mass_kg;
  tr.duty_hind = spec.duty_hind;
  tr.duty_fore = spec.duty_fore;
  tr.H1_s = t_H1;
  tr.H2_s = t_H1 + step;
  tr.F1_s = t_H1 + spec.phase_pct / 100.0 * T;
  const PathEnergetics e = path_energetics(com, spec.morph.mass_kg);
  tr.ER = e.ER;
  tr.Ep_amp_J = e.Ep_amp_J;
  tr.Ek_amp_J = e.Ek_amp_J;
  tr.Ep_amp_mod_J = model_Ep_amp(spec);
  tr.CR = tr.Ep_amp_J / tr.Ep_amp_mod_J;
  tr.cr_target = spec.cr_target;
  tr.shape_q = spec.shape_q;
  tr.kx = spec.kx;
  return out;
}

// ---- deterministic random numbers ----

std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b) {
  std::uint64_t z = a ^ (b + 0x9e3779b97f4a7c15ULL + (a << 6) + (a >> 2));
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

Rng::Rng(std::uint64_t seed) : state_(seed) {}

std::uint64_t Rng::next() {  // splitmix64
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double Rng::uniform() {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

double Rng::normal() {
  const double u1 = 1.0 - uniform();  // (0, 1]
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * pi * u2);
}

}  // namespace quadwalk::simulate
