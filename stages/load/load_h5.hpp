#pragma once
// The load stage's HDF5 adapter: the /raw group.
//   force_N (N x 3: Fx, Fy, Fz) [N], force_time_s [s]; attributes force_rate_hz, force_t0_s
//   markers_m (M x K x 3) [m], marker_names (K), marker_time_s [s]; attributes
//   marker_rate_hz, marker_t0_s
//   plate_force_N, plate_cop_m (samples x plates x 3) [N, m] for lab files
//   with force plates
//   source_files, source_sha256; attributes dog, speed_label, notes

#include <H5Cpp.h>

#include "stages/load/raw.hpp"

namespace quadwalk {

void write_raw(H5::Group& g, const Raw& raw);
Raw read_raw(const H5::Group& g);

}  // namespace quadwalk
