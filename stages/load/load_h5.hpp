#pragma once
// The load stage's HDF5 adapter: the /raw group, symmetric: read_raw(write_raw(raw)) is raw,
// every field (times are written for readers of the file and recomputed from rate and t0).
//   force_N (N x 3: Fx, Fy, Fz) [N], force_time_s [s]; attributes force_rate_hz, force_t0_s
//   markers_m (M x K x 3) [m], marker_names (K), marker_time_s [s]; attributes
//   marker_rate_hz, marker_t0_s
//   plate_force_N, plate_cop_m (samples x plates x 3) [N, m] for lab files
//   with force plates
//   source_files, source_sha256; warnings (the loader's findings, for the log when the group
//   is reused); attributes markers_file, force_file, dog, speed_label, notes

#include "stages/common/h5store.hpp"
#include "stages/load/raw.hpp"

namespace quadwalk {

// The version of the load stage's output and /raw layout (docs/DEVELOPERS.md: a layout change
// bumps it, so old files are recomputed, never misread). 3: markers_file, force_file, warnings.
// 4: the readers' policies (ZERO baselines only from unloaded frames, the sign from loaded
// varying samples, lab_up, header/parameter conflicts, the TRC Time column).
inline constexpr long kLoadVersion = 4;

class FieldSink;

void write_raw(h5::Group& g, const Raw& raw);
Raw read_raw(const h5::Group& g);
// The fields write_raw writes, by the same names, to a FieldSink (the Python module).
void expose_raw(FieldSink& s, const Raw& raw);

}  // namespace quadwalk
