#pragma once
// COM energetics over one stride (paper, "Empirical measurements" and
// "Energy recovery and compression ratio"): potential and kinetic energy,
// their sum, COM power (Eq. 7) and energy recovery (Eq. 8).

#include <vector>

namespace quadwalk {

struct EnergeticsInput {
  double mass_kg = 0.0;
  double dt_s = 0.0;           // uniform grid spacing
  std::vector<double> z_m;     // COM height (any datum), one stride, periodic
  std::vector<double> vx_mps;  // forward velocity
  std::vector<double> vz_mps;  // vertical velocity
};

struct EnergeticsOutput {
  std::vector<double> Ep_J;     // m g z, relative to the stride's minimum
  std::vector<double> Ek_J;     // 1/2 m (vx^2 + vz^2): vertical KE included, unlike Cavagna
  std::vector<double> Em_J;     // Ep + Ek
  std::vector<double> P_com_W;  // d(Ep + Ek)/dt (Eq. 7)
  double sum_pos_Ep_J = 0.0;    // sums of positive increments over the stride
  double sum_pos_Ek_J = 0.0;
  double sum_pos_Em_J = 0.0;
  double energy_recovery = 0.0;  // Eq. 8
  double Ep_amp_J = 0.0;         // peak-to-peak over the stride
  double Ek_amp_J = 0.0;
  double Em_amp_J = 0.0;
};

// Sum of the positive increments of a periodic series (the wrap from the
// last sample back to the first included): Cavagna's W_v, W_f, W_ext.
double sum_positive_increments(const std::vector<double>& series);

// Eq. 7: COM power P_com = d(Ep + Ek)/dt of a periodic stride sampled every dt_s, by central
// differences with the wrap (P_com[k] centred on sample k, not half a sample late). The one
// COM-power function: the model stage applies it to the model's stride on the same time base.
std::vector<double> com_power_W(const std::vector<double>& Em_J, double dt_s);

EnergeticsOutput run_energetics(const EnergeticsInput& in);

}  // namespace quadwalk
