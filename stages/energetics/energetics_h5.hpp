#pragma once
// The energetics stage's HDF5 adapter: the /energetics group. Series over
// the stride: Ep_J, Ek_J, Em_J, P_com_W; scalar attributes energy_recovery (Eq. 8),
// Ep_amp_obs_J, Ek_amp_J, Em_amp_J (peak-to-peak), sums of positive
// increments sum_pos_Ep_J, sum_pos_Ek_J, sum_pos_Em_J.

#include <H5Cpp.h>

#include "stages/energetics/energetics.hpp"

namespace quadwalk {

void write_energetics(H5::Group& g, const EnergeticsOutput& e);
EnergeticsOutput read_energetics(const H5::Group& g);

}  // namespace quadwalk
