#pragma once
// The events stage's HDF5 adapter: the /events group, all attributes (scalars
// and lists, units in the names: h5::write_scalar, h5::write_list). Per foot
// (LH, RH, LF, RF): <foot>_on_s, <foot>_off_s (every contact found; NaN where the record
// starts or ends in stance), <foot>_duty_factor. The analysed step: H1_s,
// H2_s, step_s, T_s, F1_s, phase_pct (Eq. 1), V_mps, theta_hind_deg (Eq. 2),
// froude, window_start_s/window_end_s and <foot>_window_on_s/_off_s (the
// contacts overlapping the stride window); attributes direction (+x/-x), H1_foot, H2_foot, F1_foot.

#include <H5Cpp.h>

#include "stages/events/events.hpp"

namespace quadwalk {

void write_events(H5::Group& g, const Gait& gait);
Gait read_events(const H5::Group& g);

}  // namespace quadwalk
