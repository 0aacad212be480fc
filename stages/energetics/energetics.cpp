#include "stages/energetics/energetics.hpp"

#include <algorithm>
#include <string>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"

namespace quadwalk {

// The stride is periodic: sample n follows sample n - 1 as sample 0 does. The wrap is written
// out at the ends rather than taken modulo n at every sample (an integer division each).
double sum_positive_increments(const std::vector<double>& s) {
  double sum = 0.0;
  const std::size_t n = s.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double d = (k + 1 < n ? s[k + 1] : s[0]) - s[k];
    if (d > 0.0) sum += d;
  }
  return sum;
}

std::vector<double> com_power_W(const std::vector<double>& Em_J, double dt_s) {
  const std::size_t n = Em_J.size();
  std::vector<double> p(n, 0.0);
  if (n < 3) return p;
  const double two_dt = 2.0 * dt_s;
  p[0] = (Em_J[1] - Em_J[n - 1]) / two_dt;
  for (std::size_t k = 1; k + 1 < n; ++k) p[k] = (Em_J[k + 1] - Em_J[k - 1]) / two_dt;
  p[n - 1] = (Em_J[0] - Em_J[n - 2]) / two_dt;
  return p;
}

namespace {

double peak_to_peak(const std::vector<double>& s) {
  const auto [lo, hi] = std::minmax_element(s.begin(), s.end());
  return *hi - *lo;
}

}  // namespace

EnergeticsOutput run_energetics(const EnergeticsInput& in) {
  const std::size_t n = in.z_m.size();
  if (n < 3 || in.vx_mps.size() != n || in.vz_mps.size() != n) {
    throw NumericsError("energetics", "need z, vx, vz series of equal length >= 3");
  }
  if (!(in.mass_kg > 0.0) || !(in.dt_s > 0.0)) {
    throw NumericsError("energetics", "mass_kg and dt_s must be > 0");
  }
  EnergeticsOutput out;
  const double m = in.mass_kg;
  const double z_min = *std::min_element(in.z_m.begin(), in.z_m.end());
  out.Ep_J.resize(n);
  out.Ek_J.resize(n);
  out.Em_J.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    out.Ep_J[k] = m * g_mps2 * (in.z_m[k] - z_min);
    out.Ek_J[k] = 0.5 * m * (in.vx_mps[k] * in.vx_mps[k] + in.vz_mps[k] * in.vz_mps[k]);
    out.Em_J[k] = out.Ep_J[k] + out.Ek_J[k];
  }
  out.P_com_W = com_power_W(out.Em_J, in.dt_s);  // Eq. 7
  out.sum_pos_Ep_J = sum_positive_increments(out.Ep_J);
  out.sum_pos_Ek_J = sum_positive_increments(out.Ek_J);
  out.sum_pos_Em_J = sum_positive_increments(out.Em_J);
  const double denom = out.sum_pos_Ep_J + out.sum_pos_Ek_J;
  if (!(denom > 0.0)) {
    throw NumericsError("energetics",
                        "no fluctuation in Ep or Ek over the stride: energy recovery undefined");
  }
  // Eq. 8.
  out.energy_recovery = (denom - out.sum_pos_Em_J) / denom;
  out.Ep_amp_J = peak_to_peak(out.Ep_J);
  out.Ek_amp_J = peak_to_peak(out.Ek_J);
  out.Em_amp_J = peak_to_peak(out.Em_J);
  return out;
}

}  // namespace quadwalk
