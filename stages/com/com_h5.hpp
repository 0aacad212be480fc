#pragma once
// The com stage's HDF5 adapter: the /com group. Series over one stride from
// H1 (t_s), in the direction of travel: ax/az [m/s^2], vx/vz [m/s], z [m],
// Fx/Fz [N]; scalar attributes (h5::write_scalar: units in the name)
// plate_mass_kg, mass_kg, dvx_resid_mps, dvz_resid_mps, dt_s; attributes
// step_samples, drift_flag.

#include <H5Cpp.h>

#include "stages/com/com.hpp"

namespace quadwalk {

void write_com(H5::Group& g, const ComOutput& com);
ComOutput read_com(const H5::Group& g);

}  // namespace quadwalk
