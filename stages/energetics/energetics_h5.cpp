#include "stages/energetics/energetics_h5.hpp"

#include "stages/common/h5store.hpp"

namespace quadwalk {

void write_energetics(H5::Group& g, const EnergeticsOutput& e) {
  h5::write_table(g, "series",
                  {{"Ep_J", &e.Ep_J, "J"},
                   {"Ek_J", &e.Ek_J, "J"},
                   {"Em_J", &e.Em_J, "J"},
                   {"P_com_W", &e.P_com_W, "W"}});
  h5::write_scalar(g, "energy_recovery", e.energy_recovery, "1");
  h5::write_scalar(g, "Ep_amp_obs_J", e.Ep_amp_J, "J");
  h5::write_scalar(g, "Ek_amp_J", e.Ek_amp_J, "J");
  h5::write_scalar(g, "Em_amp_J", e.Em_amp_J, "J");
  h5::write_scalar(g, "sum_pos_Ep_J", e.sum_pos_Ep_J, "J");
  h5::write_scalar(g, "sum_pos_Ek_J", e.sum_pos_Ek_J, "J");
  h5::write_scalar(g, "sum_pos_Em_J", e.sum_pos_Em_J, "J");
}

EnergeticsOutput read_energetics(const H5::Group& g) {
  EnergeticsOutput e;
  const h5::Table series = h5::read_table(g, "series");
  e.Ep_J = series.column("Ep_J");
  e.Ek_J = series.column("Ek_J");
  e.Em_J = series.column("Em_J");
  e.P_com_W = series.column("P_com_W");
  e.energy_recovery = h5::read_scalar(g, "energy_recovery");
  e.Ep_amp_J = h5::read_scalar(g, "Ep_amp_obs_J");
  e.Ek_amp_J = h5::read_scalar(g, "Ek_amp_J");
  e.Em_amp_J = h5::read_scalar(g, "Em_amp_J");
  e.sum_pos_Ep_J = h5::read_scalar(g, "sum_pos_Ep_J");
  e.sum_pos_Ek_J = h5::read_scalar(g, "sum_pos_Ek_J");
  e.sum_pos_Em_J = h5::read_scalar(g, "sum_pos_Em_J");
  return e;
}

}  // namespace quadwalk
