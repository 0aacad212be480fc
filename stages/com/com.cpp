#include "stages/com/com.hpp"

#include <cstdio>

#include <cmath>
#include <string>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"

namespace quadwalk {

std::vector<std::string> ComParams::validate() const {
  std::vector<std::string> problems;
  if (!(mass_tolerance > 0.0 && mass_tolerance < 1.0)) {
    problems.push_back("com.mass_tolerance must be a fraction in (0, 1), got " +
                       std::to_string(mass_tolerance));
  }
  if (!(drift_limit_mps > 0.0)) {
    problems.push_back("com.drift_limit_mps must be > 0, got " + std::to_string(drift_limit_mps));
  }
  return problems;
}

namespace {

// Linear interpolation of column c of the force record at time t.
double force_at(const ComInput& in, int c, double t) {
  const double x = (t - in.force_t0_s) * in.force_rate_hz;
  const auto last = static_cast<double>(in.force_N.rows() - 1);
  if (!(x >= 0.0 && x <= last)) {
    throw NumericsError("com", "the force record (" + std::to_string(in.force_t0_s) + " to " +
                                   std::to_string(in.force_t0_s + last / in.force_rate_hz) +
                                   " s) does not cover t = " + std::to_string(t) + " s");
  }
  const auto i = static_cast<Eigen::Index>(std::min(std::floor(x), last - 1.0));
  const double w = x - static_cast<double>(i);
  return (1.0 - w) * in.force_N(i, c) + w * in.force_N(i + 1, c);
}

// Cumulative trapezoid over a periodic series, y[0] = 0.
std::vector<double> cumulative(const std::vector<double>& f, double dt) {
  std::vector<double> y(f.size(), 0.0);
  for (std::size_t k = 1; k < f.size(); ++k) y[k] = y[k - 1] + 0.5 * dt * (f[k - 1] + f[k]);
  return y;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

}  // namespace

ComOutput run_com(const ComInput& in, const ComParams& params) {
  if (!(in.mass_kg > 0.0)) throw NumericsError("com", "mass_kg must be > 0");
  if (!(in.H2_s > in.H1_s)) throw NumericsError("com", "step end H2 must be after H1");
  if (in.direction != 1 && in.direction != -1) {
    throw NumericsError("com", "direction must be +1 or -1");
  }
  const double step_s = in.H2_s - in.H1_s;
  const int n = static_cast<int>(std::lround(step_s * in.force_rate_hz));
  if (n < 20) {
    throw NumericsError("com", "step of " + std::to_string(step_s) + " s holds only " +
                                   std::to_string(n) + " force samples; need at least 20");
  }
  const double dt = step_s / n;
  const double m = in.mass_kg;
  const double record_end_s =
      in.force_t0_s + static_cast<double>(in.force_N.rows() - 1) / in.force_rate_hz;
  if (in.H1_s < in.force_t0_s || in.H2_s - dt > record_end_s) {
    throw NumericsError("com", "the force record (" + std::to_string(in.force_t0_s) + " to " +
                                   std::to_string(record_end_s) + " s) does not cover the step " +
                                   std::to_string(in.H1_s) + " to " + std::to_string(in.H2_s) +
                                   " s");
  }

  // Forces on a grid starting exactly at H1, one sample per dt over the periodic step (the
  // sums below close it with sample 0); x turned into the direction of travel so that forward
  // is positive whichever way the dog walked.
  std::vector<double> fx_step(static_cast<std::size_t>(n)), fz_step(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double t = in.H1_s + k * dt;
    fx_step[static_cast<std::size_t>(k)] = in.direction * force_at(in, 0, t);
    fz_step[static_cast<std::size_t>(k)] = force_at(in, 2, t);
    if (std::isnan(fx_step[static_cast<std::size_t>(k)]) ||
        std::isnan(fz_step[static_cast<std::size_t>(k)])) {
      throw NumericsError(
          "com", "force sample missing (NaN) inside the step at t = " + std::to_string(t) + " s");
    }
  }

  ComOutput out;
  out.mass_kg = m;
  out.dt_s = dt;
  out.step_samples = n;
  out.plate_mass_kg = mean(fz_step) / g_mps2;
  if (std::abs(out.plate_mass_kg - m) > params.mass_tolerance * m) {
    // std::to_string prints every digit of an absurd value (300 of them for Fz = 1e300 N).
    char plate_mass[32];
    std::snprintf(plate_mass, sizeof plate_mass, std::abs(out.plate_mass_kg) < 1e6 ? "%f" : "%g",
                  out.plate_mass_kg);
    // The two usual causes, named: the sign convention and the unit of the force file.
    std::string hint;
    const double ratio = m / out.plate_mass_kg;
    if (out.plate_mass_kg <= 0.0) {
      hint =
          "; the vertical force is negative on average: is it the force on the plate (the dog "
          "pushing down), not on the animal? Fz must be the ground's push on the dog, upwards "
          "positive: flip its sign";
    } else if (ratio > 300.0 && ratio < 3000.0) {
      hint = "; the force is about 1000 times too small for the mass: is it in kN? It must be in N";
    }
    throw NumericsError("com", "plate-derived mass mean(Fz)/g = " + std::string(plate_mass) +
                                   " kg differs from the configured mass " + std::to_string(m) +
                                   " kg by more than " +
                                   std::to_string(100.0 * params.mass_tolerance) + "%" + hint);
  }

  // Accelerations from the configured mass.
  std::vector<double> ax(fx_step.size()), az(fz_step.size());
  for (std::size_t k = 0; k < ax.size(); ++k) {
    ax[k] = fx_step[k] / m;
    az[k] = fz_step[k] / m - g_mps2;
  }
  // The residual drift: the velocity change the net impulse over the step
  // would cause. For a periodic series the closed trapezoid sum is dt * sum.
  const double ax_mean = mean(ax), az_mean = mean(az);
  out.dvx_resid_mps = ax_mean * step_s;
  out.dvz_resid_mps = az_mean * step_s;
  out.drift_flag = std::abs(out.dvx_resid_mps) > params.drift_limit_mps ||
                   std::abs(out.dvz_resid_mps) > params.drift_limit_mps;

  // Constraints: no net horizontal acceleration and no net vertical velocity
  // change over the step (steady, level walking) -- remove the mean
  // accelerations; then mean horizontal velocity = V and mean vertical
  // velocity = 0 (no net change in COM height).
  for (auto& a : ax) a -= ax_mean;
  for (auto& a : az) a -= az_mean;
  std::vector<double> vx = cumulative(ax, dt), vz = cumulative(az, dt);
  const double vx_mean = mean(vx), vz_mean = mean(vz);
  for (auto& v : vx) v += in.V_mps - vx_mean;
  for (auto& v : vz) v -= vz_mean;
  // Height: vz has zero mean, so the trapezoid of the closed step returns
  // to its start; the wrap term uses vz[0] as the sample after the last.
  std::vector<double> z(vz.size(), 0.0);
  for (std::size_t k = 1; k < vz.size(); ++k) z[k] = z[k - 1] + 0.5 * dt * (vz[k - 1] + vz[k]);
  const double z_mean = mean(z);
  for (auto& v : z) v -= z_mean;

  // Duplicate the step to a stride (left-right symmetry), in one allocation.
  auto twice = [](const std::vector<double>& s) {
    std::vector<double> d;
    d.reserve(2 * s.size());
    d.insert(d.end(), s.begin(), s.end());
    d.insert(d.end(), s.begin(), s.end());
    return d;
  };
  out.ax_mps2 = twice(ax);
  out.az_mps2 = twice(az);
  out.vx_mps = twice(vx);
  out.vz_mps = twice(vz);
  out.z_m = twice(z);
  out.Fx_N = twice(fx_step);
  out.Fz_N = twice(fz_step);
  out.t_s.resize(out.z_m.size());
  for (std::size_t k = 0; k < out.t_s.size(); ++k) out.t_s[k] = static_cast<double>(k) * dt;
  return out;
}

}  // namespace quadwalk
