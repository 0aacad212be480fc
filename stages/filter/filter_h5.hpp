#pragma once
// The filter stage's HDF5 adapter: the /filter group. force_N (N x 3) [N]
// and markers_m (M x K x 3) [m] after filtering, and the designs actually
// used as attributes (force_reading, force_order_per_pass, force_passes,
// force_cutoff_hz, force_design_cutoff_hz, force_minus3db_hz, force_padlen;
// the same with marker_), plus gap-filling counts per channel.

#include <H5Cpp.h>

#include "stages/filter/filter.hpp"

namespace quadwalk {

void write_filter(H5::Group& g, const FilterOutput& out);
// Reads the filtered series back (the designs stay in the attributes).
FilterOutput read_filter(const H5::Group& g);

}  // namespace quadwalk
