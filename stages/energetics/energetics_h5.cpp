#include "stages/energetics/energetics_h5.hpp"

#include "stages/common/h5store.hpp"

namespace quadwalk {

void write_energetics(H5::Group& g, const EnergeticsOutput& e) {
  h5::write_vector(g, "Ep_J", e.Ep_J, "J");
  h5::write_vector(g, "Ek_J", e.Ek_J, "J");
  h5::write_vector(g, "Em_J", e.Em_J, "J");
  h5::write_vector(g, "P_com_W", e.P_com_W, "W");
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
  e.Ep_J = h5::read_vector(g, "Ep_J");
  e.Ek_J = h5::read_vector(g, "Ek_J");
  e.Em_J = h5::read_vector(g, "Em_J");
  e.P_com_W = h5::read_vector(g, "P_com_W");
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
